"""Spatial maths: transforms, rotations, RPY/ZYZ, quaternions (w, x, y, z), slerp, atan2.

All functions are batched over leading dimensions. See ``docs/conventions.md``.
"""
from armkit.spatial._check import real_array
from armkit.spatial.atan2 import notes_atan2
from armkit.spatial.euler import r2rpy, r2zyz, rpy2r, rpy2tr, zyz2r, zyz2tr
from armkit.spatial.quaternion import angvec2r, q2r, qconj, qmul, r2angvec, r2q, slerp
from armkit.spatial.transforms import (
    check_transform, is_rotation, is_transform, pose_error, rotx, roty, rotz, rt2tr, transl,
    trinv,
)

__all__ = [
    "rotx", "roty", "rotz", "transl", "rt2tr", "trinv", "is_rotation", "is_transform",
    "check_transform", "pose_error", "rpy2r", "r2rpy", "zyz2r", "r2zyz", "rpy2tr", "zyz2tr",
    "q2r", "r2q", "qmul", "qconj", "angvec2r", "r2angvec", "slerp", "notes_atan2",
    "real_array",
]
