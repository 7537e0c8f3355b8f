description: >-
  Forward (+x) push of 40 N lasting 0.7 of the swing (0.59 s from 15 % of the swing of step 3),
  23.6 N s, rigid ground, CPS on both axes, with online step adjustment and the eq. (9)
  saturation anti-windup (zmp_saturation_anti_windup, off by default; docs/step_adjustment.md,
  "An anti-windup for eq. (9)"). Without it (forward_cps_rigid_stepping) eq. (9) holds the CoM
  reference 10 cm ahead of the plan for the last three steps and the robot falls in the final
  stand. Measured here: it walks, and stops 5 cm off the plan.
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
  zmp_saturation_anti_windup: true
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
