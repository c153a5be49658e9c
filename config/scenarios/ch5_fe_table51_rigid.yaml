# Thesis section 5.3: the Table 5.1 contact in 3D FE as the thesis modelled it, with the
# cylinder rigid: the contact modulus of the ball alone doubles, and the Hertz p0 rises from
# 3.78 GPa (ch5_fe_table51, both elastic) to 6.00 GPa. Model: scripts/runin/models/rolling_sliding/loop.py;
# frictionless (friction 0.6 kept as the thesis gives it: against a rigid counterface
# Dundurs' beta is 0.26, so mu p would shift the pressure a little, which this model leaves
# out; the friction solves of ch4_pin_hegadekatte, beta = 0.34, show the size of such a
# shift. Archard's law does not use mu).
# k_D = 1e-5 mm^3/(N m) as printed (Table 5.1).
model: rolling_sliding_wear
dimension: 3d
geometry:
  kind: ball_on_cylinder
  radius: 4 mm
  counter_radius: 4 mm
material:
  E: 152 GPa
  nu: 0.32
counterface: rigid
load:
  normal_force: 300 N
motion:
  velocity_1: 800 mm/s
  velocity_2: 880 mm/s
  revolutions: 1000
friction: 0.6
wear:
  specific_wear_rate: 1e-5 mm^3/(N*m)
output:
  # the states of Fig. 5.11 (pressure maps, profiles, fields); each ends a wear block
  saved_revolutions: [500, 1000]
