"""Analyses over many runs: push-recovery thresholds."""
