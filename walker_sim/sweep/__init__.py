"""Push-recovery sweeps: a grid of pushes over a base scenario, run in parallel, resumable."""
