description: >-
  Push of 63.5 N backward and toward the stance foot (-44.6, -45.2 N) for 0.384 s from 19 % of the
  swing of step 3, rigid ground, eCPT on both axes: case h36 of the held-out set drawn with seed
  2034 (docs/step_adjustment.md, "A stiffness on the eq. (9) shift"). Fixed footholds. Measured
  here: it stays up, 0.11 m off its plan.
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
  step_adjustment: {enabled: false}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [-44.6, -45.2, 0]
    duration_s: 0.384
    start: {step: 3, phase: 0.188}
    body: pelvis
expect:
  fall: false
  arrived: false
