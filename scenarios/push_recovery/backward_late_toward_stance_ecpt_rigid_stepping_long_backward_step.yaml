description: >-
  Push of 111 N backward and toward the stance foot (-76.7, -79.9 N) for 0.235 s from 37 % of the
  swing of step 5, rigid ground, eCPT on both axes: case h30 of the held-out set drawn with seed
  2034 (docs/step_adjustment.md, "A shorter backward step").
  With online step adjustment and the backward reach of before stop 25 (max_step_backward_m 0.35 m,
  as far as forward). Measured before stop 32: it falls at 8.12 s. Step 5 lands 0.2 m behind the stance
  foot; step 6 is sent 0.35 m behind it and 0.195 m outward, touches down at 8.03 s, 0.37 s
  early, and the robot falls 0.09 s later.
  Since stop 32 (re-planned swings held to 2 m/s, and with stepping the eq. (9) anti-windup
  on every axis whose law is not CPT; docs/step_adjustment.md, "A speed limit on re-planned
  swings") it walks and stops 0.14 m off its plan.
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
  step_adjustment: {enabled: true, max_step_backward_m: 0.35}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [-76.7, -79.9, 0]
    duration_s: 0.235
    start: {step: 5, phase: 0.374}
    body: pelvis
expect:
  fall: false
  arrived: false
