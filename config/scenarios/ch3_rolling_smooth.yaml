# Thesis section 3.3, Table 3.3, Fig. 3.8-3.13: a rigid cylinder rolls, frictionless, three
# passes over the hardening aluminium at constant interference omega* = 1, 3, 6, 9
# (omega = 1.98, 5.94, 11.88, 17.82 um in the thesis), unloading between passes.
# Assumptions: the hardening and the 10 mm depth of ch3_repeated_static's block; the
# thesis' 15 mm track (52 to 156 contact half widths of the Hertz estimate, 45 to 215 of
# Table 3.3). A track of 30 half widths, which SPEC allows where the track middle rolls
# steadily, leaves the middle shallower at omega* = 3 and 6 (benchmarks/rolling_track_study.csv).
# Each pass rolls a lead-in of 20 b before the track, on a block 60 mm long instead of the
# thesis' 20 mm: at omega* = 9 the wave of material the cylinder pushes ahead builds over the
# first 20 to 30 b, and within a block depth of the block's ends the force falls
# (benchmarks/rolling_steadiness.csv, docs/method.md: Lead-in).
model: rolling_contact
dimension: plane_strain
geometry:
  kind: cylinder_on_flat
  radius: 4.76 mm
  width: 60 mm
  depth: 10 mm
material:
  E: 70 GPa
  nu: 0.32
  yield_stress: 270 MPa
  hardening:
    table: [[0.0, 270 MPa], [0.01, 290 MPa], [0.05, 310 MPa], [0.2, 330 MPa]]
load:
  interference_ratio: 1
  passes: 3
motion:
  rolling_distance: 15 mm
  lead_in_half_widths: 20
# Full resolution: 4 elements per contact half width b and rolling steps of 0.0625 b: the
# step, not the mesh, sets the residual depth, and the profile default step of 0.25 b leaves
# it shallow (benchmarks/rolling_step_study.csv, omega* = 9; docs/performance.md). Quick: b/6,
# steps of 0.5 b. Below the fine zone the elements grow by 0.2 of their distance instead of
# the plastic default 0.1, and the relative residual is 1e-6 instead of 1e-9: both cut the
# cost and move the residual depth within the step study's tolerance (the rows graded by 0.2
# in benchmarks/rolling_step_study.csv).
mesh:
  elements_per_contact: 4
  grading: 0.2
solver:
  rolling_step_fraction: 0.0625
  tolerance: 1.0e-6
quick:
  mesh.elements_per_contact: 6
  solver.rolling_step_fraction: 0.5
sweep:
  load.interference_ratio: [1, 3, 6, 9]
reference:
  # Table 3.3: half widths of the thesis at omega* = 1, 3, 6, 9 (mm).
  thesis_half_widths_mm: [0.0698, 0.1497, 0.2499, 0.3303]
  thesis_running_in_end_passes: 2
