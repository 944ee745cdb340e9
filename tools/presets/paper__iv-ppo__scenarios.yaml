# Layer 3 of the preset (tools/presets.h): IV-PPO's overlay on paper__ppo-family__scenarios.yaml: a Nature
# CNN trunk per head and critic lr 5e-4, as IV-A2C's reference.
ac:
  critic_lr: 0.0005
  trunk: separate
