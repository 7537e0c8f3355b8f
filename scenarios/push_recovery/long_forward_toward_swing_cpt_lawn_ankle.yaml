description: >-
  Push of 63.9 N forward and toward the swinging foot (50.2, -39.5 N) for 0.493 s from 25 % of
  step 2, on the lawn, CPT on both axes: case h17 of the held-out set drawn with seed 2068
  (docs/step_adjustment.md, "The load share in a step's double support").
  Fixed footholds. Measured here: it walks to its stop point.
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
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [50.2, -39.5, 0]
    duration_s: 0.493
    start: {step: 2, phase: 0.253}
    body: pelvis
expect:
  fall: false
  arrived: true
