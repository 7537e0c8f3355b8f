"""Static gravity-torque feedforward for position servos.

A position servo with stiffness k_p settles at q = q_cmd − τ/k_p under a load torque τ, so a 46 kg
robot standing on one leg sags by about a centimetre at the hip and the swing foot strikes the
ground early. Commanding q_cmd = q_ref + τ_g/k_p, with τ_g the joint torques that hold the reference
configuration still against gravity, removes that sag.

τ_g solves the static equilibrium of the floating base, g(q) = J_c^T λ + S^T τ. With one foot in
contact the six base rows fix the contact wrench, J_b^T λ = g_b. With two, the base rows and the
planned split of the vertical load, f_z,left = α (f_z,left + f_z,right), leave the wrenches
underdetermined; the minimum-norm solution is taken, which loads the legs without squeezing them
against each other (a blend of the two one-foot equilibria would, by some 20 N m at hip and ankle
roll).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from walker_sim.core import small_linalg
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
        loaded = [foot for foot in (0, 1) if load_share[foot] > 0.0]
        jacs = [pin.getFrameJacobian(model, data, self._frames[foot], _LOCAL) for foot in loaded]
        self._tau[:] = gravity[6:]
        if len(loaded) == 1:
            wrench = small_linalg.solve(jacs[0][:, 0:6].T, gravity[0:6])
            self._tau -= jacs[0][:, 6:].T @ wrench
            return self._tau
        alpha = load_share[0]
        a = np.zeros((7, 12))
        a[0:6, 0:6] = jacs[0][:, 0:6].T
        a[0:6, 6:12] = jacs[1][:, 0:6].T
        a[6, 2] = 1.0 - alpha  # (1 − α) f_z,left − α f_z,right = 0
        a[6, 8] = -alpha
        b = np.zeros(7)
        b[0:6] = gravity[0:6]
        wrenches = small_linalg.lstsq_min_norm(a, b)
        self._tau -= jacs[0][:, 6:].T @ wrenches[0:6] + jacs[1][:, 6:].T @ wrenches[6:12]
        return self._tau
