# sph_dynamic_corrected.yaml with the generation ramp over 8 periods (10.4 s) instead of 4: a slower
# start (the surrogate: about one point less paddle drift); README: paddle mean 3.7 % of S.
base: sph_dynamic_corrected.yaml
name: semi_infinite_flume_sph_dynamic_corrected_ramp
controller:
  generation: {ramp_duration_s: 10.4}
