description: >-
  Push of 44.5 N backward and toward the stance foot (-37.6, 23.8 N) for 0.359 s from 48 % of
  step 2, rigid ground, CPT on both axes: case h34 of the held-out set drawn with seed 2057
  (docs/step_adjustment.md, "A foot held where it lands early").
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
  step_adjustment: {enabled: false}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [-37.6, 23.8, 0]
    duration_s: 0.359
    start: {step: 2, phase: 0.476}
    body: pelvis
expect:
  fall: false
  arrived: true
