description: >-
  Push of 158 N (0.35 x body weight) for 0.1 s at 50 % of the swing of step 3 in a horizontal
  direction drawn from seed 7, rigid ground, CPT on both axes, with online step adjustment and
  step_adjustment.contact_height_m: 0.02 (docs/step_adjustment.md, "Landing read from the force
  alone"). Measured at stop 38: it walks to its stop point. At the defaults
  (random_cpt_rigid_stepping.yaml) the re-planned foot of step 3, brought down hard, reads 30-61
  N on its ankle sensor from 4.765 s while 3.5 cm above the ground, with no contact; it is taken
  for landed there, its foothold moved to where it hangs, and the robot falls at 8.17 s. With
  the height test it is taken for landed when it touches the ground, at 4.881 s.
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
  step_adjustment: {enabled: true, contact_height_m: 0.02}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [158, 0, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.5}
    body: pelvis
    random_direction: true
expect:
  fall: false
  arrived: true
