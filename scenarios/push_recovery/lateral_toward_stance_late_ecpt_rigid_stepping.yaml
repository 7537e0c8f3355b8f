description: >-
  Lateral (-y, toward the stance right foot) push of 0.35 x body weight (158 N) for 0.1 s at 70
  % of the swing of step 3, rigid ground, eCPT on both axes, with online step adjustment at its
  defaults. Measured at stop 38: it falls at 8.65 s. The swing foot may not cross in front of
  the stance foot; the robot leans over its stance foot and the swinging foot hangs above the
  ground after its swing has ended. With late_foot_reach_m_s the same walk stays up
  (lateral_toward_stance_late_ecpt_rigid_stepping_late_foot_reach.yaml).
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
  sagittal: {law: ecpt}
  lateral: {law: ecpt}
  step_adjustment: {enabled: true}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.7}
    body: pelvis
expect:
  fall: true
