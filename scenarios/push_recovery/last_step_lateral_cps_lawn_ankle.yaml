description: >-
  Lateral (-y, toward the swinging right foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 6, the last step, lawn ground, CPS on both axes, fixed footholds (ankle only). Measured here: it stays up and ends at its planned stop, still settling (final CoM speed 0.05 m/s: CPS kicks the ZMP at the end of each virtual step of the final stand); with online step adjustment it falls (see the _extra_steps twin).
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
  sagittal: {law: cps}
  lateral: {law: cps}
  step_adjustment: {enabled: false}
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 6, phase: 0.5}
    body: pelvis
expect:
  fall: false
