# The points of the accuracy-cost study of the LNEC breakwater (scripts/accuracy_cost.py; results in
# docs/accuracy_cost.md). Every entry is a scene fragment, laid over the scene that
# scripts/lnec_scene.py writes for the point's resolution (the seed study's physics) by flume's own
# composition (`base:` files, docs/scene_format.md): a section that names another model replaces the
# one below it, a section of the same model is merged key by key. A study's planned scenes are
#   STUDY/layers/lnec_H<r>.yaml        lnec_scene.py at H/d0 = r
#   STUDY/layers/<base>_H<r>.yaml      base: the layer below + the base's fragment
#   STUDY/<point>/scene.yaml           base: layers/<base>_H<r>.yaml + the option's fragment
# and `flume check STUDY/<point>/scene.yaml --resolved` prints what a point runs.

# The kernel gradient correction with the seed's quadratic kernel and h = 0.92 * sqrt(2) d0.
corrected_kernel: &corrected_kernel {name: quadratic, h_coef: 0.92, gradient_correction: true}
hydrostatic_delta_sph: &hydrostatic_delta_sph {name: delta_sph, delta: 0.1, hydrostatic_correction: true}
hardened_walls: &hardened_walls {name: repulsive_walls, strength: hardened}

# `--base NAME`: the physics of the resolution points res_H10 ... res_H60 and of the options below
# them. `over:` names the base a base is laid over (none: over the seed scene).
bases:
  seed:
    about: the seed study's (lnec_scene.py's physics)
    physics: {}
  # The repulsive walls with their pressure term, the gradient correction and delta-SPH with its
  # hydrostatic correction (the still-water 2 % target, docs/physics.md). Its monitors are widened:
  # the density band to 0.6-1.5 rho0 and up to 20 particles may leave the domain. At H/d0 = 30 the
  # first overtopping water, a film running down the crest's rear wall into the tank, squeezed one
  # particle to 1.251 rho0 at t = 5.83 s (the default band ends at 1.25); resumed with 1.5, its splash
  # in the tank threw 2 particles over the domain's top at 6.05 s (docs/lnec_breakwater.md, "Choices
  # and their reasons"; 20 particles are 0.6 % of the experiment's overtopping at H/d0 = 30). The
  # monitors only check, so a run that stays inside narrower bounds is the same run.
  repulsive_corrected:
    about: repulsive walls with their pressure term, gradient correction, delta-SPH with the hydrostatic correction
    physics:
      kernel: *corrected_kernel
      walls: {name: repulsive_walls, strength: hardened, pressure_term: true}
      density: *hydrostatic_delta_sph
      monitors: {density_ratio_min: 0.6, density_ratio_max: 1.5, max_lost_particles: 20}
  # The cubic spline in place of the seed's quadratic kernel: the best option at H/d0 = 10.
  repulsive_corrected_cubic:
    about: repulsive_corrected with the cubic spline kernel
    over: repulsive_corrected
    physics:
      kernel: {name: cubic_spline, h_coef: 0.92, gradient_correction: true}
  # Dynamic boundary particles with the same two corrections (the still-water 2 % target too).
  dynamic_corrected:
    about: dynamic boundary particles (3 layers), gradient correction, delta-SPH with the hydrostatic correction
    physics:
      kernel: *corrected_kernel
      walls: {name: dynamic_boundary, layers: 3}
      density: *hydrostatic_delta_sph
  # The wall boundary of Adami et al. (2012, free slip) in place of the repulsive walls, with the
  # same kernel, corrections and monitors (the wall-boundary issue's LNEC acceptance).
  adami_corrected:
    about: repulsive_corrected with the walls of Adami et al. (2012, free slip)
    over: repulsive_corrected
    physics:
      walls: {name: adami_walls}
  # The modified dynamic boundary (mDBC, English et al. 2022, free slip) on the same layers.
  mdbc_corrected:
    about: repulsive_corrected with the modified dynamic boundary (mDBC, free slip)
    over: repulsive_corrected
    physics:
      walls: {name: mdbc_walls}

