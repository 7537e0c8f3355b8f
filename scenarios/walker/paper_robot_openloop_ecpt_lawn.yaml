description: >-
  The paper's robot experiment (Sec. IV.B) as written: open loop in x (playback of the plan, no CP law and no eq. (9) on that axis), eCPT with dT = 3 T_step in y, on the lawn. Measured here: it walks and stops off the plan; with a fixed plan (touchdown_replan_m: null) 4.1 cm from the stop (max CP error 0.13 m); the stiff position-controlled robot tracks the planned sagittal CoM without feedback over these 6 steps.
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
  lateral: {law: ecpt, dt_step_fraction: 3.0}
walker:
  ground: {kind: lawn}
expect:
  fall: false
