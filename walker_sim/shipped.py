"""Files shipped beside the package in its checkout (``scenarios/``, ``assets/``).

A command's default scenario is a path relative to the checkout's root, as the README runs it.
From any other working directory it is found in the checkout the package was installed from (an
editable install, as ``pip install -e .``), where the model is found too
(:func:`walker_sim.robot.walker.default_mjcf_path`). A file of the same relative path in the
working directory comes first.
"""

from __future__ import annotations

from pathlib import Path

CHECKOUT_ROOT = Path(__file__).resolve().parents[1]
"""The folder that holds ``walker_sim/``, ``scenarios/`` and ``assets/`` in a checkout."""


def shipped_file(relative: Path) -> Path:
    """``relative`` if it exists from the working directory (or is absolute), else the same
    path under :data:`CHECKOUT_ROOT` if that exists, else ``relative`` unchanged (so that the
    error names the path the user expects)."""
    if relative.is_absolute() or relative.exists():
        return relative
    in_checkout = CHECKOUT_ROOT / relative
    return in_checkout if in_checkout.exists() else relative
