# Ankle only vs ankle and stepping (online step adjustment) under eCPT, rigid and lawn: the heat
# maps of the largest survived impulse per direction and onset side by side.
# 2 controllers x 2 grounds x 5 forces x 8 directions x 3 phases = 480 cases of ~4 s wall each.
base: ../scenarios/walker/nominal_ecpt_rigid.yaml
description: eCPT with fixed footholds vs with step adjustment, 0.1 s pelvis pushes in step 3.
grid:
  force_n: [40, 80, 120, 160, 200]
  direction_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  phase: [0.2, 0.5, 0.8]
  duration_s: [0.1]
  step: [3]
  ground: [rigid, lawn]
  controller:
    - {name: ecpt-ankle, sagittal: {law: ecpt}, lateral: {law: ecpt}}
    - {name: ecpt-stepping, sagittal: {law: ecpt}, lateral: {law: ecpt}, step_adjustment: {enabled: true}}
push: {body: pelvis, point_in_body_m: [0, 0, 0]}
