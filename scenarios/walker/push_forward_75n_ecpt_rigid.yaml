description: >-
  Forward push of 75 N for 0.2 s at mid single support of step 3 on rigid ground: ecpt in x falls (threshold 70 N), CPS and CPT survive it (85-90 N). With fixed footholds a law of gain ~1 holds the CP error instead of reducing it.
model: walker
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
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [75, 0, 0]
    duration_s: 0.2
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: true
