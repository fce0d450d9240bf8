# Wave decay study, variant cfl04: time-step CFL factor 0.4 instead of 0.2.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_cfl04
physics:
  time_integrator: {name: predictor_corrector, cfl: 0.4}
