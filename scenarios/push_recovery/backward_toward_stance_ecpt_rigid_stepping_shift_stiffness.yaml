description: >-
  Push of 63.5 N backward and toward the stance foot (-44.6, -45.2 N) for 0.384 s from 19 % of the
  swing of step 3, rigid ground, eCPT on both axes: case h36 of the held-out set drawn with seed
  2034 (docs/step_adjustment.md, "A stiffness on the eq. (9) shift"). With online step adjustment
  and a stiffness of 8 /s^2 on the eq. (9) CoM shift (zmp_stiffness_per_s2, off by default), which
  lets the shift forget what the push wound into it. Measured here: it stays up and arrives (2.2
  cm).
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
  zmp_stiffness_per_s2: 8
  step_adjustment: {enabled: true}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [-44.6, -45.2, 0]
    duration_s: 0.384
    start: {step: 3, phase: 0.188}
    body: pelvis
expect:
  fall: false
  arrived: true
