# Thesis section 5.3, Fig. 5.11-5.13: the Table 5.1 contact in 3D FE, wear by eq. 5.4 on
# the streamlines; both bodies elastic through the contact modulus (Hertz p0 = 3.78 GPa).
# The thesis' rigid-cylinder variant (p0 about 6.0 GPa) is ch5_fe_table51_rigid.
# Model: scripts/runin/models/rolling_sliding/loop.py. The contact is frictionless: friction (0.6) is
# kept as the thesis gives it, but with like materials it does not change the pressure
# (Dundurs' beta = 0) and Archard's law does not use it.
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
counterface:
  E: 152 GPa
  nu: 0.32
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
