# Thesis section 2.4.4 and Fig. 4.3: the global incremental wear model (eq. 2.7-2.10) of the
# Si3N4 pin of ch4_pin_hegadekatte (R_P = 0.794 mm, 200 mN, k_D = 13.5e-9 mm^3/(N m)) on a
# Si3N4 disc, pin wear only, the disc folded into the contact modulus.
# Assumption: 1000 m of sliding, as ch4_pin_hegadekatte (the thesis does not give it).
# k_D as printed, that of ch4_pin_hegadekatte (mm^3 per N and metre of sliding).
model: giwm_sliding
dimension: axisymmetric
geometry:
  kind: pin_on_flat
  radius: 0.794 mm
material:
  E: 304 GPa
  nu: 0.24
counterface:
  E: 304 GPa
  nu: 0.24
load:
  normal_force: 200 mN
wear:
  specific_wear_rate: 13.5e-9 mm^3/(N*m)
motion:
  sliding_distance: 1000 m
