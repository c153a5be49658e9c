# Thesis section 4.2, Fig. 4.6-4.8: an AISI 52100 ball on an AISI 52100 disc, 15 N,
# 0.005 m/s, k_D = 2.7e-7 mm^3/(N m).
# Assumptions: steel E = 210 GPa, nu = 0.3 (not given); 120 m of sliding (at least 100 m).
# Runs in the sliding wear loop (rules/sliding_wear.smk).
# k_D = 2.7e-7 mm^3/(N m) as printed (section 4.2.3).
model: sliding_wear
dimension: axisymmetric
geometry:
  kind: pin_on_flat
  radius: 5 mm
material:
  E: 210 GPa
  nu: 0.3
counterface:
  E: 210 GPa
  nu: 0.3
load:
  normal_force: 15 N
motion:
  velocity_1: 0.005 m/s
  sliding_distance: 120 m
wear:
  specific_wear_rate: 2.7e-7 mm^3/(N*m)
reference:
  thesis_running_in_end_m: 62
