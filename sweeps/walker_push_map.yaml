# Full-body push-recovery map of the paper's robot walk (Sec. IV.B gait), rigid vs lawn ground,
# the paper's law pairs. 2 controllers x 2 grounds x 6 forces x 8 directions x 3 phases = 576 cases
# of ~5 s wall each: run it on a cluster (--dask) or with --workers, and resume if interrupted.
base: ../scenarios/walker/nominal_ecps_rigid.yaml
description: Largest survived pelvis push per direction and onset, step 3, 0.1 s pushes.
grid:
  force_n: [50, 100, 150, 200, 250, 300]
  direction_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  phase: [0.2, 0.5, 0.8]
  duration_s: [0.1]
  step: [3]
  ground: [rigid, lawn]
  controller:
    - {name: cps-ecpt, sagittal: {law: cps}, lateral: {law: ecpt}}
    - {name: cpt-ecpt, sagittal: {law: cpt}, lateral: {law: ecpt}}
push: {body: pelvis, point_in_body_m: [0, 0, 0]}
