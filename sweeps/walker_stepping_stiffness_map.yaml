# Ankle only vs ankle and stepping, each without and with the eq. (9) shift stiffness
# (controller.zmp_stiffness_per_s2: 8, off by default), under eCPT on rigid ground: four heat maps
# of the largest survived impulse per direction and onset, on the pushes of walker_stepping_map.
# 4 controllers x 5 forces x 8 directions x 3 phases = 480 cases of ~4 s wall each.
# Results: docs/step_adjustment.md, "A stiffness on the eq. (9) shift".
base: ../scenarios/walker/nominal_ecpt_rigid.yaml
description: eCPT, fixed footholds vs step adjustment, eq. (9) stiffness 0 vs 8, 0.1 s pelvis pushes in step 3.
grid:
  force_n: [40, 80, 120, 160, 200]
  direction_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  phase: [0.2, 0.5, 0.8]
  duration_s: [0.1]
  step: [3]
  ground: [rigid]
  controller:
    - {name: ecpt-ankle, sagittal: {law: ecpt}, lateral: {law: ecpt}}
    - {name: ecpt-ankle-k8, sagittal: {law: ecpt}, lateral: {law: ecpt}, zmp_stiffness_per_s2: 8}
    - {name: ecpt-stepping, sagittal: {law: ecpt}, lateral: {law: ecpt}, step_adjustment: {enabled: true}}
    - {name: ecpt-stepping-k8, sagittal: {law: ecpt}, lateral: {law: ecpt}, step_adjustment: {enabled: true}, zmp_stiffness_per_s2: 8}
push: {body: pelvis, point_in_body_m: [0, 0, 0]}
