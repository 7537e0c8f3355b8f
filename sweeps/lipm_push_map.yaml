# LIPM push-recovery map of the paper's walk (Sec. IV.A): 10,000 cases, vectorised.
base: ../scenarios/lipm/nominal_ecps.yaml
description: Largest survivable push per direction and onset, eCPS vs CPS on the LIPM.
grid:
  force_n: [20, 40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340, 360, 380, 400, 420, 440, 460, 480, 500]
  direction_deg: [0, 45, 90, 135, 180, 225, 270, 315]
  phase: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
  duration_s: [0.1]
  step: [3]
  controller:
    - {name: ecps, sagittal: {law: ecps}, lateral: {law: ecps}}
    - {name: cps, sagittal: {law: cps}, lateral: {law: cps}}
    - {name: ecpt, sagittal: {law: ecpt}, lateral: {law: ecpt}}
    - {name: cpt, sagittal: {law: cpt}, lateral: {law: cpt}}
    - {name: open-loop, sagittal: {law: open_loop}, lateral: {law: open_loop}}
