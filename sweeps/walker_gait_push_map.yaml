# Push recovery against walking speed: the paper's gait (T_step 1.2 s) and a faster one (1.0 s,
# 0.3 s double support), each law in x with eCPT in y, fixed footholds, rigid ground.
# 4 controllers x 2 gaits x 7 forces x 2 directions = 112 cases; force 0 is the unpushed walk.
# Results: docs/gait_envelope.md ("Pushes at a faster gait").
base: ../scenarios/walker/nominal_ecpt_rigid.yaml
description: Forward and lateral 0.2 s pushes at mid swing of step 3, at two step periods.
grid:
  force_n: [0, 20, 40, 60, 80, 100, 120]
  direction_deg: [0, 90]
  phase: [0.5]
  duration_s: [0.2]
  step: [3]
  controller:
    - {name: cps, sagittal: {law: cps}, lateral: {law: ecpt}}
    - {name: cpt, sagittal: {law: cpt}, lateral: {law: ecpt}}
    - {name: ecps, sagittal: {law: ecps}, lateral: {law: ecpt}}
    - {name: ecpt, sagittal: {law: ecpt}, lateral: {law: ecpt}}
  gait:
    - {name: paper}
    - {name: fast, step_period_s: 1.0, double_support_s: 0.3}
push: {body: pelvis, point_in_body_m: [0, 0, 0]}
