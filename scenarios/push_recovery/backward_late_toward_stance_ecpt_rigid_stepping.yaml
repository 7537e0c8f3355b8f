description: >-
  Push of 111 N backward and toward the stance foot (-76.7, -79.9 N) for 0.235 s from 37 % of the
  swing of step 5, rigid ground, eCPT on both axes: case h30 of the held-out set drawn with seed
  2034 (docs/step_adjustment.md, "A shorter backward step").
  With online step adjustment. Measured here: it stays up, 0.11 m off its plan. Step 5 is sent
  back to the 0.15 m limit behind the stance foot; step 6 is sent 0.15 m behind step 5 and 0.195 m
  outward, and lands 0.18 m inside that.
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
  - force_n: [-76.7, -79.9, 0]
    duration_s: 0.235
    start: {step: 5, phase: 0.374}
    body: pelvis
expect:
  fall: false
  arrived: false
