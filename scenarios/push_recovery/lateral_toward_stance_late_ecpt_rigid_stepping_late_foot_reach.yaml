description: >-
  The push of lateral_toward_stance_late_ecpt_rigid_stepping.yaml (-y, toward the stance right
  foot, 158 N for 0.1 s at 70 % of the swing of step 3, rigid ground, eCPT), with
  step_adjustment.contact_height_m: 0.02 and late_foot_reach_m_s: 0.2 (docs/step_adjustment.md,
  "A late foot reaches down"). Measured at stop 38: it stays up and stops 0.106 m off its plan,
  where the defaults fall at 8.65 s. The foot that hangs above the ground after its swing keeps
  reaching down and lands sooner.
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
  step_adjustment: {enabled: true, contact_height_m: 0.02, late_foot_reach_m_s: 0.2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.7}
    body: pelvis
expect:
  fall: false
