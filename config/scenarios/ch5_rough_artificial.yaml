# Thesis section 5.3, Fig. 5.17-5.21: the Table 5.1 contact at 100 N with spherical
# asperities (R_as = 50 um, 120 um = 1.7 deg apart circumferentially) on the ball.
# Model: scripts/runin/models/rough_rolling_sliding/loop.py (asperities and wear in the gap of the FE
# compliance, every asperity phase of a revolution solved; Tamaas beside it).
# Assumptions (not given): a square lattice (120 um across as well, one row on the ball's
# equator: the thesis' asperities 1-3 on A-A', 4 and 5 beside asperity 1), caps 25 um high
# (any height above the asperities' approach plus wear gives the same contact: the run
# stops if the contact reaches the base), 2500 revolutions (the thesis finds stabilisation
# after about 1600). Both bodies elastic through the contact modulus, frictionless.
# k_D = 1e-5 mm^3/(N m), Table 5.1's as printed.
model: rolling_sliding_wear
dimension: 3d
geometry:
  kind: ball_on_cylinder
  radius: 4 mm
  counter_radius: 4 mm
material:
  E: 152 GPa
  nu: 0.32
counterface:
  E: 152 GPa
  nu: 0.32
roughness:
  kind: artificial
  shape: spherical
  radius: 50 um
  height: 25 um
  pitch: 120 um
load:
  normal_force: 100 N
motion:
  velocity_1: 800 mm/s
  velocity_2: 880 mm/s
  revolutions: 2500
friction: 0.6
wear:
  specific_wear_rate: 1e-5 mm^3/(N*m)
output:
  # phase-0 pressure maps and worn cells at the ends of these blocks (FE fields at their starts)
  saved_revolutions: [400, 800, 1600, 2500]
reference:
  thesis_running_in_end_revolutions: 1600
