"""IK tasks: every Jacobian against finite differences on the configuration manifold."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from walker_sim.ik.com_task import ComTask
from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import FrameNotFoundError, IKInputError, TargetNotSetError
from walker_sim.ik.frame_task import FrameTask
from walker_sim.ik.orientation_task import OrientationTask
from walker_sim.ik.posture_task import PostureTask
from walker_sim.ik.task import Task
from walker_sim.robot.walker import load_walker

FD_STEP = 1e-6


@pytest.fixture(scope="module")
def walker_model() -> pin.Model:
    return load_walker().pin_model


@pytest.fixture(scope="module")
def humanoid_model() -> pin.Model:
    return pin.buildSampleModelHumanoid()


def random_q(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """A random configuration inside the joint limits, base within 1 m of the origin."""
    lower = model.lowerPositionLimit.copy()
    upper = model.upperPositionLimit.copy()
    lower[:3], upper[:3] = -1.0, 1.0
    q = pin.neutral(model)
    q[:3] = rng.uniform(-1.0, 1.0, 3)
    q[3:7] = pin.Quaternion(pin.SE3.Random().rotation).coeffs()  # (x, y, z, w)
    q[7:] = rng.uniform(lower[7:], upper[7:])
    return q


def finite_difference_jacobian(task: Task, model: pin.Model, q: np.ndarray) -> np.ndarray:
    """Central differences of e(q (+) h e_i) along every tangent direction."""
    config = Configuration(model, q)
    jac = np.zeros((task.dim, model.nv))
    for i in range(model.nv):
        dv = np.zeros(model.nv)
        dv[i] = FD_STEP
        config.update(pin.integrate(model, q, dv))
        e_plus = task.compute_error(config).copy()
        config.update(pin.integrate(model, q, -dv))
        e_minus = task.compute_error(config).copy()
        jac[:, i] = (e_plus - e_minus) / (2 * FD_STEP)
    return jac


def make_tasks(model: pin.Model, rng: np.random.Generator, foot: str, base: str) -> list[Task]:
    """Every task type, with targets away from the configuration (non-zero errors)."""
    com = ComTask()
    com.set_target(rng.uniform(-0.5, 0.5, 3))
    frame = FrameTask(model, foot, 1.0, 1.0)
    target = pin.SE3.Random()
    target.rotation = pin.exp3(rng.uniform(-1.0, 1.0, 3))  # well away from the pi cut of log3
    frame.set_target(target)
    orientation = OrientationTask(model, base)
    orientation.set_target(pin.exp3(rng.uniform(-1.0, 1.0, 3)))
    posture = PostureTask(model)
    posture.set_target(random_q(model, rng))
    return [com, frame, orientation, posture]


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("which", ["walker", "humanoid"])
def test_jacobians_match_finite_differences(
    which: str, seed: int, walker_model: pin.Model, humanoid_model: pin.Model
) -> None:
    model = walker_model if which == "walker" else humanoid_model
    foot, base = (
        ("left_sole", "pelvis") if which == "walker" else ("lleg_effector_body", "root_joint")
    )
    rng = np.random.default_rng(seed)
    q = random_q(model, rng)
    config = Configuration(model, q)
    for task in make_tasks(model, rng, foot, base):
        error, jac = task.compute_error_and_jacobian(config)
        error, jac = error.copy(), jac.copy()
        np.testing.assert_allclose(task.compute_error(config), error, atol=1e-15)
        np.testing.assert_allclose(task.compute_jacobian(config), jac, atol=1e-15)
        assert np.linalg.norm(error) > 1e-3, f"{task.name}: test needs a non-zero error"
        fd = finite_difference_jacobian(task, model, q)
        np.testing.assert_allclose(jac, fd, atol=1e-6, err_msg=task.name)


def test_frame_error_is_world_aligned(walker_model: pin.Model) -> None:
    """e = [p - p*, log3(R R*^T)], both in world axes."""
    config = Configuration(walker_model, random_q(walker_model, np.random.default_rng(7)))
    task = FrameTask(walker_model, "left_sole")
    placement = config.frame_placement(task.frame)
    offset = np.array([0.01, -0.02, 0.03])
    tilt = pin.exp3(np.array([0.0, 0.0, 0.2]))  # target yawed by +0.2 rad about world z
    task.set_target_pose(placement.translation - offset, tilt @ placement.rotation)
    error = task.compute_error(config)
    np.testing.assert_allclose(error[:3], offset, atol=1e-12)
    np.testing.assert_allclose(error[3:], [0.0, 0.0, -0.2], atol=1e-12)


def test_configuration_views_follow_updates(walker_model: pin.Model) -> None:
    rng = np.random.default_rng(3)
    config = Configuration(walker_model, random_q(walker_model, rng))
    fid = walker_model.getFrameId("right_sole")
    position, rotation = config.frame_pose_in_world(fid)
    com = config.com_position_in_world
    q = random_q(walker_model, rng)
    config.update(q)
    data = walker_model.createData()
    pin.framesForwardKinematics(walker_model, data, q)
    np.testing.assert_allclose(position, data.oMf[fid].translation, atol=1e-12)
    np.testing.assert_allclose(rotation, data.oMf[fid].rotation, atol=1e-12)
    np.testing.assert_allclose(com, pin.centerOfMass(walker_model, data, q), atol=1e-12)


def test_task_without_target_raises(walker_model: pin.Model) -> None:
    config = Configuration(walker_model)
    with pytest.raises(TargetNotSetError, match="FrameTask 'left_sole': set_target"):
        FrameTask(walker_model, "left_sole").compute_error(config)


def test_unknown_frame_is_reported_with_the_valid_ones(walker_model: pin.Model) -> None:
    with pytest.raises(FrameNotFoundError) as info:
        FrameTask(walker_model, "left_shoe")
    assert str(info.value).startswith(
        "IK task frame 'left_shoe' is not in the Pinocchio model; "
        "frames: universe, root, pelvis, imu,"
    )
    assert "left_sole" in info.value.available


def test_bad_gain_and_cost_messages(walker_model: pin.Model) -> None:
    with pytest.raises(IKInputError) as info:
        ComTask(gain=1.5)
    assert str(info.value) == "task 'com': gain must be in (0, 1], got 1.5"
    with pytest.raises(IKInputError) as info:
        ComTask(cost=[1.0, 2.0])
    assert str(info.value) == "task 'com': expected a scalar or 3 values, got shape (2,)"
    with pytest.raises(IKInputError) as info:
        PostureTask(walker_model, cost=-1.0)
    assert str(info.value) == f"task 'posture': costs must be finite and >= 0, got {[-1.0] * 18}"


def test_posture_error_slice_path_matches_manifold_difference(walker_model: pin.Model) -> None:
    """The contiguous-joint shortcut gives pin.difference restricted to the actuated joints."""
    rng = np.random.default_rng(5)
    task = PostureTask(walker_model)
    task.set_target(random_q(walker_model, rng))
    config = Configuration(walker_model, random_q(walker_model, rng))
    assert task._q_slice is not None
    expected = pin.difference(walker_model, task.target_q, config.q)[task.dofs]
    np.testing.assert_allclose(task.compute_error(config), expected, atol=1e-14)
    task._q_slice = None
    np.testing.assert_allclose(task.compute_error(config), expected, atol=1e-14)
