description: >-
  Push of 74.6 N backward and toward the stance foot (-51.9, 53.6 N) for 0.197 s from 54 % of the
  swing of step 2, lawn, eCPS on both axes: case h34 of the held-out set drawn with seed 2032
  (docs/step_adjustment.md, "A lateral over-step under the eCP laws"). With online step adjustment.
  Measured before stop 32: it falls in the final stand (9.22 s), which fixed footholds survive. After the
  double support of step 3 the measured ZMP overshoots the desired one by 4-5 cm toward the outer
  edge of the stance sole (the eq. (9) shift), the CP runs outward, step 3 is moved out to the
  width limit, and the walk crabs sideways until the CP leaves the final support.
  Since stop 32 (re-planned swings held to 2 m/s, and with stepping the eq. (9) anti-windup
  on every axis whose law is not CPT; docs/step_adjustment.md, "A speed limit on re-planned
  swings") it walks and stops 0.080 m off its plan.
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
  sagittal: {law: ecps}
  lateral: {law: ecps}
  step_adjustment: {enabled: true}
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [-51.9, 53.6, 0]
    duration_s: 0.197
    start: {step: 2, phase: 0.537}
    body: pelvis
expect:
  fall: false
  arrived: false
