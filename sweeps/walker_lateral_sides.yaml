# The lateral push of the IHMC-style tests (0.35 x body weight = 158 N for 0.1 s) on both sides,
# early, mid and late in the swing of steps 2-5, under each law with fixed footholds and with
# online step adjustment, rigid ground: 8 controllers x 4 steps x 3 phases x 2 directions = 192
# cases (9.6 min on 2 workers at stop 20; 11.7 min on a host where bare MuJoCo took 33 us per
# tick). Steps 2 and 4
# swing the right foot, steps 3 and 5 the left: +y (90 deg) is toward the stance foot in steps 2
# and 4 and toward the swinging foot in steps 3 and 5.
# Results: docs/step_adjustment.md, "Lateral pushes on both sides".
base: ../scenarios/walker/nominal_ecpt_rigid.yaml
description: 158 N lateral pelvis pushes for 0.1 s, both sides, steps 2-5, each law, ankle only vs stepping.
grid:
  force_n: [158]
  direction_deg: [90, 270]
  phase: [0.3, 0.5, 0.7]
  duration_s: [0.1]
  step: [2, 3, 4, 5]
  ground: [rigid]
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
