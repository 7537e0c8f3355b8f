# 24 short full-body cases (4.6 s simulated each): the 1-worker vs 2-worker timing of issue 7.
base: bases/short_walk_rigid.yaml
grid:
  force_n: [30, 60, 90, 120, 150, 180]
  direction_deg: [0, 90, 180, 270]
  phase: [0.5]
  duration_s: [0.1]
  step: [1]
