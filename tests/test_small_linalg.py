"""The per-tick solves give numpy.linalg's results to the bit, and numpy's errors."""

from __future__ import annotations

import numpy as np
import pytest

from walker_sim.core import small_linalg


def test_solve_is_numpy_solve_to_the_bit_on_views_and_copies() -> None:
    rng = np.random.default_rng(7)
    for n in (3, 6):
        for _ in range(200):
            a = rng.normal(size=(6, 18))[0:n, 0:n]  # a strided view, as the estimator passes
            b = rng.normal(size=n)
            expected = np.linalg.solve(a, b)
            assert small_linalg.solve(a, b).tobytes() == expected.tobytes()
            at = rng.normal(size=(6, 18))[:, 0:n].T[:, 0:n]  # a transposed view (feedforward)
            assert small_linalg.solve(at, b).tobytes() == np.linalg.solve(at, b).tobytes()


def test_lstsq_is_numpy_lstsq_to_the_bit_also_rank_deficient() -> None:
    rng = np.random.default_rng(8)
    for _ in range(200):
        a = rng.normal(size=(7, 12))
        b = rng.normal(size=7)
        expected = np.linalg.lstsq(a, b, rcond=None)[0]
        assert small_linalg.lstsq_min_norm(a, b).tobytes() == expected.tobytes()
    a = rng.normal(size=(7, 12))
    a[6] = a[5]  # rank 6: the cut-off decides, as in numpy
    b = rng.normal(size=7)
    expected = np.linalg.lstsq(a, b, rcond=None)[0]
    assert small_linalg.lstsq_min_norm(a, b).tobytes() == expected.tobytes()


@pytest.mark.filterwarnings("ignore:invalid value encountered")  # the fast path's, then numpy's
def test_singular_system_raises_numpys_error() -> None:
    with pytest.raises(np.linalg.LinAlgError):
        small_linalg.solve(np.zeros((3, 3)), np.ones(3))
