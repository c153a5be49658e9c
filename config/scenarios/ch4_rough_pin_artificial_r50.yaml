# Thesis section 4.3.1, Table 4.1, second row: the Hegadekatte pin covered with spherical
# asperities of R_as = 50 um at 13.85 um spacing (Ra 0.340 um); the assumptions of
# ch4_rough_pin_artificial (its first row, R_as = 25 um): caps 2.07 um high, pitch 42.3 um.
# k_D = 13.5e-9 mm^3/(N m), Hegadekatte's as printed.
model: sliding_wear
dimension: 3d
geometry:
  kind: pin_on_flat
  radius: 0.794 mm
material:
  E: 304 GPa
  nu: 0.24
counterface:
  E: 304 GPa
  nu: 0.24
roughness:
  kind: artificial
  shape: spherical
  radius: 50 um
  edge_spacing: 13.85 um
  Ra: 0.340 um
load:
  normal_force: 200 mN
friction: 0.45
wear:
  specific_wear_rate: 13.5e-9 mm^3/(N*m)
motion:
  sliding_distance: 20 m
