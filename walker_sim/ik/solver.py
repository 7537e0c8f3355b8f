"""Stack tasks and limits into one QP per tick and solve it (persistent OSQP, or qpsolvers).

The QP on the tangent velocity v [Pinocchio tangent units: m/s, rad/s; free flyer in base frame]:

    min_v  1/2 sum_k || diag(c_k) (J_k v - r_k) ||^2 + 1/2 damping ||v||^2
    s.t.   lb <= v[box_dofs] <= ub          (every BoxLimit, intersected)
           l_k <= G_k v <= u_k              (every LinearLimit)

with r_k = e_ff,k - gain_k sat(e_k) / dt the task-space velocity each task asks for (task.py).
In the standard form 1/2 v^T P v + q^T v, s.t. l <= A v <= u: P = Jw^T Jw + damping I and
q = -Jw^T rw, with Jw, rw the cost-weighted stack of every task, and A = [E_box; G].

The default backend keeps one OSQP solver for the life of the IKSolver: set up once with the full
upper triangle of P (dense over nv) and the fixed pattern of A, then per tick only the numerical
data are replaced in place and the solve is warm-started from the previous tick. Tolerances are
tight (see OSQP_SETTINGS): OSQP's defaults (1e-3) left joint velocities up to 2.5 rad/s off on
the Walker's QPs. A tick OSQP cannot solve (saturated problems: targets far out of reach, many
limits active) raises IKSolveError, or is re-solved by an optional exact fallback backend.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, NoReturn

import numpy as np
import osqp
import pinocchio as pin
import qpsolvers
import scipy.sparse as sp

from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import IKInputError, IKSolveError
from walker_sim.ik.limits import BoxLimit, LinearLimit
from walker_sim.ik.task import Task

PERSISTENT_OSQP = "osqp"
QPSOLVERS_OSQP = "osqp-qpsolvers"

OSQP_SETTINGS: Mapping[str, Any] = {
    "eps_abs": 1e-8,
    "eps_rel": 1e-8,
    "polishing": False,
    "scaling": 2,
    "warm_starting": True,
    "max_iter": 4000,
    "verbose": False,
}
"""Defaults of the persistent OSQP backend (override per key: IKSolver(osqp_settings=...)).

