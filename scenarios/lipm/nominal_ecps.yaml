description: The paper's LIPM walk (Sec. IV.A), 6 steps and a stop, ecps on both axes, no push.
model: lipm
controller:
  sagittal: {law: ecps}
  lateral: {law: ecps}
expect:
  fall: false
  captured: true
  metrics:
    max_cp_error_m: {max: 1.0e-9}
