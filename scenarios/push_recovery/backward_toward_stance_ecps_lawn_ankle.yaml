description: >-
  Push of 74.6 N backward and toward the stance foot (-51.9, 53.6 N) for 0.197 s from 54 % of the
  swing of step 2, lawn, eCPS on both axes: case h34 of the held-out set drawn with seed 2032
  (docs/step_adjustment.md, "A lateral over-step under the eCP laws"). With fixed footholds.
  Measured here: it stays up, 6.7 cm off its stop.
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
