description: >-
  Lateral (+y, toward the swinging foot) push of 95 N for 0.2 s at mid single support of step 3 on rigid ground, eCPS in x and eCPT in y, fixed footholds. The bisected threshold of this law here is 90 N (docs/push_recovery_table.md): the walk falls.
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
  sagittal: {law: ecps}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 95, 0]
    duration_s: 0.2
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: true
