# Wave decay study, variant laminar: laminar viscosity with water's nu = 1e-6 m^2/s instead of artificial viscosity.
# Otherwise base.yaml (the keys below replace its own).
base: base.yaml
name: wave_decay_laminar
physics:
  viscosity: {name: laminar_viscosity, nu_m2_s: 1.0e-06}
