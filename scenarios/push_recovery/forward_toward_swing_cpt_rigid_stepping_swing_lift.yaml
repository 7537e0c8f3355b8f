description: >-
  The push of forward_toward_swing_cpt_rigid_stepping (123.3 N forward and toward the swinging
  foot for 0.337 s from 59 % of step 2, rigid ground, CPT; held-out 2067 h20), with online step
  adjustment and step_adjustment.swing_lift_gain: 2 (docs/step_adjustment.md, "A swing foot
  lifted by its shortfall"). Measured here: it walks to its stop point. The swing foot's target is raised by
  twice its estimated shortfall below the reference, up to about 3.7 cm, and the sole passes
  about 4 mm above the ground where at the defaults it strikes it. Not the default: over the held-out
  pushes it loses as many walks that fixed footholds keep as the defaults do (9), and one
  IHMC-style lateral CPT push toward the swinging foot falls with it.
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
  step_adjustment: {enabled: true, swing_lift_gain: 2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [88.6, -85.7, 0]
    duration_s: 0.337
    start: {step: 2, phase: 0.587}
    body: pelvis
expect:
  fall: false
  arrived: true
