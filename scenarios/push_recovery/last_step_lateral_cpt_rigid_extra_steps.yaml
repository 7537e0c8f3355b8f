description: >-
  Lateral (-y, toward the swinging right foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 6, the last step, rigid ground, CPT on both axes, online step adjustment and up to two end-of-walk extra steps. Measured here: the last step is moved outward and the walk comes to rest, its CoM slower than 2 cm/s over the last 0.5 s: in the final stand each foot keeps at least 15 % of the weight while the CP is between those shares (controller.step_adjustment.final_stand_load_share; without it CPT rocks from foot to foot for the whole stand). The extra steps do not fire.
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
  step_adjustment: {enabled: true, max_extra_steps: 2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 6, phase: 0.5}
    body: pelvis
expect:
  fall: false
  metrics:
    final_com_speed_m_s: {max: 0.02}
