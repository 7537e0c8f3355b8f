description: >-
  Push of 123.3 N forward and toward the swinging foot (88.6, -85.7 N) for 0.337 s from 59 % of
  step 2, rigid ground, CPT on both axes: case h20 of the held-out set drawn with seed 2067
  (docs/step_adjustment.md, "A swing foot lifted by its shortfall"), one that fixed footholds
  keep and stepping loses. With online step adjustment at its defaults. Measured here: it falls
  at 4.89 s. Step 2 is moved forward and out; the re-planned swing's reference comes down to
  1.6 cm and rises again, the pelvis pitches forward by about 2 degrees, and the swing foot,
  about 2 cm below its reference, strikes the ground at 3.466 s with over 1 kN. The same walk
  with step_adjustment.swing_lift_gain walks (*_swing_lift).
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
  step_adjustment: {enabled: true}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [88.6, -85.7, 0]
    duration_s: 0.337
    start: {step: 2, phase: 0.587}
    body: pelvis
expect:
  fall: true
