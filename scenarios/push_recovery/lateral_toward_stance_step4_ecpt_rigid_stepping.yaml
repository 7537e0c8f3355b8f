description: >-
  Lateral (+y, toward the stance left foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 4, rigid ground, eCPT on both axes, with online step adjustment at its defaults. Measured at stop 35: the width limit holds step 4 2.5 cm inward (the legs never cross); it lands on time, at 5.97 s, and the robot falls at 7.51 s. With max_later_touchdown_s: 0.2 the same step lands 0.2 s later and the walk goes on (..._stepping_later_touchdown.yaml). docs/step_adjustment.md, "A later touchdown".
model: walker
seed: 7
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
  step_adjustment: {enabled: true}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 158, 0]
    duration_s: 0.1
    start: {step: 4, phase: 0.5}
    body: pelvis
expect:
  fall: true
