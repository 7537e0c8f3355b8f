description: >-
  Push of 63.5 N backward and toward the stance foot (-44.6, -45.2 N) for 0.384 s from 19 % of the
  swing of step 3, rigid ground, eCPT on both axes: case h36 of the held-out set drawn with seed
  2034 (docs/step_adjustment.md, "A stiffness on the eq. (9) shift"). With online step adjustment.
  Measured here: it falls in the last step (7.68 s), which fixed footholds survive: steps 3-5 are
  pulled back, step 4 goes out to the width limit, and the eq. (9) CoM shift, wound to -7 cm while
  the landed foot of step 3 carried nothing and to -10 cm in step 5, holds the CoM outward over
  the right sole until the CP leaves it.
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
  - force_n: [-44.6, -45.2, 0]
    duration_s: 0.384
    start: {step: 3, phase: 0.188}
    body: pelvis
expect:
  fall: true
