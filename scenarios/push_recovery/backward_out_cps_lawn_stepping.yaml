description: >-
  Push of 159 N backward and to the left (-131.4, 89.9 N) for 0.143 s from 41 % of the swing
  of step 3, lawn, CPS on both axes: case h21 of the held-out set drawn with seed 2037
  (docs/step_adjustment.md, "A tilted swing foot").
  With online step adjustment. Measured before stop 32: it falls at 6.29 s, which fixed footholds survive.
  Step 3 is moved back and out over 0.25 s, to 0.145 m behind the stance foot at the width
  limit; with the body and the swing foot pitched back by 0.09 and 0.12 rad, its heel strikes
  the lawn at 4.70 s, 0.09 s before the planned touchdown, while the foot still moves back at
  about 1.5 m/s. It lands 0.22 m ahead of its target, bounces, carries nothing in the next
  double support, and the robot falls over the left foot in step 5. With tilt_clearance it
  arrives (the _tilt_clearance twin).
  Since stop 32 (re-planned swings held to 2 m/s, and with stepping the eq. (9) anti-windup
  on every axis whose law is not CPT; docs/step_adjustment.md, "A speed limit on re-planned
  swings") it walks and arrives, as the _tilt_clearance twin does (0.011 m from its stop at
  stop 33).
model: walker
seed: 7
gait:
  steps: 6
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 3.0
controller:
  sagittal: {law: cps}
  lateral: {law: cps}
  step_adjustment: {enabled: true}
walker:
  ground: {kind: lawn}
pushes:
  - force_n: [-131.4, 89.9, 0]
    duration_s: 0.143
    start: {step: 3, phase: 0.413}
    body: pelvis
expect:
  fall: false
  arrived: true
