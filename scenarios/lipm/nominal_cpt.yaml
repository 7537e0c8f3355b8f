description: The paper's LIPM walk (Sec. IV.A), 6 steps and a stop, cpt on both axes, no push.
model: lipm
controller:
  sagittal: {law: cpt}
  lateral: {law: cpt}
expect:
  fall: false
  captured: true
  metrics:
    max_cp_error_m: {max: 1.0e-9}
