description: Nominal 6-step walk and stop on rigid ground, CPS in x and y.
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
  sagittal: {law: ecps}
  lateral: {law: ecpt}
  zmp_gain: 1.0
walker:
  ground: {kind: rigid}
expect:
  fall: false
