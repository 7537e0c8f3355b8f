"""Test session setup shared by every test module."""

import os

# As the CLI does (walker_sim/cli/app.py): headless rendering needs MUJOCO_GL before MuJoCo is
# first imported. Without it, a run of test_plots.py after any module that imports mujoco
# (e.g. `pytest tests/test_walking.py tests/test_plots.py`) aborted the process in the MP4 test.
os.environ.setdefault("MUJOCO_GL", "egl")
