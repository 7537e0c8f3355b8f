description: >-
  Forward (+x) push of 40 N lasting 0.7 of the swing (0.59 s from 15 % of the swing of step 3), 23.6 N s, lawn ground, CPT on both axes, fixed footholds (ankle only). Measured here: it walks on without stepping; with stepping it walks too.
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
  ground: {kind: lawn}
pushes:
  - force_n: [40, 0, 0]
    duration_s: 0.59
    start: {step: 3, phase: 0.15}
    body: pelvis
expect:
  fall: false
