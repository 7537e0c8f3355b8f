"""Swing trajectories: boundary conditions, apex height and re-planning continuity."""

from __future__ import annotations

import numpy as np

from walker_sim.control.swing import SwingTrajectory


def _swing() -> SwingTrajectory:
    return SwingTrajectory.plan(
        1.0, 0.84, np.array([0.0, -0.1, 0.0]), np.array([0.5, -0.1, 0.1]), height_m=0.05
    )


def test_swing_starts_and_ends_at_rest_on_its_footholds() -> None:
    swing = _swing()
    p, v = swing.horizontal(1.0)
    np.testing.assert_allclose(p, [0.0, -0.1, 0.0], atol=1e-12)
    np.testing.assert_allclose(v, 0.0, atol=1e-12)
    p, v = swing.horizontal(1.84)
    np.testing.assert_allclose(p, [0.5, -0.1, 0.1], atol=1e-12)
    np.testing.assert_allclose(v, 0.0, atol=1e-10)
    assert swing.height(1.0) == (0.0, 0.0)
    z_end, dz_end = swing.height(1.84)
    assert abs(z_end) < 1e-12 and abs(dz_end) < 1e-12


def test_apex_height_at_mid_swing() -> None:
    z, dz = _swing().height(1.42)
    assert abs(z - 0.05) < 1e-12 and abs(dz) < 1e-9


def test_rates_match_finite_differences() -> None:
    swing = _swing()
    for t in np.linspace(1.05, 1.8, 7):
        h = 1e-6
        p_plus, _ = swing.horizontal(t + h)
        p_minus, _ = swing.horizontal(t - h)
        _, v = swing.horizontal(t)
        np.testing.assert_allclose((p_plus - p_minus) / (2 * h), v, atol=1e-6)
        z_plus, _ = swing.height(t + h)
        z_minus, _ = swing.height(t - h)
        assert abs((z_plus - z_minus) / (2 * h) - swing.height(t)[1]) < 1e-6


def test_replanning_from_the_current_state_is_continuous() -> None:
    swing = _swing()
    t = 1.3
    p, v = swing.horizontal(t)
    h = 1e-5
    a = (swing.horizontal(t + h)[1] - swing.horizontal(t - h)[1]) / (2 * h)
    new = SwingTrajectory.plan(
        t, 1.84 - t, p, np.array([0.6, -0.2, 0.1]), 0.05, start_velocity=v, start_acceleration=a
    )
    p2, v2 = new.horizontal(t)
    np.testing.assert_allclose(p2, p, atol=1e-12)
    np.testing.assert_allclose(v2, v, atol=1e-12)
    np.testing.assert_allclose(new.horizontal(1.84)[0], [0.6, -0.2, 0.1], atol=1e-10)
