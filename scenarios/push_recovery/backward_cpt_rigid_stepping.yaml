description: >-
  Push of 107 N backward and a little to the right (-102.6, -31.8 N) for 0.259 s from 57 % of the
  swing of step 3, rigid ground, CPT on both axes: case h36 of the held-out set drawn with seed
  2035 (docs/step_adjustment.md, "A shorter backward step").
  With online step adjustment. Measured here: it walks on and arrives; step 3 is sent back to
  the 0.15 m limit behind the stance foot and lands 0.09 m short of it.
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
  step_adjustment: {enabled: true}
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
