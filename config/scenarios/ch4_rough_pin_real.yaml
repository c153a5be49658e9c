# Thesis section 4.3.2, Appendix B, Fig. 4.20-4.27: a measured-like rough surface on the tip
# of the Hegadekatte pin; asperities 1-4 in contact at s = 0, a fifth by 15 mm.
# Assumptions: a synthetic Gaussian surface (Ra 0.35 um, correlation length 10 um, seed 3)
# stands for the measurement, which is not available. The printed k_D wears the summits by
# a few nanometres over the thesis' 20 mm, far less than the tenth of a micrometre between
# them: this run slides 20 m with the printed k_D (the wear depends on k_D s only).
# Frictionless loop (like materials: mu p leaves the pressure as it is).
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
  kind: synthetic
  Ra: 0.35 um
  correlation_length: 10 um
  seed: 3
load:
  normal_force: 200 mN
wear:
  specific_wear_rate: 13.5e-9 mm^3/(N*m)
motion:
  sliding_distance: 20 m
reference:
  thesis_running_in_end_mm: 3
