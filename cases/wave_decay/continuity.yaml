# Wave decay study, variant continuity: density by continuity only (no delta-SPH).
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_continuity
physics:
  density: {name: continuity}
