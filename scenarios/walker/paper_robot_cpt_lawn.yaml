description: >-
  The paper's robot experiment with the sagittal axis closed by eCPS (open loop falls here): CPT with dT = 0.05 T_step in y, on the lawn. Compared with paper_robot_ecpt_lawn for the lateral ZMP variation of Figs. 14-15.
model: walker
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
  lateral: {law: cpt, dt_step_fraction: 0.05}
walker:
  ground: {kind: lawn}
expect:
  fall: false
