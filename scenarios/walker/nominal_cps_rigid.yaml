description: >-
  Nominal walk of the Walker (Sec. IV.B gait: 6 steps of 0.25 m, width 0.205 m, T_step 1.2 s with
  0.36 s double support) and stop on rigid ground, cps in x, eCPT (dT = 3 T_step) in y.
model: walker
gait:
  steps: 6
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 3.0
  swing_height_m: 0.05
controller:
  sagittal: {law: cps}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
expect:
  fall: false
  arrived: true
