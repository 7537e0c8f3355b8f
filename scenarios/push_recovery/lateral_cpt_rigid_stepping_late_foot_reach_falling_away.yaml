description: >-
  The IHMC-style lateral push of lateral_cpt_rigid_stepping.yaml (+y, toward the swinging left
  foot, 158 N = 0.35 x body weight for 0.1 s at 50 % of the swing of step 3, rigid ground, CPT),
  with step_adjustment.contact_height_m: 0.02, late_foot_reach_m_s: 0.2 and
  late_foot_reach_only_falling_away: true (docs/step_adjustment.md, "A late foot's reach only
  while the robot falls away from it"). Measured at stop 43: it walks and arrives, where its
  twin without the last setting (..._late_foot_reach.yaml) falls at 6.12 s. The robot falls
  toward the late foot here, so it does not reach: the walk is the one of contact_height_m
  alone, to the last digit of its metrics.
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
  step_adjustment:
    enabled: true
    contact_height_m: 0.02
    late_foot_reach_m_s: 0.2
    late_foot_reach_only_falling_away: true
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: false
  arrived: true
