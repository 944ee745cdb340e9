# Layer 3 of the preset (tools/presets.h): IV-PPO's overlay on paper__ppo-family__scenarios.yaml: a Nature
# CNN trunk per head, critic lr 5e-4 as IV-A2C's reference, and the needs head's lr 1e-4 (a setting of the
# IV agents only: the baselines have no needs head).
ac:
  critic_lr: 0.0005
  needs_lr: 0.0001
  trunk: separate
