description: >-
  Push of 153 N backward (-152.5, -0.8 N) for 0.103 s from 69 % of step 2, rigid ground, eCPT on
  both axes: case h24 of the held-out set drawn with seed 2047 (docs/step_adjustment.md, "A
  speed limit on re-planned swings").
  With online step adjustment. Measured here: it stays up, 0.065 m off its plan. Step 2 is
  pulled back over the push, in its last 0.2 s; the swing speed limit (2 m/s) keeps the move to
  what the swing can make. Without the limit and the eq. (9) anti-windup (the defaults before
  stop 32) the foot was sent 0.40 m back, struck the ground 0.23 m short of that, and the robot
  fell at 8.37 s (tests/test_step_adjustment.py).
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
  - force_n: [-152.5, -0.8, 0]
    duration_s: 0.103
    start: {step: 2, phase: 0.69}
    body: pelvis
expect:
  fall: false
  arrived: false
