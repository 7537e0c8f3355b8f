description: >-
  Push of 158 N (0.35 x body weight) for 0.1 s at 50 % of the swing of step 3 in a horizontal
  direction drawn from seed 7, rigid ground, CPT on both axes, with online step adjustment and
  step_adjustment.swing_descent_s: 0.15 (docs/step_adjustment.md, "A slower descent of
  re-planned swings"). Measured here: it walks to its stop point. Step 3's re-planned foot
  comes down over 0.15 s and lands once, at 4.86-4.88 s. At the defaults (*_stepping) the
  foot touches at 4.76 s while its reference is still 3.2 cm up, is taken as landed early, and
  the re-plan of the rest of its swing lifts it off again: it is in the air from 4.82 to
  4.89 s, lands for good at 4.90 s, and the robot falls at 8.17 s.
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
  step_adjustment: {enabled: true, swing_descent_s: 0.15}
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
