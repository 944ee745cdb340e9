# Layer 3 of the preset (tools/presets.h): IV-A2C's overlay on paper__a2c-family__scenarios.yaml: the needs
# head's lr 1e-4 (the reference's; a setting of the IV agents only: the baselines have no needs head).
ac:
  needs_lr: 0.0001
