description: >-
  Lateral (-y, toward the stance right foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 3, rigid ground, eCPS on both axes, with online step adjustment. Measured at stop 33: it falls at 6.07 s (with fixed footholds at 5.88 s). Of the 48 pushes toward the stance foot in sweeps/walker_lateral_sides.yaml (steps 2-5, early to late in the swing, each law) 41 fall with stepping and 47 with fixed footholds (stop 33): the swing foot may not cross in front of the stance foot (the width limits). The same push toward the swinging foot, lateral_ecps_rigid_stepping.yaml, walks. docs/step_adjustment.md, "Lateral pushes on both sides".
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
  sagittal: {law: ecps}
  lateral: {law: ecps}
  step_adjustment: {enabled: true}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, -158, 0]
    duration_s: 0.1
    start: {step: 3, phase: 0.5}
    body: pelvis
expect:
  fall: true
