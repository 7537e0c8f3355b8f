description: >-
  A short full-body walk for quick sweeps and timing: two steps of the Sec. IV.B gait and a 1 s
  stand (4.6 s simulated), cps in x, eCPT in y, rigid ground.
model: walker
gait:
  steps: 2
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 1.0
  swing_height_m: 0.05
controller:
  sagittal: {law: cps}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
expect:
  fall: false
