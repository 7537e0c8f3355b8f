description: >-
  Lateral (-y, toward the swinging right foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 6, the last step, rigid ground, CPT on both axes, fixed footholds. Measured here: it stays up but does not come to rest: CPT rocks the robot from foot to foot for the whole 3 s final stand (the paper's law, left as it is).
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
  sagittal: {law: cpt}
  lateral: {law: cpt}
  step_adjustment: {enabled: false}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 6, phase: 0.5}
    body: pelvis
expect:
  fall: false
