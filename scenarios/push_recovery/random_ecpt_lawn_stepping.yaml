description: >-
  Push of 158 N (0.35 x body weight) for 0.1 s at 50 % of the swing of step 3 in a horizontal direction drawn from seed 7, lawn ground, eCPT on both axes, with online step adjustment. Measured here: it falls at 7.8 s, as with fixed footholds: step 4 is sent outward to the 0.40 m step width limit, and the robot falls in step 6. With the 0.45 m limit of before it walked on; 0.40 m raises the lateral thresholds of the push table (docs/step_adjustment.md). A walk the narrower limit loses, kept as it is.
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
  ground: {kind: lawn}
pushes:
  - force_n: [158, 0, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.5}
    body: pelvis
    random_direction: true
expect:
  fall: true
