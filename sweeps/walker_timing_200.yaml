# 200 short full-body cases (4.6 s simulated each): the 1-worker vs 2-worker timing of issue 7
# (walker-sim sweep sweeps/walker_timing_200.yaml --workers 1 / --workers 2).
base: bases/short_walk_rigid.yaml
description: 10 forces x 20 directions, 0.1 s pelvis pushes at mid single support of step 1.
grid:
  force_n: [20, 40, 60, 80, 100, 120, 140, 160, 180, 200]
  direction_deg: [0, 18, 36, 54, 72, 90, 108, 126, 144, 162, 180, 198, 216, 234, 252, 270, 288, 306, 324, 342]
  phase: [0.5]
  duration_s: [0.1]
  step: [1]
