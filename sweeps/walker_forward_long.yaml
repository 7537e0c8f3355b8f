# The IHMC-style forward push, lasting 0.7 of the swing (0.59 s from 15 % of the swing of step 3,
# as in scenarios/push_recovery/forward_*), on a 5 N grid from 20 to 100 N, under each law with
# fixed footholds and with online step adjustment, on rigid ground and on the lawn:
# 8 controllers x 17 forces x 2 grounds = 272 cases.
# Results: docs/step_adjustment.md, "Forward pushes lasting 0.7 of the swing".
base: ../scenarios/walker/nominal_ecpt_rigid.yaml
description: Forward pelvis pushes lasting 0.7 of the swing of step 3, 20-100 N, each law, ankle only vs stepping, both grounds.
grid:
  force_n: [20, 25, 30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90, 95, 100]
  direction_deg: [0]
  phase: [0.15]
  duration_s: [0.59]
  step: [3]
  ground: [rigid, lawn]
  controller:
    - {name: cps-ankle, sagittal: {law: cps}, lateral: {law: cps}}
    - {name: cps-stepping, sagittal: {law: cps}, lateral: {law: cps}, step_adjustment: {enabled: true}}
    - {name: cpt-ankle, sagittal: {law: cpt}, lateral: {law: cpt}}
    - {name: cpt-stepping, sagittal: {law: cpt}, lateral: {law: cpt}, step_adjustment: {enabled: true}}
    - {name: ecps-ankle, sagittal: {law: ecps}, lateral: {law: ecps}}
    - {name: ecps-stepping, sagittal: {law: ecps}, lateral: {law: ecps}, step_adjustment: {enabled: true}}
    - {name: ecpt-ankle, sagittal: {law: ecpt}, lateral: {law: ecpt}}
    - {name: ecpt-stepping, sagittal: {law: ecpt}, lateral: {law: ecpt}, step_adjustment: {enabled: true}}
push: {body: pelvis, point_in_body_m: [0, 0, 0]}
