# The IHMC-style lateral push (0.35 x body weight = 158 N for 0.1 s) between the phases of
# walker_lateral_sides.yaml: at 20, 40, 60 and 80 % of the swing of steps 2-5, on both sides,
# under each law with fixed footholds and with online step adjustment, on rigid ground and on
# the lawn: 8 controllers x 4 steps x 4 phases x 2 directions x 2 grounds = 512 cases (11.3 min on
# 2 workers at stop 43). As in walker_lateral_sides.yaml, +y (90 deg) is toward the stance foot
# in steps 2 and 4 and toward the swinging foot in steps 3 and 5.
# Results: docs/step_adjustment.md, "Lateral pushes between the tested phases".
base: ../scenarios/walker/nominal_ecpt_rigid.yaml
description: 158 N lateral pelvis pushes for 0.1 s at 20-80 % of the swing, both sides and grounds, each law, ankle only vs stepping.
grid:
  force_n: [158]
  direction_deg: [90, 270]
  phase: [0.2, 0.4, 0.6, 0.8]
  duration_s: [0.1]
  step: [2, 3, 4, 5]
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
