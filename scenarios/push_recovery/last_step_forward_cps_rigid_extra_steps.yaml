description: >-
  Forward (+x) push of 40 N lasting 0.7 of the swing (0.59 s from 15 % of the swing of step 6, the last step), 23.6 N s, rigid ground, CPS on both axes, online step adjustment and up to two end-of-walk extra steps. Measured here: it stays up through the 3 s final stand, 0.07 m off its planned stop and still settling (final CoM speed 0.05 m/s: CPS kicks the ZMP at the end of each virtual step of the final stand; the extra steps do not fire); with fixed footholds it falls.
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
  step_adjustment: {enabled: true, max_extra_steps: 2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [40, 0, 0]
    duration_s: 0.59
    start: {step: 6, phase: 0.15}
    body: pelvis
expect:
  fall: false
