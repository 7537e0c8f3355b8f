description: >-
  Lateral (+y, toward the stance left foot) push of 0.35 x body weight (158 N) for 0.1 s at 50 % of the swing of step 4, rigid ground, eCPT on both axes, with fixed footholds (ankle only). Measured at stop 35: it falls at 7.14 s; the right foot lands 0.41 s late. The same push with stepping at its defaults falls too (..._stepping.yaml), and walks when a held-in step may land later (..._stepping_later_touchdown.yaml). docs/step_adjustment.md, "A later touchdown".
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
  sagittal: {law: ecpt}
  lateral: {law: ecpt}
  step_adjustment: {enabled: false}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [0, 158, 0]
    duration_s: 0.1
    start: {step: 4, phase: 0.5}
    body: pelvis
expect:
  fall: true