Tight tolerances: with OSQP's defaults (1e-3) joint velocities came out up to 2.5 rad/s off on the
Walker's QPs. Polishing is off: it failed (status -1) on QPs with saturated velocity limits, and
OSQP 1.1 prints "Polishing not needed" from C on every unconstrained solve. Two Ruiz scaling
passes instead of ten: the same accuracy here, and scaling is redone on every matrix update."""

QPSOLVERS_OPTIONS: Mapping[str, Mapping[str, Any]] = {
    "proxqp": {"eps_abs": 1e-9, "eps_rel": 0.0},
}
"""Default keyword arguments per qpsolvers backend (tighter than their defaults where needed)."""

_OSQP_SOLVED = int(osqp.SolverStatus.OSQP_SOLVED)
_OSQP_SIGINT = int(osqp.SolverStatus.OSQP_SIGINT)

# Infinite bounds are replaced by this for backends that dislike inf (quadprog, OSQP's own cap).
_BIG = 1e20


@dataclass(frozen=True)
class IKProblem:
    """The IK QP in dense form: min 1/2 v^T P v + q^T v s.t. l <= A v <= u (copies)."""

    P: np.ndarray
    q: np.ndarray
    A: np.ndarray
    l: np.ndarray
    u: np.ndarray


@dataclass
class IKTiming:
    """Wall-clock split of the last IK tick [s]."""

    kinematics_s: float = 0.0
    assembly_s: float = 0.0
    solve_s: float = 0.0

    @property
    def total_s(self) -> float:
        return self.kinematics_s + self.assembly_s + self.solve_s


@dataclass
class _Status:
    ok: bool
    status: str
    result: Any = field(default=None)


class _PersistentOsqp:
    """One OSQP solver reused every tick: same sparsity, data updated in place, warm-started."""

    def __init__(self, nv: int, a_pattern: np.ndarray, settings: Mapping[str, Any]) -> None:
        self.nv = nv
        self.settings = dict(settings)
        rows, cols = np.triu_indices(nv)
        order = np.lexsort((rows, cols))  # CSC: column-major, rows sorted in each column
        rows, cols = rows[order], cols[order]
        self._p_gather = rows * nv + cols
        self._p_indices = rows.astype(np.int64)
        self._p_indptr = np.concatenate([[0], np.cumsum(np.arange(1, nv + 1))]).astype(np.int64)
        a_rows, a_cols = np.nonzero(a_pattern.T)  # column-major walk of A
        self._a_gather = a_cols * nv + a_rows
        self._a_indices = a_cols.astype(np.int64)
        self._a_indptr = np.concatenate([[0], np.cumsum(a_pattern.sum(axis=0))]).astype(np.int64)
        self.m = a_pattern.shape[0]
        self._px = np.zeros(self._p_gather.size)
        self._ax = np.zeros(self._a_gather.size)
        self._l = np.zeros(self.m)
        self._u = np.zeros(self.m)
        self._solver: Any = None
        self._raw: Any = None

    def solve(
        self,
        P: np.ndarray,
        q: np.ndarray,
        A: np.ndarray,
        l: np.ndarray,
        u: np.ndarray,
        update_a: bool,
    ) -> tuple[np.ndarray | None, _Status]:
        # mode="clip": with the default mode, take() buffers its output
        np.take(P.reshape(-1), self._p_gather, out=self._px, mode="clip")
        np.maximum(l, -_BIG, out=self._l)
        np.minimum(u, _BIG, out=self._u)
        if self._solver is None:
            np.take(A.reshape(-1), self._a_gather, out=self._ax, mode="clip")
            self._setup(q)
        else:
            raw = self._raw
            code = raw.update_data_vec(q, self._l, self._u)
            if update_a:
                np.take(A.reshape(-1), self._a_gather, out=self._ax, mode="clip")
                code |= raw.update_data_mat(self._px, None, self._ax, None)
            else:
                code |= raw.update_data_mat(self._px, None, None, None)
            if code:
                return None, _Status(False, f"data update failed (OSQP error {code})", None)
        raw = self._raw
        raw.solve()
        info = raw.info
        if info.status_val != _OSQP_SOLVED:
            if info.status_val == _OSQP_SIGINT:
                # OSQP catches Ctrl-C while it solves and only returns this status; without
                # raising it again here the walk went on as if the key had not been pressed.
                raise KeyboardInterrupt
            return None, _Status(False, str(info.status), info)
        return raw.solution.x, _Status(True, "solved", info)

    def warm_start(self, x: np.ndarray) -> None:
        """Start the next solve from x, duals zeroed (after a tick another backend solved)."""
        if self._raw is not None:
            self._raw.warm_start(x, np.zeros(self.m))

    def _setup(self, q: np.ndarray) -> None:
        nv, m = self.nv, self.m
        P = sp.csc_matrix((self._px.copy(), self._p_indices, self._p_indptr), shape=(nv, nv))
        A = sp.csc_matrix((self._ax.copy(), self._a_indices, self._a_indptr), shape=(m, nv))
        solver = osqp.OSQP()
        solver.setup(P, q.copy(), A, self._l.copy(), self._u.copy(), **self.settings)
        self._solver = solver
        # The wrapper's update() and solve() add per-call bookkeeping (derivative caches, info
        # namespaces) that costs more than the solve itself at this size; talk to the extension.
        self._raw = solver._solver


class _Qpsolvers:
    """Any qpsolvers backend, given box limits as lb/ub and linear limits as G v <= h."""

    def __init__(
        self, name: str, nv: int, box_dofs: np.ndarray, options: Mapping[str, Any]
    ) -> None:
        self.name = name
        self.nv = nv
        self.box_dofs = box_dofs
        self.options = dict(options)
        self._lb = np.full(nv, -_BIG)
        self._ub = np.full(nv, _BIG)

    def solve(
        self,
        P: np.ndarray,
        q: np.ndarray,
        A: np.ndarray,
        l: np.ndarray,
        u: np.ndarray,
        update_a: bool,
    ) -> tuple[np.ndarray | None, _Status]:
        nb = self.box_dofs.size
        self._lb[self.box_dofs] = np.maximum(l[:nb], -_BIG)
        self._ub[self.box_dofs] = np.minimum(u[:nb], _BIG)
        G = h = None
        if A.shape[0] > nb:
            g_rows, lo, up = A[nb:], l[nb:], u[nb:]
            has_up, has_lo = np.isfinite(up), np.isfinite(lo)
            G = np.vstack([g_rows[has_up], -g_rows[has_lo]])
            h = np.concatenate([up[has_up], -lo[has_lo]])
        if self.name == "osqp":  # OSQP takes sparse matrices; qpsolvers would convert and warn
            P_in: Any = sp.csc_matrix(P)
            G_in: Any = sp.csc_matrix(G) if G is not None else None
        else:
            P_in, G_in = P, G
        problem = qpsolvers.Problem(P_in, q, G_in, h, lb=self._lb, ub=self._ub)
        with warnings.catch_warnings():
            # qpsolvers calls OSQP.solve() without raise_error, which OSQP 1.x warns about
            warnings.simplefilter("ignore", PendingDeprecationWarning)
            solution = qpsolvers.solve_problem(problem, solver=self.name, **self.options)
        if not solution.found or solution.x is None or not np.all(np.isfinite(solution.x)):
            return None, _Status(False, "not_found", solution)
        return solution.x, _Status(True, "solved", solution)


class _Unbounded(BoxLimit):
    """-inf <= v <= inf on given tangent indices: the base the other box limits are merged into."""

    def __init__(self, dofs: np.ndarray) -> None:
        self.name = "unbounded"
        self.dofs = dofs
        self._lower = np.full(dofs.size, -np.inf)
        self._upper = np.full(dofs.size, np.inf)

    def compute_bounds(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray]:
        return self._lower, self._upper


class IKSolver:
    """Builds the IK QP from tasks and limits at a configuration and solves it.

    Args:
        model: Pinocchio model (tangent dimension nv).
        tasks: Tasks in the objective; their number and dimensions are fixed for the solver's life
            (set a cost to zero to switch a task off without changing the QP's shape).
        limits: BoxLimit and LinearLimit constraints.
        dt: IK period [s]; task gains and limits are per tick of this length.
        damping: Tikhonov weight on ||v||^2 [cost^2 s^2 / rad^2]; keeps P positive definite.
        solver: "osqp" (persistent OSQP, the default fast path), "osqp-qpsolvers" (qpsolvers'
            OSQP, a fresh problem every call), or any name in qpsolvers.available_solvers.
        osqp_settings: Overrides of OSQP_SETTINGS for the persistent OSQP (and osqp-qpsolvers).
        solver_options: Keyword arguments for qpsolvers.solve_problem (other backends).
        fallback_solver: A qpsolvers backend (an exact active-set one: "daqp") that re-solves a
            tick on which the primary backend fails; counted in `fallback_count`, the primary's
            status kept in `last_primary_status`. None (default): the failure raises. OSQP
            (first-order) fails on saturated problems, with targets far out of reach and many
            limits active, where an active-set solver does not.
    """

    def __init__(
        self,
        model: pin.Model,
        tasks: Sequence[Task],
        limits: Sequence[BoxLimit | LinearLimit] = (),
        dt: float = 1e-3,
        damping: float = 1e-8,
        solver: str = PERSISTENT_OSQP,
        osqp_settings: Mapping[str, Any] | None = None,
        solver_options: Mapping[str, Any] | None = None,
        fallback_solver: str | None = None,
    ) -> None:
        if dt <= 0.0:
            raise IKInputError(f"IKSolver: dt must be > 0 [s], got {dt}")
        if damping < 0.0:
            raise IKInputError(f"IKSolver: damping must be >= 0, got {damping}")
        if not tasks:
            raise IKInputError("IKSolver: at least one task is needed")
        names = [t.name for t in tasks]
        if len(set(names)) != len(names):
            raise IKInputError(f"IKSolver: task names must be unique, got {names}")
        known = (PERSISTENT_OSQP, QPSOLVERS_OSQP, *qpsolvers.available_solvers)
        for name in (solver, fallback_solver):
            if name is not None and name not in known:
                raise IKInputError(f"IKSolver: unknown solver {name!r}; installed: {list(known)}")
        nv = model.nv
        self.model = model
        self.tasks = list(tasks)
        self.dt = float(dt)
        self.damping = float(damping)
        self.solver_name = solver
        self.box_limits = [lim for lim in limits if isinstance(lim, BoxLimit)]
        self.linear_limits = [lim for lim in limits if isinstance(lim, LinearLimit)]
        unknown = [lim for lim in limits if not isinstance(lim, BoxLimit | LinearLimit)]
        if unknown:
            raise IKInputError(f"IKSolver: limits must be BoxLimit or LinearLimit, got {unknown}")

        # Task stack: weighted Jacobian rows Jw, raw errors, and the per-row weights.
        m_t = sum(t.dim for t in self.tasks)
        self._jw = np.zeros((m_t, nv))
        self._jw_t = np.zeros((nv, m_t))
        self._error = np.zeros(m_t)
        self._rw = np.zeros(m_t)
        self._velocity = np.zeros(m_t)
        self._cost = np.zeros(m_t)
        self._cost_gain = np.zeros(m_t)
        self._clamp = np.full(m_t, np.inf)
        self._neg_clamp = np.full(m_t, -np.inf)
        self._clamped = False
        self._revisions: list[int] = [-1] * len(self.tasks)
        self._moving = [False] * len(self.tasks)
        self._cost_cols = [np.zeros((t.dim, 1)) for t in self.tasks]
        self._task_rows: list[tuple[int, Task, slice, np.ndarray, np.ndarray]] = []
        row = 0
        for i, task in enumerate(self.tasks):
            sl = slice(row, row + task.dim)
            self._task_rows.append((i, task, sl, self._jw[sl], self._error[sl]))
            row += task.dim

        # Constraint rows: one per box-bounded tangent index, then every linear limit's rows.
        box_dofs = np.unique(
            np.concatenate([lim.dofs for lim in self.box_limits] or [np.zeros(0, np.int64)])
        ).astype(np.int64)
        self.box_dofs = box_dofs
        nb = box_dofs.size
        m = nb + sum(lim.dim for lim in self.linear_limits)
        self._P = np.zeros((nv, nv))
        self._P_diag = self._P.reshape(-1)[:: nv + 1]
        self._q = np.zeros(nv)
        self._A = np.zeros((m, nv))
        self._A[np.arange(nb), box_dofs] = 1.0
        self._l = np.zeros(m)
        self._u = np.zeros(m)
        self._contradict = np.zeros(m, dtype=bool)
        # Box rows: the first entry covers them all and is copied each tick, the others merged in.
        position = {int(d): i for i, d in enumerate(box_dofs)}
        boxes = [lim for lim in self.box_limits if lim.dofs.size > 0]
        covering = [lim for lim in boxes if np.unique(lim.dofs).size == nb]
        if covering:
            boxes.remove(covering[0])
            boxes.insert(0, covering[0])
        elif boxes:
            boxes.insert(0, _Unbounded(box_dofs))
        self._box_slots: list[tuple[BoxLimit, slice | np.ndarray, np.ndarray, np.ndarray]] = []
        for lim in boxes:
            slots = np.array([position[int(d)] for d in lim.dofs], dtype=np.int64)
            if np.array_equal(slots, np.arange(slots[0], slots[0] + slots.size)):
                sl = slice(int(slots[0]), int(slots[0]) + slots.size)
                self._box_slots.append((lim, sl, self._l[sl], self._u[sl]))
            else:
                self._box_slots.append((lim, slots, self._l[:0], self._u[:0]))  # views unused
        pattern = self._A != 0.0
        self._linear_rows: list[tuple[LinearLimit, slice]] = []
        row = nb
        for lin in self.linear_limits:
            if lin.sparsity.shape != (lin.dim, nv):
                raise IKInputError(
                    f"limit {lin.name!r}: sparsity must have shape ({lin.dim}, {nv}), "
                    f"got {lin.sparsity.shape}"
                )
            pattern[row : row + lin.dim] = lin.sparsity
            self._linear_rows.append((lin, slice(row, row + lin.dim)))
            row += lin.dim

        settings = {**OSQP_SETTINGS, **(osqp_settings or {})}
        self._backend: _PersistentOsqp | _Qpsolvers
        if solver == PERSISTENT_OSQP:
            self._backend = _PersistentOsqp(nv, pattern, settings)
        elif solver == QPSOLVERS_OSQP:
            # A fresh problem every call: no warm start, so the default ten scaling passes.
            options = {k: v for k, v in settings.items() if k not in ("warm_starting", "scaling")}
            self._backend = _Qpsolvers("osqp", nv, box_dofs, {**options, **(solver_options or {})})
        else:
            options = {**QPSOLVERS_OPTIONS.get(solver, {}), **(solver_options or {})}
            self._backend = _Qpsolvers(solver, nv, box_dofs, options)
        self.fallback_solver = fallback_solver
        self._fallback = (
            _Qpsolvers(fallback_solver, nv, box_dofs, QPSOLVERS_OPTIONS.get(fallback_solver, {}))
            if fallback_solver is not None
            else None
        )
        self.fallback_count = 0  # ticks the primary backend failed and the fallback solved
        self.last_primary_status = ""  # the primary backend's status on the last solve
        self.timing = IKTiming()

    def assemble(self, configuration: Configuration) -> None:
        """Fill P, q, A, l, u at `configuration` (whose kinematics must be up to date)."""
        inv_dt = 1.0 / self.dt
        revisions, moving = self._revisions, self._moving
        any_moving = changed = False
        cost_cols = self._cost_cols
        for i, task, sl, jw, error_rows in self._task_rows:
            error, jac = task.compute_error_and_jacobian(configuration)
            if task.revision != revisions[i]:
                revisions[i] = task.revision
                self._cost[sl] = task.cost
                self._cost_gain[sl] = task.cost * (task.gain * inv_dt)
                self._clamp[sl] = task.max_feedback_error
                changed = True
                cost_cols[i] = task.cost.reshape(-1, 1).copy()
                np.multiply(jac, cost_cols[i], out=jw)
            elif not task.jacobian_is_constant:
                np.multiply(jac, cost_cols[i], out=jw)
            error_rows[:] = error
            if task.has_target_velocity:
                self._velocity[sl] = task.target_velocity
                moving[i] = any_moving = True
            elif moving[i]:
                self._velocity[sl] = 0.0
                moving[i] = False
        # rw = -c (e_ff - gain sat(e) / dt), negated so that q = Jw^T rw with no extra pass
        if changed:
            np.negative(self._clamp, out=self._neg_clamp)
            self._clamped = bool(np.isfinite(self._clamp).any())
        if self._clamped:
            np.clip(self._error, self._neg_clamp, self._clamp, out=self._error)
        np.multiply(self._error, self._cost_gain, out=self._rw)
        if any_moving:
            self._rw -= self._cost * self._velocity
        np.copyto(self._jw_t, self._jw.T)  # contiguous transpose: the product below is 2x faster
        np.dot(self._jw_t, self._jw, out=self._P)
        self._P_diag += self.damping
        np.dot(self._jw_t, self._rw, out=self._q)

        # The first box limit is copied (it covers every box row, see __init__), the rest merged.
        dt = self.dt
        for k, (lim, slots, lower, upper) in enumerate(self._box_slots):
            lo, up = lim.compute_bounds(configuration, dt)
            if isinstance(slots, slice):
                if k == 0:
                    np.copyto(lower, lo)
                    np.copyto(upper, up)
                else:
                    np.maximum(lower, lo, out=lower)
                    np.minimum(upper, up, out=upper)
            elif k == 0:
                self._l[slots] = lo
                self._u[slots] = up
            else:
                self._l[slots] = np.maximum(self._l[slots], lo)
                self._u[slots] = np.minimum(self._u[slots], up)
        for lin, rows in self._linear_rows:
            G, lo, up = lin.compute_qp_inequalities(configuration, dt)
            self._A[rows] = G
            self._l[rows] = lo
            self._u[rows] = up

    def problem(self) -> IKProblem:
        """Dense copy of the QP as last assembled."""
        return IKProblem(
            P=self._P.copy(), q=self._q.copy(), A=self._A.copy(), l=self._l.copy(), u=self._u.copy()
        )

    def task_errors(self, configuration: Configuration) -> dict[str, np.ndarray]:
        """Task name -> error e(q) at `configuration` (copies)."""
        return {t.name: t.compute_error(configuration).copy() for t in self.tasks}

    def solve(self, configuration: Configuration, time_s: float | None = None) -> np.ndarray:
        """Tangent velocity v minimising the task stack under the limits, at `configuration`.

        `configuration` must be up to date (Configuration.update called at its q). The returned
        array may be the backend's buffer: copy it to keep it past the next call.

        Raises:
            IKSolveError: the bounds contradict, or the backend found no solution; carries the
                problem, the backend status and result, `time_s` and the task errors.
        """
        t0 = time.perf_counter()
        self.assemble(configuration)
        t1 = time.perf_counter()
        nb = self.box_dofs.size
        np.greater(self._l, self._u, out=self._contradict)
        if self._contradict.any():
            i = int(np.flatnonzero(self._contradict)[0])
            where = f"tangent index {int(self.box_dofs[i])}" if i < nb else f"linear row {i - nb}"
            self._fail(
                configuration,
                time_s,
                0.0,
                "bounds_contradict",
                None,
                f"lower {self._l[i]:.6g} > upper {self._u[i]:.6g} at {where}",
            )
        v, status = self._backend.solve(
            self._P, self._q, self._A, self._l, self._u, bool(self._linear_rows)
        )
        self.last_primary_status = status.status
        if (v is None or not status.ok) and self._fallback is not None:
            v, fallback_status = self._fallback.solve(
                self._P, self._q, self._A, self._l, self._u, True
            )
            if v is not None and fallback_status.ok:
                self.fallback_count += 1
                status = fallback_status
                if isinstance(self._backend, _PersistentOsqp):
                    self._backend.warm_start(v)
        t2 = time.perf_counter()
        if v is None or not status.ok:
            self._fail(configuration, time_s, t2 - t1, status.status, status.result, "")
        self.timing.assembly_s = t1 - t0
        self.timing.solve_s = t2 - t1
        return v

    def _fail(
        self,
        configuration: Configuration,
        time_s: float | None,
        solve_time_s: float,
        status: str,
        result: Any,
        detail: str,
    ) -> NoReturn:
        raise IKSolveError(
            problem=self.problem(),
            solver=self.solver_name,
            status=status,
            result=result,
            time_s=time_s,
            solve_time_s=solve_time_s,
            task_errors=self.task_errors(configuration),
            detail=detail,
        )
