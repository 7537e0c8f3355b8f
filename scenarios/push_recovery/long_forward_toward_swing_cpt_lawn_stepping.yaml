description: >-
  Push of 63.9 N forward and toward the swinging foot (50.2, -39.5 N) for 0.493 s from 25 % of
  step 2, on the lawn, CPT on both axes: case h17 of the held-out set drawn with seed 2068
  (docs/step_adjustment.md, "The load share in a step's double support").
  With online step adjustment at its defaults. Measured here: it falls at 5.41 s, where fixed
  footholds arrive. Step 2 is retimed 0.08 s earlier and, in its last 0.2 s, sent 0.135 m
  outward; its foot strikes the lawn 0.135 s early, 7 cm short of its old foothold, and the plan
  follows it. In the double support of step 3 the CP runs out past the new foot (y = -0.146 m)
  while the load share holds the ZMP at y = -0.03 m, where the trailing foot still carries
  15 %, and CPT asks for -0.30 m. With the share giving way to such a CP
  (*_load_share_gives_way) it arrives.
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
  ground: {kind: lawn}
pushes:
  - force_n: [50.2, -39.5, 0]
    duration_s: 0.493
    start: {step: 2, phase: 0.253}
    body: pelvis
expect:
  fall: true
