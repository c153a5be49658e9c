# Thesis section 5.3, Table 5.2, Fig. 5.15-5.16: an ellipsoid (R_a = 32.5 mm along rolling,
# R_b = 125 mm across) on a cylinder (R = 32.3 mm), 300 N, 300 rev/min, slip 0.5 %,
# 10 000 revolutions.
# Assumptions: the slip is taken as given (velocities follow from 300 rev/min on R_a); both
# bodies elastic through the contact modulus, as Rodriguez-Tembleque et al.'s BEM takes
# them; frictionless (like materials: Dundurs' beta = 0, friction leaves the pressure as it
# is). The boundary-element reference is the Tamaas loop of this workflow (the published
# BEM curve is not available as numbers). Model: scripts/runin/models/rolling_sliding/loop.py.
# k_D = 2e-6 mm^3/(N m) as printed (Table 5.2).
model: rolling_sliding_wear
dimension: 3d
geometry:
  kind: ellipsoid_on_cylinder
  radius: 32.5 mm
  radius_y: 125 mm
  counter_radius: 32.3 mm
material:
  E: 208 GPa
  nu: 0.3
counterface:
  E: 208 GPa
  nu: 0.3
load:
  normal_force: 300 N
motion:
  velocity_1: 1021 mm/s
  slip: 0.005
  revolutions: 10000
friction: 0.6
wear:
  specific_wear_rate: 2e-6 mm^3/(N*m)
output:
  # the states of Fig. 5.15 (pressure maps, profiles, fields); each ends a wear block
  saved_revolutions: [3000, 6000, 10000]
