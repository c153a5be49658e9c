# Thesis section 4.2, Fig. 4.5, 4.9: Podra & Andersson's steel ball on steel disc, 21 N,
# R = 5 mm, sliding to 80 mm.
# k_D: the printed 1.33e-10 mm^3/(N m) wears the pin by 0.1 nm over the 80 mm of Fig. 4.5,
# a thousandth of its 1.5 um elastic approach: no wear curve, no running-in (Fig. 4.9).
# It is 1.33e-13 m^3/(N m) (= 1.33e-13 m^2/N, 1/Pa) with the cubic metre converted to
# cubic millimetres by the linear factor 1e3 instead of 1e9. This run takes that value,
# 1.33e-13 m^2/N = 1.33e-4 mm^3/(N m), the dry mild-wear range of steel on steel
# (1e-15 to 1e-13 m^2/N): 3.7 um of wear over 80 mm, 2.4 times the elastic approach.
# Runs in the sliding wear loop (rules/sliding_wear.smk).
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
  normal_force: 21 N
wear:
  specific_wear_rate: 1.33e-13 m^2/N
  printed_specific_wear_rate: 1.33e-10 mm^3/(N*m)
motion:
  sliding_distance: 80 mm
