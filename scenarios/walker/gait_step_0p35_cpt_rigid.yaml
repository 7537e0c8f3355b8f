description: >-
  Longer steps than the paper's, unpushed: 6 steps of 0.35 m at T_step 1.2 s, rigid ground, CPT in x (the paper's dT = 0.05 T_step), eCPT in y. It falls (measured at 5.10 s); with dT = 0.075 T_step it walks (gait_step_0p35_cpt_dt0p075_rigid), and CPS, eCPS and eCPT walk these steps (docs/gait_envelope.md).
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
  sagittal: {law: cpt}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
expect:
  fall: true
