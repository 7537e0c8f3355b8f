description: >-
  Push of 107 N backward and a little to the right (-102.6, -31.8 N) for 0.259 s from 57 % of the
  swing of step 3, rigid ground, CPT on both axes: case h36 of the held-out set drawn with seed
  2035 (docs/step_adjustment.md, "A shorter backward step").
  With online step adjustment and the backward reach of before stop 25 (max_step_backward_m 0.35 m).
  Measured before stop 32: it falls at 5.51 s. Step 3 is sent 0.22 m behind the stance foot and strikes
  the ground 0.25 m short of that, ahead of the stance foot.
  Since stop 32 (re-planned swings held to 2 m/s, and with stepping the eq. (9) anti-windup
  on every axis whose law is not CPT; docs/step_adjustment.md, "A speed limit on re-planned
  swings") it walks and arrives, 0.041 m from its stop (the speed limit; CPT has no anti-windup).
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
  sagittal: {law: cpt}
  lateral: {law: cpt}
  step_adjustment: {enabled: true, max_step_backward_m: 0.35}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [-102.6, -31.8, 0]
    duration_s: 0.259
    start: {step: 3, phase: 0.572}
    body: pelvis
expect:
  fall: false
  arrived: true
