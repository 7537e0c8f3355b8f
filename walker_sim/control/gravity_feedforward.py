"""Static gravity-torque feedforward for position servos.

A position servo with stiffness k_p settles at q = q_cmd − τ/k_p under a load torque τ, so a 46 kg
robot standing on one leg sags by about a centimetre at the hip and the swing foot strikes the
ground early. Commanding q_cmd = q_ref + τ_g/k_p, with τ_g the joint torques that hold the reference
configuration still against gravity, removes that sag.

τ_g solves the static equilibrium of the floating base, g(q) = J_c^T λ + S^T τ. With one foot in
contact the six base rows fix the contact wrench, J_b^T λ = g_b; with two, the equilibria of each
foot alone are blended by the measured share of the vertical load (a convex combination of
equilibria is an equilibrium).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from walker_sim.robot.walker import WalkerModel

_LOCAL = pin.ReferenceFrame.LOCAL


class GravityFeedforward:
    """Joint torques [N m] (q_joints order) holding a configuration against gravity."""

    def __init__(self, robot: WalkerModel) -> None:
        self._model = robot.pin_model
        self._data = self._model.createData()
        self._frames = [foot.sole_frame_id for foot in robot.feet]
        self._tau = np.zeros(robot.n_joints)
        self._per_foot = np.zeros((2, robot.n_joints))
        kp = robot.mj_model.actuator_gainprm[:, 0]
        # Stiffness per joint, q_joints order (actuators are in ctrl order).
        self.stiffness_nm_per_rad = kp[robot.qpos_from_ctrl_index].copy()

    def torques(
        self, q_pin: NDArray[np.float64], load_share: tuple[float, float]
    ) -> NDArray[np.float64]:
        """τ_g for configuration `q_pin`, the feet carrying `load_share` (sums to 1)."""
        model, data = self._model, self._data
        gravity = pin.computeGeneralizedGravity(model, data, q_pin)
        pin.computeJointJacobians(model, data, q_pin)
        pin.updateFramePlacements(model, data)
        self._tau[:] = 0.0
        for foot, share in enumerate(load_share):
            if share <= 0.0:
                continue
            jac = pin.getFrameJacobian(model, data, self._frames[foot], _LOCAL)
            wrench = np.linalg.solve(jac[:, 0:6].T, gravity[0:6])
            self._tau += share * (gravity[6:] - jac[:, 6:].T @ wrench)
        return self._tau
