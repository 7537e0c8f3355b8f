description: >-
  Lateral (-y, toward the swinging right foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 6, the last step, lawn ground, CPS on both axes, online step adjustment and up to two end-of-walk extra steps. Measured here: it falls, 1.7 s into the final stand: the last step, sent 0.25 m outward to the 0.45 m width limit, touches the lawn 0.14 s early and the feet rock; the extra steps fire 0.74 s into the final stand and do not save it. With fixed footholds it comes to rest. A loss that stepping causes, kept as it is.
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
  fall: true
