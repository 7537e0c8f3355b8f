description: >-
  Push of 159 N backward and to the left (-131.4, 89.9 N) for 0.143 s from 41 % of the swing
  of step 3, lawn, CPS on both axes: case h21 of the held-out set drawn with seed 2037
  (docs/step_adjustment.md, "A tilted swing foot").
  With fixed footholds. Measured here: it walks on and arrives (0.001 m from its stop).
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
