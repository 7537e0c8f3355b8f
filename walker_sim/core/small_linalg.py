"""Solves of a handful of unknowns, every tick, without numpy.linalg's Python wrapper.

On a 3x3 or 7x12 system, ``numpy.linalg.solve`` and ``numpy.linalg.lstsq`` spend most of their time
in argument checks and an ``errstate`` context, not in LAPACK (measured here: 6.3 µs for a 3x3
solve, of which the LAPACK gufunc is 1.8 µs; 29 µs for a 7x12 least-squares problem). These call
the very gufuncs numpy.linalg calls (LAPACK ``gesv`` and ``gelsd``), with the same arguments, so
their results are numpy.linalg's to the bit (``tests/test_small_linalg.py``). A result that is not
finite (a singular matrix, a NaN input) is recomputed by numpy.linalg, which raises its
``LinAlgError`` or returns its own answer: the errors are numpy's too (after a RuntimeWarning
"invalid value" from the first attempt, which runs without numpy's ``errstate``).

Inputs must be float64 arrays; the callers own them and pass them as they are.
"""

from __future__ import annotations

import importlib
import math
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray


def _load_gufuncs() -> Any:
    """numpy's private gufunc module, which numpy.linalg calls (same name in 1.x and 2.x)."""
    try:
        return importlib.import_module("numpy.linalg._umath_linalg")
    except ImportError:  # pragma: no cover - a numpy that moved it: use the public functions
        return None


_umath_linalg = _load_gufuncs()

_EPS = float(np.finfo(np.float64).eps)


def solve(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """x with a x = b, a square (n, n), b a vector (n,): ``numpy.linalg.solve(a, b)``."""
    if _umath_linalg is not None:
        x: NDArray[np.float64] = _umath_linalg.solve1(a, b, signature="dd->d")
        if math.isfinite(float(x.sum())):
            return x
    return cast(NDArray[np.float64], np.linalg.solve(a, b))


def lstsq_min_norm(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Minimum-norm least-squares x of a x = b, b a vector: ``numpy.linalg.lstsq(a, b)[0]``.

    The default cut-off of numpy (``rcond=None``: eps times the larger dimension of a).
    """
    if _umath_linalg is not None:
        m, n = a.shape
        rcond = _EPS * max(m, n)
        x = _umath_linalg.lstsq(a, b[:, np.newaxis], rcond, signature="ddd->ddid")[0]
        if math.isfinite(float(x.sum())):
            result: NDArray[np.float64] = x[:, 0]
            return result
    return cast(NDArray[np.float64], np.linalg.lstsq(a, b, rcond=None)[0])
