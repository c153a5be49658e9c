# Thesis section 4.2, Fig. 4.5, 4.9: Podra & Andersson's steel ball on steel disc, 21 N,
# R = 5 mm, sliding to 80 mm.
# k_D: by the worn-pin asymptote (eq. 2.10), the printed 1.33e-10 mm^3/(N m) wears the pin
# far less than its elastic approach over the 80 mm of Fig. 4.5: no wear curve, no running-in.
# It is 1.33e-13 m^3/(N m) (= 1.33e-13 m^2/N, 1/Pa) with the cubic metre converted to
# cubic millimetres by the linear factor 1e3 instead of 1e9. This run takes that value,
# 1.33e-13 m^2/N = 1.33e-4 mm^3/(N m), the dry mild-wear range of steel on steel
# (1e-15 to 1e-13 m^2/N), which wears the pin beyond its elastic approach.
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
