description: >-
  The push of lateral_toward_stance_late_ecpt_rigid_stepping.yaml (-y, toward the stance right
  foot, 158 N for 0.1 s at 70 % of the swing of step 3, rigid ground, eCPT), with
  step_adjustment.contact_height_m: 0.02, late_foot_reach_m_s: 0.2 and
  late_foot_reach_only_falling_away: true (docs/step_adjustment.md, "A late foot's reach only
  while the robot falls away from it"). Measured at stop 43: it stays up and stops 0.104 m off
  its plan, as its twin without the last setting does (0.106 m), where contact_height_m alone
  falls at 8.03 s and the defaults at 8.65 s. The robot falls over its stance foot, away from
  the late foot, so that foot still reaches.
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
  step_adjustment:
    enabled: true
    contact_height_m: 0.02
    late_foot_reach_m_s: 0.2
    late_foot_reach_only_falling_away: true
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.7}
    body: pelvis
expect:
  fall: false
  arrived: false
