"""Figures of a run's log (matplotlib, Agg): the paper's time series and top view.

:mod:`walker_sim.plots.palette` is plain data (no matplotlib import), shared with the Foxglove
scene markers so a quantity has the same colour in both.
"""
