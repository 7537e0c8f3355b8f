description: >-
  The paper's robot experiment (Sec. IV.B) as written: open loop in x, CPT with dT = 0.05 T_step in y, on the lawn. Measured here: it walks and stops 5.2 cm from the planned stop (with a fixed plan, touchdown_replan_m: null, it fell at 7.4 s).
model: walker
gait:
  steps: 6
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 3.0
controller:
  sagittal: {law: open_loop}
  lateral: {law: cpt, dt_step_fraction: 0.05}
walker:
  ground: {kind: lawn}
expect:
  fall: false
