description: >-
  Forward (+x) push of 100 N for 0.2 s, 20 N s, 0.6 s into the final stand (both feet down after the
  last step), rigid ground, CPT on both axes, with online step adjustment and up to two end-of-walk extra steps (a capture step and a closing step). Measured here: it comes to rest (it fell before stop 20, when the double support after the moved capture step let CPT put the ZMP on the trailing foot); without the extra steps it falls.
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
  step_adjustment: {enabled: true, max_extra_steps: 2}
walker:
  ground: {kind: rigid}
pushes:
  - force_n: [100, 0, 0]
    duration_s: 0.2
    start: {time_s: 9.0}
    body: pelvis
expect:
  fall: false
