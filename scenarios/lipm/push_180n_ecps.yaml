description: The paper's 180 N +x push for 0.2 s at 20 % of step 3 (Sec. IV.A, Figs. 11-12), ecps on both axes. The paper reports a recovery; here the 36-40 N s impulse moves the CP about 0.26 m, beyond the foot's 0.095 m reach, and the walk falls (see the paper report).
model: lipm
controller:
  sagittal: {law: ecps}
  lateral: {law: ecps}
pushes:
  - force_n: [180, 0, 0]
    duration_s: 0.2
    start: {step: 3, phase: 0.2}
expect:
  fall: true
