"""Benchmarks: the walking stack against bare MuJoCo, and the LIPM simulator."""

from walker_sim.bench.full_stack import StackBench, bench_full_stack

__all__ = ["StackBench", "bench_full_stack"]
