# Scenarios to run (names of config/scenarios/*.yaml or of `scenarios:` added with
# --configfile); a scenario with a `sweep:` block runs every member of the sweep.
run:
  - ch3_hertz_line
  - ch3_critical_line
  - ch3_repeated_static
  - val_sphere_on_flat
  - val_sphere_on_flat_3d
  - val_pin_on_flat
  - val_kogut_etsion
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
# full: thesis resolution; quick: coarse meshes and few load steps (tests, smoke runs).
profile: full
# Sparse direct solver of the contact solves: mumps (fast; runs agree to round-off) or
# umfpack (runs agree to the last bit, linear solves about twice as slow).
direct_solver: mumps
# Output folder (one sub-folder per scenario).
results: results
# Extra scenario definitions, name -> scenario, usually given with --configfile.
scenarios: {}
