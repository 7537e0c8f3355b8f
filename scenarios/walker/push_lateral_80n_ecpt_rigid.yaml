description: >-
  Lateral (+y) push of 80 N for 0.2 s at mid single support of step 3 on rigid ground: beyond what any law absorbs with fixed footholds here (60 N); the walk falls. Step adjustment (controller.step_adjustment) is what such pushes need.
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
  sagittal: {law: ecpt}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 80, 0]
    duration_s: 0.2
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: true
