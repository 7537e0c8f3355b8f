description: >-
  The paper's robot experiment (Sec. IV.B) as written: open loop in x, eCPT with dT = 3 T_step in y, on the lawn. Falls here for the same reason as the CPT variant: the open-loop sagittal axis diverges.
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
  fall: true
