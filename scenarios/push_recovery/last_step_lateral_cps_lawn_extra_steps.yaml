description: >-
  Lateral (-y, toward the swinging right foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 6, the last step, lawn ground, CPS on both axes, online step adjustment and up to two end-of-walk extra steps. Measured before stop 32: it falls at 11.0 s: the last step, sent outward to the 0.40 m width limit, lands 0.14 m inward and 0.15 m short of it; the extra steps fire, the capture step is down at 9.9 s and the robot falls in the closing step. With fixed footholds it stays up, at its planned stop. A loss that stepping causes, kept as it is.
  Since stop 32 (re-planned swings held to 2 m/s, and with stepping the eq. (9) anti-windup
  on every axis whose law is not CPT; docs/step_adjustment.md, "A speed limit on re-planned
  swings") it walked and stopped 0.055 m off its plan. Since stop 33 (a foot that lands early
  after a re-plan is taken as landed; docs/step_adjustment.md, "A foot that lands early after a
  re-plan") it arrives, 0.033 m from its stop.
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
  ground: {kind: lawn}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 6, phase: 0.5}
    body: pelvis
expect:
  fall: false
  arrived: true
