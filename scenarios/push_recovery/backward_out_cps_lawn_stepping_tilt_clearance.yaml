description: >-
  Push of 159 N backward and to the left (-131.4, 89.9 N) for 0.143 s from 41 % of the swing
  of step 3, lawn, CPS on both axes: case h21 of the held-out set drawn with seed 2037
  (docs/step_adjustment.md, "A tilted swing foot").
  With online step adjustment and tilt_clearance (the re-planned swing holds the lowest corner
  of its sole, from the sole's measured tilt, at the clearance). Measured here: it walks on and
  arrives (0.038 m from its stop). The heel still touches the lawn, 17 ms later than without the
  option, but the foot moves on and comes down about 4 cm behind the stance foot, 8 cm short of
  its target.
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
  sagittal: {law: cps}
  lateral: {law: cps}
  step_adjustment: {enabled: true, tilt_clearance: true}
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [-131.4, 89.9, 0]
    duration_s: 0.143
    start: {step: 3, phase: 0.413}
    body: pelvis
expect:
  fall: false
  arrived: true
