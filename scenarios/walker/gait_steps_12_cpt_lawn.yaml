description: >-
  A longer walk than the paper's, unpushed: 12 steps of 0.25 m (T_step 1.2 s, 0.36 s double support), lawn, CPT on both axes. It arrives (measured: 3.5 mm from the stop): CPT's gain on the CP error (4.9 at this step period) removes the lag that eCPT holds on the same walk (gait_steps_12_ecpt_lawn.yaml, which stops 8.4 cm off). docs/gait_envelope.md, "Other gait keys".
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
  sagittal: {law: cpt}
  lateral: {law: cpt}
walker:
  ground: {kind: lawn}
expect:
  fall: false
  arrived: true
