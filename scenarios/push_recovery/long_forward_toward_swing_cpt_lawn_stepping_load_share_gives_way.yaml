description: >-
  Push of 63.9 N forward and toward the swinging foot (50.2, -39.5 N) for 0.493 s from 25 % of
  step 2, on the lawn, CPT on both axes: case h17 of the held-out set drawn with seed 2068
  (docs/step_adjustment.md, "The load share in a step's double support").
  With online step adjustment and step_adjustment.step_load_share_gives_way. Measured here: it
  walks to its stop point. In the double support of step 3 the CP runs out past the new foot,
  the load share gives way, the ZMP goes to the new foot's outer edge (y = -0.17 m) and the CP
  stops at y = -0.134 m. At the defaults the share holds the ZMP at y = -0.03 m and the robot
  falls at 5.41 s (*_stepping).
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
  step_adjustment: {enabled: true, step_load_share_gives_way: true}
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [50.2, -39.5, 0]
    duration_s: 0.493
    start: {step: 2, phase: 0.253}
    body: pelvis
expect:
  fall: false
  arrived: true
