description: >-
  Lateral (+y, toward the swinging left foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 3, rigid ground, CPT on both axes, with online step adjustment. Measured here: it walks on to its planned stop (it fell before stop 20, when the double support after the moved landing let CPT put the ZMP on the trailing foot; docs/step_adjustment.md).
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
  - force_n: [0, 158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: false
