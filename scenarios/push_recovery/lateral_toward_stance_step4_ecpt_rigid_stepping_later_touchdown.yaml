description: >-
  Lateral (+y, toward the stance left foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 4, rigid ground, eCPT on both axes, with online step adjustment that may also land a held-in step up to 0.2 s later (max_later_touchdown_s). Measured at stop 35: step 4 is held 2.5 cm inward as at the defaults and retimed 0.2 s later, so it lands at 6.17 s, with the CP carried toward it by the ZMP on the left sole's outer edge; the robot walks on and stops 0.096 m off its plan. At the defaults it falls (..._stepping.yaml). docs/step_adjustment.md, "A later touchdown".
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
  step_adjustment: {enabled: true, max_later_touchdown_s: 0.2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 158, 0]
    duration_s: 0.1
    start: {step: 4, phase: 0.5}
    body: pelvis
expect:
  fall: false
