description: >-
  A faster gait than the paper's, unpushed: T_step 0.8 s with 0.24 s double support (6 steps of 0.25 m), rigid ground, CPS in x, eCPT in y. CPS falls (measured at 4.98 s): the feet land 0.1-0.15 s after their planned touchdown, so the double support is mostly lost, and CPS's gain on the CP error is high (docs/gait_envelope.md). The eCP laws walk this gait.
model: walker
gait:
  steps: 6
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 0.8
  double_support_s: 0.24
  initial_double_support_s: 1.2
  final_stand_s: 3.0
  swing_height_m: 0.05
controller:
  sagittal: {law: cps}
  lateral: {law: ecpt}
walker:
  ground: {kind: rigid}
expect:
  fall: true
