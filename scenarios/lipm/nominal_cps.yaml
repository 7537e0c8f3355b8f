description: The paper's LIPM walk (Sec. IV.A), 6 steps and a stop, cps on both axes, no push.
model: lipm
controller:
  sagittal: {law: cps}
  lateral: {law: cps}
expect:
  fall: false
  captured: true
  metrics:
    max_cp_error_m: {max: 1.0e-9}
