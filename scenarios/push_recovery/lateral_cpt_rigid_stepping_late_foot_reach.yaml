description: >-
  The IHMC-style lateral push of lateral_cpt_rigid_stepping.yaml (+y, toward the swinging left
  foot, 158 N = 0.35 x body weight for 0.1 s at 50 % of the swing of step 3, rigid ground, CPT),
  with step_adjustment.contact_height_m: 0.02 and late_foot_reach_m_s: 0.2
  (docs/step_adjustment.md, "A late foot reaches down"). Measured at stop 38: it falls at 6.12
  s, where the defaults walk on. The moved step lands at 4.78 s with 606 N and bounces off until
  5.06 s; the next step's foot is late, reaches its 4 cm limit, and the robot rolls over. This
  is the cost of the option under CPT: of the 12 such pushes toward the swinging foot CPT keeps
  4 up with it, against 12 at the defaults.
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
  step_adjustment: {enabled: true, contact_height_m: 0.02, late_foot_reach_m_s: 0.2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: true
