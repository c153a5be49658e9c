# Scenarios to run: the name of a set of `run_sets:` below, or a list of names of
# config/scenarios/*.yaml or of `scenarios:` added with --configfile; a scenario with a
# `sweep:` block runs every member of the sweep. `--config run=thesis` runs the whole thesis.
run: default
run_sets:
  # The thesis set without its five long rolling scenarios and Appendix B's rough
  # indentation (docs/performance.md gives the wall time of each set).
  default:
    - ch3_hertz_line
    - ch3_critical_line
    - ch3_repeated_static
    - val_sphere_on_flat
    - val_sphere_on_flat_3d
    - val_pin_on_flat
    - val_kogut_etsion
    - val_jackson_green
    - val_finite_strain
    - val_cattaneo
    - ch4_giwm_hegadekatte
    - ch4_giwm_aisi52100
    - ch4_pin_hegadekatte
    - ch4_pin_aisi52100
    - ch4_pin_podra
    - ch4_rough_pin_artificial
    - ch4_rough_pin_artificial_r50
    - ch4_rough_pin_real
    - ch5_giwm_table51
    - ch5_fe_table51
    - ch5_fe_table51_rigid
    - ch5_fe_table52
    - ch5_rough_artificial
    - ch5_lubricated_case1
    - ch5_lubricated_case2
  # Every scenario of the thesis, its appendices and outlook that the project ships, with
  # the companions its SPEC rows ask for (variants, GIWM references, validation cases).
  thesis:
    - ch3_hertz_line
    - ch3_critical_line
    - ch3_repeated_static
    - ch3_rolling_smooth
    - ch3_rolling_rough2d
    - ch3_ball_rough3d
    - ch3_jamari_mild_steel
    - val_sphere_on_flat
    - val_sphere_on_flat_3d
    - val_pin_on_flat
    - val_kogut_etsion
    - val_jackson_green
    - val_finite_strain
    - val_cattaneo
    - ch4_giwm_hegadekatte
    - ch4_giwm_aisi52100
    - ch4_pin_hegadekatte
    - ch4_pin_aisi52100
    - ch4_pin_podra
    - ch4_rough_pin_artificial
    - ch4_rough_pin_artificial_r50
    - ch4_rough_pin_real
    - ch5_giwm_table51
    - ch5_fe_table51
    - ch5_fe_table51_rigid
    - ch5_fe_table52
    - ch5_rough_artificial
    - ch5_lubricated_case1
    - ch5_lubricated_case2
    - ch5_jamari_rolling_sliding
    - appB_rough_indentation
# Halving studies (runin.halving): with `--config halving=true` each scenario of the run with a
# headline metric below (a key of its summary.json `metrics`) runs again with its element size
# halved and with its increment or step halved, and {results}/halving.csv gives the changes;
# `publish_halving` (same --config) merges it into benchmarks/halving.csv. A sweep's entry covers each of
# its members. Not listed: the rolling sweeps (their step studies: benchmarks/rolling_step_study*.csv)
# and the rough families (no halving study yet).
halving: false
headline:
  ch3_hertz_line: max_pressure_MPa
  ch3_critical_line: contact_half_width_mm
  ch3_repeated_static: residual_depth_um
  val_kogut_etsion: normal_force_N
  val_jackson_green: normal_force_N
  val_sphere_on_flat: max_pressure_MPa
  val_sphere_on_flat_3d: max_pressure_MPa
  val_pin_on_flat: max_pressure_MPa
  ch4_giwm_hegadekatte: wear_depth_um
  ch4_giwm_aisi52100: wear_depth_um
  ch4_pin_hegadekatte: wear_depth_um
  ch4_pin_aisi52100: wear_depth_um
  ch4_pin_podra: wear_depth_um
  ch5_fe_table51: wear_depth_um
  ch5_fe_table51_rigid: wear_depth_um
  ch5_fe_table52: wear_depth_um
  ch5_giwm_table51: wear_depth_um
  ch5_lubricated_case1: running_in_end
  ch5_lubricated_case2: running_in_end
# full: thesis resolution; quick: coarse meshes and few load steps (tests, smoke runs).
profile: full
# Sparse direct solver of the contact solves: mumps (fast; runs agree to round-off) or
# umfpack (runs agree to the last bit, linear solves about twice as slow).
direct_solver: mumps
# Output folder (one sub-folder per scenario).
results: results
# Extra scenario definitions, name -> scenario, usually given with --configfile.
scenarios: {}
