# Thesis section 5.2, Table 5.1, Fig. 5.1-5.7: the global incremental wear model for a
# ball (R = 4 mm, the worn body 1) rolling with slip on a cylinder (R = 4 mm), both elastic
# (E* folded from both). Model and its equations: scripts/runin/models/giwm/model.py.
# The sweeps of Fig. 5.2-5.7 run as one sweep block: every combination of load, slip and
# speed is a member (27), and results/ch5_giwm_table51/giwm_sweep.png draws each parameter
# with the other two at this file's values (the Table 5.1 point: 300 N, 10 %, 800 mm/s).
# Assumptions: 2000 revolutions; slip given as |V1 - V2| / V1 (V2 = 880 mm/s at the Table
# 5.1 point); the lateral growth of the worn track a_y^2 = a_y0^2 + 2 R h_w (not in the
# thesis); eq. 5.2 read literally with the time of one true revolution at 800 mm/s
# (2 pi R / V1 = 31.416 ms) per "rotation", so that both readings agree at the Table 5.1 point.
# k_D = 1e-5 mm^3/(N m) as printed (Table 5.1).
model: giwm_rolling_sliding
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
  slip: 0.1
  revolutions: 2000
  rotation_time: 31.416 ms
friction: 0.6
wear:
  specific_wear_rate: 1e-5 mm^3/(N*m)
reference:
  thesis_running_in_end_revolutions: 500
sweep:
  load.normal_force: [150 N, 300 N, 450 N]
  motion.slip: [0.04, 0.07, 0.1]
  motion.velocity_1: [400 mm/s, 600 mm/s, 800 mm/s]
