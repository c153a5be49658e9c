# Thesis section 4.3.1, Table 4.1, Fig. 4.12-4.18: the Hegadekatte pin covered with spherical
# asperities, R_as = 25 um at 9.69 um spacing (Ra 0.348 um) and R_as = 50 um at 13.85 um
# (Ra 0.340 um).
# Assumptions: the caps sit on a square lattice with a summit at the apex. The spacing is the
# clear distance between neighbouring cap bases: read as the distance of their centres, no
# cap height reaches the printed Ra (touching caps give 0.094 um). The cap height follows from
# the printed Ra (profiles along the sliding direction): 2.10 um, pitch 29.8 um for R_as =
# 25 um (2.07 um and 42.3 um for 50 um: the two rows of Table 4.1 share the height).
# 20 m of sliding (not given: the centre cap wears down to its neighbours' level and they
# enter the contact). Frictionless loop (like materials: mu p leaves the pressure as it is).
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
  radius: 25 um
  edge_spacing: 9.69 um
  Ra: 0.348 um
load:
  normal_force: 200 mN
friction: 0.45
wear:
  specific_wear_rate: 13.5e-9 mm^3/(N*m)
motion:
  sliding_distance: 20 m
