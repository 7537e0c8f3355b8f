description: The paper's LIPM walk (Sec. IV.A), 6 steps and a stop, ecpt on both axes, no push.
model: lipm
controller:
  sagittal: {law: ecpt}
  lateral: {law: ecpt}
expect:
  fall: false
  captured: true
  metrics:
    max_cp_error_m: {max: 1.0e-9}
