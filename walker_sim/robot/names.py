"""Every MJCF name of the Walker model (assets/walker/walker.xml), in one place.

The rest of the code base refers to bodies, joints, sites, sensors, actuators and keyframes through
these constants only (as mujoco_playground's ``g1_constants.py`` does), so a renamed element is a
one-line change here and a failed lookup in :func:`walker_sim.robot.walker.load_walker`.

Order matters: the joint tuples are in MuJoCo qpos order, which is also Pinocchio's configuration
order (``load_walker`` checks it).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

MODEL_NAME: Final = "walker"

# The pelvis free joint. Pinocchio's MJCF parser turns it into its free flyer of the same name.
ROOT_JOINT: Final = "root"

PELVIS_BODY: Final = "pelvis"
TORSO_BODY: Final = "torso"
HEAD_BODY: Final = "head"

SIDES: Final = ("left", "right")

# Leg joints in kinematic order, hip outwards (the hip yaw, roll and pitch axes intersect).
LEFT_LEG_JOINTS: Final = (
    "left_hip_yaw",
    "left_hip_roll",
    "left_hip_pitch",
    "left_knee",
    "left_ankle_pitch",
    "left_ankle_roll",
)
RIGHT_LEG_JOINTS: Final = (
    "right_hip_yaw",
    "right_hip_roll",
    "right_hip_pitch",
    "right_knee",
    "right_ankle_pitch",
    "right_ankle_roll",
)
LEFT_ARM_JOINTS: Final = ("left_shoulder_pitch", "left_shoulder_roll", "left_elbow")
RIGHT_ARM_JOINTS: Final = ("right_shoulder_pitch", "right_shoulder_roll", "right_elbow")

LEG_JOINTS: Final = LEFT_LEG_JOINTS + RIGHT_LEG_JOINTS
ARM_JOINTS: Final = LEFT_ARM_JOINTS + RIGHT_ARM_JOINTS
# All actuated joints, in qpos order (after the 7 free-joint coordinates).
ACTUATED_JOINTS: Final = LEG_JOINTS + ARM_JOINTS

# Each actuated joint has one position actuator of the same name.
ACTUATORS: Final = ACTUATED_JOINTS

IMU_SITE: Final = "imu"
IMU_QUAT_SENSOR: Final = "imu_quat"  # framequat of the IMU site in the world, (w, x, y, z)
IMU_GYRO_SENSOR: Final = "imu_gyro"  # angular velocity [rad/s] in the IMU site frame
IMU_ACC_SENSOR: Final = "imu_acc"  # specific force [m/s^2] in the IMU site frame (+g standing)


def joint_pos_sensor(joint: str) -> str:
    """Name of the jointpos sensor of ``joint``."""
    return f"{joint}_pos"


def joint_vel_sensor(joint: str) -> str:
    """Name of the jointvel sensor of ``joint``."""
    return f"{joint}_vel"


@dataclass(frozen=True)
class FootNames:
    """Names of one foot's elements.

    ``sole_site`` is at the centre of the sole rectangle, on the sole surface, axes parallel to
    the foot's. ``ft_site`` is the 6-axis force/torque sensor frame at the ankle centre, axes
    parallel to the sole site's; its force and torque sensors report the wrench the ankle-pitch
    link (the parent) exerts on the foot, about the site, in the site frame.
    """

    side: str
    body: str
    geom: str
    sole_site: str
    ft_site: str
    force_sensor: str
    torque_sensor: str


LEFT_FOOT: Final = FootNames(
    side="left",
    body="left_foot",
    geom="left_foot",
    sole_site="left_sole",
    ft_site="left_foot_ft",
    force_sensor="left_foot_force",
    torque_sensor="left_foot_torque",
)
RIGHT_FOOT: Final = FootNames(
    side="right",
    body="right_foot",
    geom="right_foot",
    sole_site="right_sole",
    ft_site="right_foot_ft",
    force_sensor="right_foot_force",
    torque_sensor="right_foot_torque",
)
FEET: Final = (LEFT_FOOT, RIGHT_FOOT)

# Hip-pitch link (the thigh) of each side; its origin is the hip centre.
LEFT_HIP_BODY: Final = "left_thigh"
RIGHT_HIP_BODY: Final = "right_thigh"
HIP_BODIES: Final = (LEFT_HIP_BODY, RIGHT_HIP_BODY)

KEYFRAME_STAND: Final = "stand"
KEYFRAME_WALK_READY: Final = "walk_ready"
KEYFRAMES: Final = (KEYFRAME_STAND, KEYFRAME_WALK_READY)

# Added by walker_sim.sim.scene, not part of the robot file.
FLOOR_GEOM: Final = "floor"
FLOOR_HFIELD: Final = "floor_heightfield"
FLOOR_TEXTURE: Final = "floor_checker"
FLOOR_MATERIAL: Final = "floor_material"
SKY_TEXTURE: Final = "sky"
SCENE_LIGHT: Final = "key_light"
