# The convergence, step and cost studies of rules/studies.smk (config/schema/studies.schema.yaml).
# `snakemake --cores 2 studies` runs those under `studies:` into {results}/studies/: the
# configurations whose rows the tables of benchmarks/ hold, which scenario files and
# docs/performance.md cite; `snakemake --cores 2 publish_studies` copies the cited tables there.
# `snakemake --cores 2 studies_quick` runs those under `studies_quick:`, tiny configurations
# (smoke runs, tests), into {results}/studies_quick/. A study left out of a set does not run in it.
studies:
  # FreeFEM time per solve against DOFs: label -> scenario, dotted-key overrides of its file,
  # and the elements per contact half width (radius) of each solve.
  solve_scaling:
    elastic (ch3_hertz_line):
      scenario: ch3_hertz_line
      elements: [4, 8, 12, 24, 48]
    plastic (ch3_repeated_static, 1 cycle):
      scenario: ch3_repeated_static
      overrides: {load.passes: 1, solver.controls: [displacement]}
      elements: [4, 8, 12, 24]
    3D elastic (val_sphere_on_flat_3d):
      scenario: val_sphere_on_flat_3d
      elements: [4, 6, 9, 12, 16]
    3D plastic (sphere, omega* = 4, 3 load steps):
      scenario: val_sphere_on_flat_3d
      overrides: {material.yield_stress: 500 MPa, material.hardening: none, material.E: 200 GPa, material.nu: 0.3,
                  geometry.radius: 1 mm, load: {interference_ratio: 4}, solver.load_steps: 3, solver.unload_steps: 1}
      elements: [3, 4, 5, 6]
  # Seconds per rolling step of ch3_rolling_smooth at full resolution, one pass over a track of
  # `half_widths` contact half widths at each omega*.
  rolling_steps:
    ratios: [9]
    half_widths: 24
  # Residual depth against the rolling step: table (benchmarks/<table>.csv) -> its scenario
  # and runs. A run: the load (2D: omega* `ratio`; 3D: `force` [N]), the mesh (2D: `elements`
  # per contact half width, the scenario's other mesh and solver settings, or those of `mesh:`
  # and `solver:`; 3D: the mesh of `profile`) and the rolling steps (`fractions` of the contact
  # half width, 3D: radius). One job per step; rows of equal load, mesh and step: the last run's.
  rolling_step_study:
    rolling_step_study:
      scenario: ch3_rolling_smooth
      runs:
        - {ratio: 9, elements: 6, mesh: {grading: 0.1}, solver: {tolerance: 1.0e-9},
           fractions: [0.5, 0.25, 0.125, 0.0625]}
        - {ratio: 9, elements: 4, mesh: {grading: 0.1}, solver: {tolerance: 1.0e-9}, fractions: [0.0625, 0.03125]}
        - {ratio: 9, elements: 4, fractions: [0.0625, 0.03125]}
        - {ratio: 9, elements: 3, mesh: {grading: 0.1}, solver: {tolerance: 1.0e-9},
           fractions: [0.5, 0.25, 0.125, 0.0625, 0.03125]}
    rolling_step_study_rough2d:
      scenario: ch3_rolling_rough2d
      runs:
        - {ratio: 9, elements: 12, fractions: [0.25, 0.125]}
        - {ratio: 9, elements: 6, fractions: [0.5, 0.25, 0.125, 0.0625, 0.03125]}
        - {ratio: 9, elements: 4, fractions: [0.5, 0.25, 0.125, 0.0625, 0.03125]}
        - {ratio: 3, elements: 6, fractions: [0.5, 0.25, 0.125]}
    rolling_step_study_rough3d:
      scenario: ch3_ball_rough3d
      runs:
        - {force: 5, profile: full, fractions: [0.25, 0.125]}
    rolling_step_study_jamari:
      scenario: ch3_jamari_mild_steel
      runs:
        - {force: 2.5, profile: full, fractions: [0.25, 0.125]}
  # Track length of ch3_rolling_smooth at the quick profile: one pass at each omega* over
  # `half_widths` contact half widths and over the thesis' `thesis_track_mm` [mm].
  rolling_track_study:
    ratios: [3, 6, 9]
    half_widths: 30
    thesis_track_mm: 15
  # Why the middle half of ch3_rolling_smooth's track does not roll steadily: one pass at
  # omega* `ratio` on a common mesh (`elements` per contact half width b of the interference
  # estimate, steps of `step_fraction` b) over the scenario's track (or `track_mm`), one
  # change per run: the block's length `width`, the load control (`force_of`: roll at the
  # force the named run carried at the track middle), a lead-in of `lead_in_half_widths` b,
  # the track's length (`track_mm`). The plastic depth is binned over `bin_mm`.
  rolling_steadiness:
    ratio: 9
    elements: 4
    step_fraction: 0.25
    bin_mm: 0.5
    runs:
      thesis_block: {width: 20 mm}
      long_block: {width: 60 mm}
      long_block_force_control: {width: 60 mm, force_of: long_block}
      long_block_lead_in: {width: 60 mm, lead_in_half_widths: 20}
      long_block_lead_in_force_control: {width: 60 mm, lead_in_half_widths: 20, force_of: long_block_lead_in}
      long_block_long_lead_in: {width: 60 mm, lead_in_half_widths: 40}
  # Seconds per rolling step with Coulomb friction against the same rolling without it, on one
  # mesh (scripts/studies/friction_steps.py): the shakedown study's keys for the cylinder,
  # block and mesh, at each Hertz p0 / k of `load_ratios` (1.5 k stays elastic, 4.6 k yields
  # with and without traction), Q = traction_ratio x P held under Coulomb `friction`.
  friction_steps:
    scenario: ch3_rolling_smooth
    material: {E: 70 GPa, nu: 0.3, yield_stress: 270 MPa, hardening: none}
    friction: 0.6
    traction_ratio: 0.3
    load_ratios: [1.5, 4.6]
    passes: 2
    elements: 8
    step_fraction: 0.125
    lead_in_half_widths: 2
    track_half_widths: 8
  # Shakedown and ratcheting of line rolling (scripts/studies/rolling_shakedown.py):
  # a rigid cylinder of `scenario` rolls `passes` times under force control over an
  # elastic-perfectly plastic block at Hertz p0 = ratio x k (k = sigma_Y / sqrt(3)) for each of
  # `load_ratios`, on `elements` per Hertz half width a with steps of `step_fraction` a, over a
  # lead-in and a track of the given numbers of a. Bhargava, Hahn & Rubin (1985) rolled 3.5,
  # 4.35 and 5.0 k; Johnson's shakedown limit is 4.0 k.
  rolling_shakedown:
    scenario: ch3_rolling_smooth
    material: {E: 70 GPa, nu: 0.3, yield_stress: 270 MPa, hardening: none}
    load_ratios: [3.5, 4.0, 4.35, 5.0]
    passes: 5
    elements: 8
    step_fraction: 0.125
    lead_in_half_widths: 10
    track_half_widths: 20
    bin_fraction: 0.1
    # Tractive rolling at Q / P = 0.5 (Johnson's map: the surface limit 1 / 0.5 = 2.0 k), held in
    # partial slip with friction 0.6, three passes on a coarser mesh (with friction every Newton
    # iteration factorises).
    traction: {friction: 0.6, traction_ratio: 0.5, load_ratios: [1.8, 2.4], passes: 3, elements: 4,
               step_fraction: 0.5, lead_in_half_widths: 4, track_half_widths: 8}
  # The rough ball's Tamaas loop at each number of grid points per asperity pitch.
  rough_grid_study:
    scenario: ch5_rough_artificial
    points_per_pitch: [6, 12, 24]
  # One 3D rolling pass on contact3d.edp: force [N], element size [um], track [um], rolling steps.
  rolling_3d_steps:
    force: 5
    element_um: 5
    track_um: 100
    steps: 10
  # The EHL line-contact solve (freefem/ehl_line.edp) against the published film formulas: the
  # contact of Table 5.3 (ch5_lubricated_case1, M = 1.1, L = 9.8) with its load and viscosity
  # scaled, on `nodes` grid nodes from `inlet` to `outlet` Hertz half widths (the inlet long at
  # low M, the grid fine at high M, where the first-order upwind wedge term thickens the film).
  ehl_check:
    scenario: ch5_lubricated_case1
    stages: 8
    points:
      Table 5.3: {load: 1, viscosity: 1, inlet: -12, outlet: 2, nodes: 701}
      10x load: {load: 10, viscosity: 1, inlet: -6, outlet: 2, nodes: 701}
      30x load: {load: 30, viscosity: 1, inlet: -4, outlet: 1.5, nodes: 701}
      10x load, viscosity /3: {load: 10, viscosity: 0.3333333333333333, inlet: -6, outlet: 2, nodes: 701}
      # Moes' M = 0.1, 0.3 and 3 at the same L: the transition from the rigid regime, where
      # the rigid pressure zone spans several sqrt(2 R h) (tens of b) upstream.
      0.089x load: {load: 0.0891, viscosity: 1, inlet: -60, outlet: 8, nodes: 701}
      0.27x load: {load: 0.2673, viscosity: 1, inlet: -25, outlet: 3, nodes: 701}
      2.7x load: {load: 2.673, viscosity: 1, inlet: -8, outlet: 2, nodes: 701}
  # The initial asperity share and running-in end of both lubricated cases with one unprinted
  # assumption changed per row (runin.models.lubrication.sensitivity), at `profile`.
  lubrication_sensitivity:
    scenarios: [ch5_lubricated_case1, ch5_lubricated_case2]
    profile: full
