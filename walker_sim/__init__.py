"""walker_sim: full-body humanoid simulation with enhanced-capture-point walking control."""

__version__ = "0.1.0"
