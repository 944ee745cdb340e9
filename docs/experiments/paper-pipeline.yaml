# The paper preset's env section, for `ivrl-bench env --env defend_the_center --config docs/experiments/paper-pipeline.yaml`.
env:
  game: {width: 640, height: 480, format: rgb, frame_skip: 2}
  frames: {enabled: true, width: 84, height: 84, stack: 4, crop: {bottom: 0.0833333, left: 0.09375, right: 0.09375}}
