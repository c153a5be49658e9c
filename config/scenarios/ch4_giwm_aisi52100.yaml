# Thesis Fig. 4.6-4.8: the global incremental wear model (eq. 2.7-2.10) of the AISI 52100
# ball of ch4_pin_aisi52100 (R_P = 5 mm, 15 N, 0.005 m/s, k_D = 2.7e-7 mm^3/(N m)).
# Assumptions: steel E = 210 GPa, nu = 0.3 for ball and disc; 120 m of sliding.
# k_D as printed, that of ch4_pin_aisi52100 (mm^3 per N and metre of sliding).
model: giwm_sliding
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
  # Fig. 4.6: the average contact pressure of the FE pin is steady after about 62 m.
  thesis_running_in_end_m: 62
