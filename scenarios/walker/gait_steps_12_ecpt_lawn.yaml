description: >-
  A longer walk than the paper's, unpushed: 12 steps of 0.25 m (T_step 1.2 s, 0.36 s double support), lawn, eCPT on both axes. It stays up but stops off its plan (measured: 8.4 cm from the stop, at rest): the CP lags its plan by 2.5-4.5 cm, which eCPT's gain of about 1 holds rather than removes; steps 6-9 land 3.5-4.9 cm short and the plan follows them back; the final stand keeps the CP where it is. CPT on the same walk arrives (gait_steps_12_cpt_lawn.yaml). docs/gait_envelope.md, "Other gait keys".
model: walker
gait:
  steps: 12
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 3.0
  swing_height_m: 0.05
controller:
  sagittal: {law: ecpt}
  lateral: {law: ecpt}
walker:
  ground: {kind: lawn}
expect:
  fall: false
  arrived: false
