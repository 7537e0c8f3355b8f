description: >-
  Longer steps than the paper's, unpushed: 6 steps of 0.35 m at T_step 1.2 s, rigid ground, CPT in x with a longer horizon than the paper's (dT = 0.075 T_step: gain 3.43 on the CP error instead of 4.87), eCPT in y. It walks and arrives; with the paper's dT it falls (gait_step_0p35_cpt_rigid, docs/gait_envelope.md).
model: walker
gait:
  steps: 6
  step_length_m: 0.35
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 3.0
  swing_height_m: 0.05
controller:
  sagittal: {law: cpt, dt_step_fraction: 0.075}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
expect:
  fall: false
  arrived: true
