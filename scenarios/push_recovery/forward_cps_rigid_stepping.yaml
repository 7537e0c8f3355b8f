description: >-
  Forward (+x) push of 40 N lasting 0.7 of the swing (0.59 s from 15 % of the swing of step 3), 23.6 N s, rigid ground, CPS on both axes, with online step adjustment. Measured before stop 32: it falls even with stepping.
  Since stop 32 (re-planned swings held to 2 m/s, and with stepping the eq. (9) anti-windup
  on every axis whose law is not CPT; docs/step_adjustment.md, "A speed limit on re-planned
  swings") it walks and stops 0.053 m off its plan, as the _anti_windup twin does.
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
  step_adjustment: {enabled: true}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [40, 0, 0]
    duration_s: 0.59
    start: {step: 3, phase: 0.15}
    body: pelvis
expect:
  fall: false
  arrived: false
