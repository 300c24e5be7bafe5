"""Robot models: DH rows, the frozen Robot, robot files.

Other descriptions (URDF, ...) are added as new constructors here; the kinematics reads
only the DH parameters held by :class:`Robot`.
"""
from armkit.model.files import load_robot, robot_from_dict, robot_to_dict, save_robot
from armkit.model.limits import MotionLimits, motion_limits
from armkit.model.link import Link
from armkit.model.robot import Robot

__all__ = ["Link", "MotionLimits", "Robot", "load_robot", "motion_limits", "robot_from_dict",
           "robot_to_dict", "save_robot"]