studies_quick:
  friction_steps:
    scenario: ch3_rolling_smooth
    material: {E: 70 GPa, nu: 0.3, yield_stress: 270 MPa, hardening: none}
    friction: 0.6
    traction_ratio: 0.3
    load_ratios: [1.5]
    passes: 1
    elements: 3
    step_fraction: 0.5
    lead_in_half_widths: 1
    track_half_widths: 3
  rolling_shakedown:
    scenario: ch3_rolling_smooth
    material: {E: 70 GPa, nu: 0.3, yield_stress: 270 MPa, hardening: none}
    load_ratios: [3.5, 5.0]
    passes: 3
    elements: 3
    step_fraction: 0.5
    lead_in_half_widths: 4
    track_half_widths: 8
    bin_fraction: 0.1
    traction: {friction: 0.6, traction_ratio: 0.5, load_ratios: [2.4], passes: 2, elements: 3, step_fraction: 0.5,
               lead_in_half_widths: 2, track_half_widths: 4}
  solve_scaling:
    elastic (ch3_hertz_line):
      scenario: ch3_hertz_line
      elements: [4, 8]
  rolling_steps:
    ratios: [9]
    half_widths: 1
  rolling_step_study:
    rolling_step_study_rough2d:
      scenario: ch3_rolling_rough2d
      runs:
        - {ratio: 9, elements: 3, fractions: [1.0, 0.5]}
  rolling_track_study:
    ratios: [9]
    half_widths: 2
    thesis_track_mm: 1
  rolling_steadiness:
    ratio: 9
    elements: 2
    step_fraction: 1
    bin_mm: 0.25
    track_mm: 1.5
    runs:
      long_block: {width: 6 mm}
      long_block_force_control: {width: 6 mm, force_of: long_block}
      long_block_lead_in: {width: 6 mm, lead_in_half_widths: 2}
  rough_grid_study:
    scenario: ch5_rough_artificial
    points_per_pitch: [4, 6]
  rolling_3d_steps:
    force: 0.5
    element_um: 20
    track_um: 40
    steps: 2
  ehl_check:
    scenario: ch5_lubricated_case1
    stages: 1
    points:
      Table 5.3: {load: 1, viscosity: 1, inlet: -8, outlet: 2, nodes: 101}
  # The initial asperity share and running-in end of both lubricated cases with one unprinted
  # assumption changed per row (runin.models.lubrication.sensitivity), at `profile`.
  lubrication_sensitivity:
    scenarios: [ch5_lubricated_case1, ch5_lubricated_case2]
    profile: quick
