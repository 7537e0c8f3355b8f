description: >-
  Backward (-x) push of 135 N for 0.2 s, 27 N s, 0.6 s into the final stand (both feet down after the
  last step), rigid ground, CPS on both axes, with online step adjustment and up to two end-of-walk extra steps (a capture step and a closing step). Measured here: it stays up; without the extra steps it falls.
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
  step_adjustment: {enabled: true, max_extra_steps: 2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [-135, 0, 0]
    duration_s: 0.2
    start: {time_s: 9.0}
    body: pelvis
expect:
  fall: false