# The options, each run at `--options-h` as `opt_<name>` and compared with res_H<options-h>; an option
# is a physics fragment, and its `scene:` entry, if any, holds top-level scene keys.
options:
  # Over `--base seed`: variations of the seed physics.
  seed:
    opt_shepard_all: {density: {name: shepard_filter, every_n_steps: 30}}
    opt_shepard_near: {density: {name: shepard_filter, every_n_steps: 30, near_structures: [breakwater], within_m: 0.15}}
    opt_delta_sph: {density: {name: delta_sph, delta: 0.1}}
    opt_wendland: {kernel: {name: wendland_c2, h_coef: 0.92}}
    opt_cubic: {kernel: {name: cubic_spline, h_coef: 0.92}}
    opt_artificial: {viscosity: {name: artificial_viscosity, alpha: 0.01}}
    opt_laminar: {viscosity: {name: laminar_viscosity}}
    opt_symplectic: {time_integrator: {name: symplectic}}
    opt_hardened_walls: {walls: *hardened_walls}
    # Wider kernels: the wave-decay study's lever (docs/wave_decay.md: h_coef 1.3-1.6 halves the decay).
    opt_wendland_h16: {kernel: {name: wendland_c2, h_coef: 1.6}}
    opt_quadratic_h13: {kernel: {name: quadratic, h_coef: 1.3}}
    opt_wendland_h16_hardened: {kernel: {name: wendland_c2, h_coef: 1.6}, walls: *hardened_walls}
    # Kernel gradient correction (docs/wave_decay.md: 3.4 times less decay with the seed's kernel).
    opt_kgc_hardened: {kernel: *corrected_kernel, walls: *hardened_walls}
    opt_dynamic_corrected:
      kernel: *corrected_kernel
      walls: {name: dynamic_boundary, layers: 3}
      density: *hydrostatic_delta_sph
    opt_repulsive_corrected:
      kernel: *corrected_kernel
      walls: {name: repulsive_walls, strength: hardened, pressure_term: true}
      density: *hydrostatic_delta_sph
      monitors: {density_ratio_min: 0.6, density_ratio_max: 1.5, max_lost_particles: 20}
    # The same with the density monitor's floor at 0.6 rho0: at H/d0 = 20 one particle of the first
    # overtopping splash on the tank floor reached 0.797 rho0 at t = 5.83 s and stopped the run.
    opt_dynamic_corrected_rho06:
      kernel: *corrected_kernel
      walls: {name: dynamic_boundary, layers: 3}
      density: *hydrostatic_delta_sph
      monitors: {density_ratio_min: 0.6}
  # Over every other base: the sweep of the issue (density filter, kernel, viscosity, time
  # integrator, pair arithmetic), each changing one section. Every base above but the seed has the
  # corrected kernel's h_coef and gradient correction, so the kernel options spell them.
  sweep:
    opt_continuity: {density: {name: continuity}}
    opt_shepard_all: {density: {name: shepard_filter, every_n_steps: 30}}
    opt_shepard_near: {density: {name: shepard_filter, every_n_steps: 30, near_structures: [breakwater], within_m: 0.15}}
    opt_wendland: {kernel: {name: wendland_c2, h_coef: 0.92, gradient_correction: true}}
    opt_cubic: {kernel: {name: cubic_spline, h_coef: 0.92, gradient_correction: true}}
    opt_artificial: {viscosity: {name: artificial_viscosity, alpha: 0.01}}
    opt_laminar: {viscosity: {name: laminar_viscosity}}
    opt_symplectic: {time_integrator: {name: symplectic}}
    # Not physics but arithmetic: the pair sums in eight float lanes (physics.pair_arithmetic).
    opt_float_pairs: {pair_arithmetic: float}
    # Not physics but the domain: SPH only behind 2.5 m (G1 at 2.64 m lies behind it), the modal linear
    # flume from the paddle to there (fluid: hybrid, docs/coupling.md). An option's `scene:` keys go to
    # the top level of its scene, the others under physics.
    opt_hybrid: {scene: {fluid: hybrid, hybrid: {interface_x_m: 2.5}}}
