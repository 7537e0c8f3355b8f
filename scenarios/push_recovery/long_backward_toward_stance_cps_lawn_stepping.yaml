description: >-
  Push of 42 N backward and toward the stance foot (-27.4, 31.8 N) for 0.491 s from 51 % of
  step 2, lawn, CPS on both axes: case h12 of the held-out set drawn with seed 2054
  (docs/step_adjustment.md, "A foot that lands early after a re-plan").
  With online step adjustment. Measured here: it walks to its stop point. Step 5 is moved out
  0.155 s before its touchdown and its foot strikes the ground 5 ms later; the plan then moves
  to where the foot is. Before stop 33 the adjuster read that foot as still in the air (its
  "second half of the swing" was the re-planned swing's), kept moving it out along the ground,
  the foot bounced, and the robot fell at 8.36 s.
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
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [-27.4, 31.8, 0]
    duration_s: 0.491
    start: {step: 2, phase: 0.511}
    body: pelvis
expect:
  fall: false
  arrived: true
