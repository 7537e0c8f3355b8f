"""IK solver: zero motion at a met target, convergence, limits on every tick, backends agreeing,
and the typed error of an infeasible QP."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from walker_sim.ik.com_task import ComTask
from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import IKInputError, IKSolveError
from walker_sim.ik.frame_task import FrameTask
from walker_sim.ik.limits import BoxLimit, ConfigurationLimit, LinearLimit, VelocityLimit
from walker_sim.ik.orientation_task import OrientationTask
from walker_sim.ik.posture_task import PostureTask
from walker_sim.ik.solver import IKSolver, _PersistentOsqp
from walker_sim.ik.walker_ik import make_walker_ik
from walker_sim.ik.wbik import IntegrationMode, WholeBodyIK
from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker, q_pin_from_mj

EXACT = "daqp"  # an active-set solver: exact up to round-off


@pytest.fixture(scope="module")
def walker() -> WalkerModel:
    return load_walker()


@pytest.fixture(scope="module")
def q_ready(walker: WalkerModel) -> np.ndarray:
    return q_pin_from_mj(walker.keyframe_qpos(names.KEYFRAME_WALK_READY))


def tangent_of_q(model: pin.Model, q_from: np.ndarray, q_to: np.ndarray) -> np.ndarray:
    return pin.difference(model, q_from, q_to)


@pytest.mark.parametrize("solver", ["osqp", EXACT, "quadprog"])
def test_met_targets_give_zero_motion(
    walker: WalkerModel, q_ready: np.ndarray, solver: str
) -> None:
    ik, _ = make_walker_ik(walker, q_ready, solver=solver)
    for _ in range(3):
        q = ik.step().copy()
        assert np.max(np.abs(ik.velocity)) <= 1e-9
        assert np.max(np.abs(tangent_of_q(walker.pin_model, q_ready, q))) <= 1e-12


@pytest.mark.parametrize("solver", ["osqp", EXACT])
def test_single_reachable_task_error_falls_strictly_and_converges(
    walker: WalkerModel, q_ready: np.ndarray, solver: str
) -> None:
    model = walker.pin_model
    foot = FrameTask(model, walker.left_foot.sole_frame_id, 1.0, 1.0, gain=0.3)
    ik = WholeBodyIK(
        model,
        [foot],
        [ConfigurationLimit(model), VelocityLimit(model, 5.0)],
        solver=solver,
        q0=q_ready,
    )
    start = ik.configuration.frame_placement(foot.frame)
    foot.set_target_pose(
        start.translation + np.array([0.03, 0.02, 0.04]),
        pin.exp3(np.array([0.05, -0.1, 0.2])) @ start.rotation,
    )
    errors = [float(np.linalg.norm(foot.compute_error(ik.configuration)))]
    for _ in range(150):
        ik.step()
        errors.append(float(np.linalg.norm(foot.compute_error(_fresh(model, ik.q)))))
    assert errors[0] > 0.05
    # Strictly falling until round-off (1e-12), then staying at round-off.
    above = np.asarray(errors) > 1e-12
    n = int(np.argmin(above))
    assert n > 0 and not np.any(above[n:]), f"not converged: {errors[-1]:.3g}"
    falls = np.diff(errors[: n + 1])
    assert np.all(falls < 0.0), f"error rose at tick {int(np.argmax(falls >= 0.0))}"


def _fresh(model: pin.Model, q: np.ndarray) -> Configuration:
    return Configuration(model, q.copy())


@pytest.mark.parametrize("solver", ["osqp", EXACT])
def test_limits_hold_every_tick_with_targets_out_of_reach(
    walker: WalkerModel, q_ready: np.ndarray, solver: str
) -> None:
    model = walker.pin_model
    ik, tasks = make_walker_ik(walker, q_ready, solver=solver)
    limit = next(lim for lim in ik.solver.box_limits if isinstance(lim, ConfigurationLimit))
    v_max = next(lim for lim in ik.solver.box_limits if isinstance(lim, VelocityLimit))
    foot = tasks.left_foot
    start = ik.configuration.frame_placement(foot.frame)
    foot.set_target_pose(start.translation + np.array([0.8, 0.5, 0.6]), start.rotation)
    tasks.com.set_target(ik.configuration.com_position_in_world + np.array([0.0, 0.0, -0.6]))
    reached_a_limit = False
    for _ in range(400):
        q = ik.step()
        joints = q[limit.idx_q]
        assert np.all(joints >= limit.q_min - 1e-9), joints - limit.q_min
        assert np.all(joints <= limit.q_max + 1e-9), limit.q_max - joints
        assert np.all(np.abs(ik.velocity[v_max.dofs]) <= v_max.max_velocity + 1e-6)
        reached_a_limit |= bool(np.any(np.isclose(joints, limit.q_min, atol=1e-3)))
        reached_a_limit |= bool(np.any(np.isclose(joints, limit.q_max, atol=1e-3)))
    assert reached_a_limit, "targets were meant to drive some joint to its limit"
    # OSQP (first-order) fails on some of these saturated ticks; daqp re-solves them.
    assert ik.solver.fallback_count < 400
    assert np.linalg.norm(foot.compute_error(_fresh(model, ik.q))[:3]) > 0.1  # still out of reach


def _make_problem(model: pin.Model) -> tuple[list, list]:
    """The Walker task set and limits; _randomise() gives them new data."""
    tasks = [
        ComTask(),
        FrameTask(model, "left_sole"),
        FrameTask(model, "right_sole"),
        OrientationTask(model, "pelvis"),
        PostureTask(model),
    ]
    return tasks, [ConfigurationLimit(model), VelocityLimit(model, 1.0)]


def _randomise(
    model: pin.Model, tasks: list, limits: list, rng: np.random.Generator
) -> Configuration:
    """Random configuration, costs, gains, near-reachable targets and tight velocity limits."""
    q = pin.neutral(model)
    q[3:7] = pin.Quaternion(pin.exp3(rng.uniform(-0.3, 0.3, 3))).coeffs()
    q[7:] = rng.uniform(model.lowerPositionLimit[7:] + 0.1, model.upperPositionLimit[7:] - 0.1)
    config = Configuration(model, q)
    com, left, right, pelvis, posture = tasks
    com.set_cost(rng.uniform(1.0, 100.0))
    com.gain = rng.uniform(0.1, 1.0)
    com.set_target(config.com_position_in_world + rng.uniform(-0.01, 0.01, 3))
    for task in (left, right):
        task.set_cost(
            np.r_[np.full(3, rng.uniform(1.0, 100.0)), np.full(3, rng.uniform(1.0, 30.0))]
        )
        placement = config.frame_placement(task.frame)
        task.set_target_pose(
            placement.translation + rng.uniform(-0.01, 0.01, 3),
            pin.exp3(rng.uniform(-0.02, 0.02, 3)) @ placement.rotation,
            rng.uniform(-0.1, 0.1, 6),
        )
    pelvis.set_cost(rng.uniform(1.0, 10.0))
    pelvis.set_target(pin.exp3(rng.uniform(-0.05, 0.05, 3)))
    posture.set_cost(rng.uniform(0.01, 1.0))
    posture.set_target(pin.neutral(model))
    limits[1].set_max_velocity(rng.uniform(0.5, 3.0))
    return config


def test_persistent_osqp_matches_exact_solver_on_random_problems(walker: WalkerModel) -> None:
    """One persistent OSQP solver, re-used across unrelated problems (poor warm starts)."""
    model = walker.pin_model
    rng = np.random.default_rng(11)
    tasks, limits = _make_problem(model)
    _randomise(model, tasks, limits, rng)
    osqp_solver = IKSolver(model, tasks, limits, solver="osqp")
    exact = IKSolver(model, tasks, limits, solver=EXACT)
    active = 0
    for _ in range(30):
        config = _randomise(model, tasks, limits, rng)
        v_osqp = osqp_solver.solve(config).copy()
        v_exact = exact.solve(config).copy()
        np.testing.assert_allclose(v_osqp, v_exact, atol=1e-4, rtol=0.0)
        problem = exact.problem()
        active += int(np.sum(np.isclose(np.abs(problem.A @ v_exact), problem.u, atol=1e-9)))
    assert active > 0, "the random problems were meant to hit velocity limits"


@pytest.mark.parametrize("solver", ["quadprog", "proxqp", "osqp-qpsolvers"])
def test_other_backends_match_exact_solver(
    walker: WalkerModel, q_ready: np.ndarray, solver: str
) -> None:
    ik, tasks = make_walker_ik(walker, q_ready, solver=solver)
    ref, _ = make_walker_ik(walker, q_ready, solver=EXACT)
    com0 = ik.configuration.com_position_in_world.copy()
    for k in range(20):
        target = com0 + np.array([0.0, 2e-5 * k, -1e-5 * k])  # 2 cm/s sideways, 1 cm/s down
        tasks.com.set_target(target)
        ref_tasks = ref.tasks[0]
        assert isinstance(ref_tasks, ComTask)
        ref_tasks.set_target(target)
        ik.step()
        ref.step()
        np.testing.assert_allclose(ik.velocity, ref.velocity, atol=1e-4, rtol=0.0)


def test_measured_mode_fed_its_own_output_equals_reference_mode(
    walker: WalkerModel, q_ready: np.ndarray
) -> None:
    ref_ik, ref_tasks = make_walker_ik(walker, q_ready, mode=IntegrationMode.REFERENCE)
    meas_ik, meas_tasks = make_walker_ik(walker, q_ready, mode="measured")
    com0 = ref_ik.configuration.com_position_in_world.copy()
    q_measured = q_ready.copy()
    for k in range(50):
        target = com0 + np.array([0.0, 0.0004 * k, 0.0])
        ref_tasks.com.set_target(target)
        meas_tasks.com.set_target(target)
        q_ref = ref_ik.step()
        q_measured = meas_ik.step(q_measured).copy()
        np.testing.assert_allclose(q_measured, q_ref, atol=1e-9)
    with pytest.raises(IKInputError, match="MEASURED mode needs the measured q"):
        meas_ik.step()
    with pytest.raises(IKInputError, match="REFERENCE mode takes no measured q"):
        ref_ik.step(q_measured)


class _PushLimit(BoxLimit):
    """v[dof] >= 5 rad/s: contradicts a 1 rad/s velocity limit."""

    def __init__(self, dof: int) -> None:
        self.name = "push"
        self.dofs = np.array([dof])

    def compute_bounds(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray]:
        return np.array([5.0]), np.array([np.inf])


class _SumLimit(LinearLimit):
    """v_a + v_b >= 1 and v_a + v_b <= -1, on two different rows: infeasible only jointly."""

    def __init__(self, nv: int, a: int, b: int) -> None:
        self.name = "sum"
        self.dim = 2
        self.G = np.zeros((2, nv))
        self.G[:, [a, b]] = 1.0
        self.sparsity = self.G != 0.0

    def compute_qp_inequalities(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self.G, np.array([1.0, -np.inf]), np.array([np.inf, -1.0])


def _walker_tasks(model: pin.Model, config: Configuration) -> list:
    com = ComTask()
    foot = FrameTask(model, "left_sole")
    for task in (com, foot):
        task.set_target_from_configuration(config)
    return [com, foot]


def test_contradictory_bounds_raise_typed_error(walker: WalkerModel, q_ready: np.ndarray) -> None:
    model = walker.pin_model
    config = Configuration(model, q_ready)
    dof = int(model.joints[model.getJointId("left_knee")].idx_v)
    solver = IKSolver(
        model, _walker_tasks(model, config), [VelocityLimit(model, 1.0), _PushLimit(dof)]
    )
    with pytest.raises(IKSolveError) as info:
        solver.solve(config, time_s=1.25)
    err = info.value
    assert err.status == "bounds_contradict"
    assert err.solver == "osqp"
    assert err.time_s == 1.25
    assert err.result is None
    row = int(np.flatnonzero(solver.box_dofs == dof)[0])
    assert err.problem.l[row] == 5.0 and err.problem.u[row] == 1.0
    assert set(err.task_errors) == {"com", "left_sole"}
    assert str(err).startswith(
        "IK QP at t=1.2500 s: backend 'osqp' returned status 'bounds_contradict' "
        f"(lower 5 > upper 1 at tangent index {dof}); nv=24, constraints=18; task errors: com |e|=0"
    )


@pytest.mark.parametrize("solver", ["osqp", EXACT])
def test_infeasible_linear_constraints_raise_typed_error(
    walker: WalkerModel, q_ready: np.ndarray, solver: str
) -> None:
    model = walker.pin_model
    config = Configuration(model, q_ready)
    a = int(model.joints[model.getJointId("left_knee")].idx_v)
    b = int(model.joints[model.getJointId("right_knee")].idx_v)
    ik_solver = IKSolver(
        model,
        _walker_tasks(model, config),
        [VelocityLimit(model, 10.0), _SumLimit(model.nv, a, b)],
        solver=solver,
    )
    with pytest.raises(IKSolveError) as info:
        ik_solver.solve(config)
    err = info.value
    expected_status = "primal infeasible" if solver == "osqp" else "not_found"
    assert err.status == expected_status
    assert err.result is not None
    assert err.problem.A.shape == (18 + 2, model.nv)
    np.testing.assert_array_equal(err.problem.A[18:, [a, b]], np.ones((2, 2)))
    np.testing.assert_array_equal(err.problem.l[18:], [1.0, -np.inf])
    assert err.solve_time_s > 0.0
    assert err.time_s is None
    np.testing.assert_allclose(err.task_errors["com"], 0.0, atol=1e-15)


def test_unknown_solver_is_rejected(walker: WalkerModel) -> None:
    with pytest.raises(IKInputError, match=r"unknown solver 'cvxopt'; installed: \['osqp', "):
        IKSolver(walker.pin_model, [ComTask()], solver="cvxopt")


def test_assembled_qp_matches_the_stacked_formula(walker: WalkerModel) -> None:
    """P = sum J^T C^2 J + damping I, q = -sum J^T C^2 r, r = e_ff - gain sat(e) / dt, after
    costs, gains, clamps and target velocities change between ticks (the solver caches them)."""
    model = walker.pin_model
    rng = np.random.default_rng(21)
    tasks, limits = _make_problem(model)
    config = _randomise(model, tasks, limits, rng)
    solver = IKSolver(model, tasks, limits, dt=1e-3, damping=1e-4, solver=EXACT)
    solver.assemble(config)
    for tick in range(4):
        if tick % 2 == 0:  # new data everywhere
            config = _randomise(model, tasks, limits, rng)
            tasks[0].set_max_feedback_error(1e-3 if tick else 1.0)
            tasks[3].gain = 0.5 + 0.2 * tick
        else:  # only the configuration moves: the cached weights must still be applied
            q = config.q.copy()
            q[7:] += rng.uniform(-0.05, 0.05, model.nq - 7)
            config = Configuration(model, q)
        solver.assemble(config)
        P = 1e-4 * np.eye(model.nv)
        q = np.zeros(model.nv)
        for task in tasks:
            error, jac = (a.copy() for a in task.compute_error_and_jacobian(config))
            clamped = np.clip(error, -task.max_feedback_error, task.max_feedback_error)
            r = task.target_velocity - task.gain * clamped / 1e-3
            w2 = task.cost**2
            P += jac.T @ (w2[:, None] * jac)
            q -= jac.T @ (w2 * r)
        problem = solver.problem()
        np.testing.assert_allclose(problem.P, P, rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(problem.q, q, rtol=1e-12, atol=1e-6)


def test_ctrl_c_that_osqp_caught_is_raised_again(walker: WalkerModel, q_ready: np.ndarray) -> None:
    """OSQP handles SIGINT itself while it solves and returns the status OSQP_SIGINT; the walk
    then went on as if Ctrl-C had not been pressed. The solver raises it again."""
    import osqp

    model = walker.pin_model
    config = Configuration(model, q_ready)
    solver = IKSolver(model, _walker_tasks(model, config), [VelocityLimit(model, 1.0)])
    solver.solve(config, time_s=0.0)  # sets the persistent OSQP up
    backend = solver._backend
    assert isinstance(backend, _PersistentOsqp)
    raw = backend._raw

    class _InterruptedSolve:
        """The extension object, except that its solve ends as if Ctrl-C came during it."""

        info = type("Info", (), {"status_val": int(osqp.SolverStatus.OSQP_SIGINT)})()

        def __getattr__(self, name: str) -> object:
            return getattr(raw, name)

        def solve(self) -> None:
            raw.solve()

    backend._raw = _InterruptedSolve()
    with pytest.raises(KeyboardInterrupt):
        solver.solve(config, time_s=0.001)
