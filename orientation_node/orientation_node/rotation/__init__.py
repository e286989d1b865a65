"""
Rotations in plain Python: conversions, composition and interpolation.

Standard library only (no numpy, no ROS), so ``import orientation_node.rotation``
works in any Python 3.8+.

Conventions, stated once for the whole package:

* Angles in radians; right-handed frames; a positive angle turns
  counter-clockwise seen from the tip of the axis (REP-103).
* Quaternions are Hamilton, **scalar first**: ``(w, x, y, z)``, the seed text's
  Euler parameters ``(e0, e1, e2, e3)`` with ``e0 = cos(φ/2)`` and
  ``e_i = u_i sin(φ/2)``. (ROS messages order them ``x, y, z, w``; only
  :mod:`orientation_node.conversions` reorders.)
* Matrices are 3×3 tuples of row tuples acting on column vectors, ``p' = R p``.
* Vectors are 3-sequences; results are tuples of floats.
* Euler sequences are three letters from ``xyz``: lower case extrinsic (fixed
  axes), upper case intrinsic (moving axes); see :mod:`.euler`.
* Composition of a first rotation ``q1`` then ``q2``: ``'fixed'`` frame
  ``q = q2 q1``; ``'moving'`` frame ``q = q1 q2``.
* Canonical outputs: a rotation built from scratch (from a matrix, axis-angle,
  Euler angles, rotation vector) is a unit quaternion with ``w >= 0``; at
  ``w == 0`` the first non-zero of ``x, y, z`` is positive. Axis-angle outputs
  have a unit axis and an angle in ``[0, π]``; the identity is angle 0 about
  :data:`IDENTITY_AXIS` ``(1, 0, 0)``.
* Bad input raises :class:`RotationError` (a ``ValueError``) naming the
  argument and the value; nothing silently falls back to the identity.
* Tolerances are named module constants, each overridable by keyword.

Modules: :mod:`.quaternion` (algebra, rotate, compose), :mod:`.axis_angle`
(axis-angle, rotation vectors), :mod:`.matrix`, :mod:`.euler`,
:mod:`.interpolation` (slerp), :mod:`.pose`, :mod:`.vectors`, :mod:`.representations`
(every representation at once).
"""

from ._base import (ANTIPARALLEL_TOLERANCE, canonical, GIMBAL_LOCK_TOLERANCE, IDENTITY_AXIS,
                    ORTHONORMAL_TOLERANCE, RotationError, RotationOverflowError,
                    UNIT_TOLERANCE)
# helpers for the project's own modules (policy, conversions, transformations), not in __all__
from ._base import finite3, finite_number, quaternion_text, unit3, WXYZ  # noqa: F401
from .axis_angle import (axis_angle_to_matrix, axis_angle_to_quaternion,
                         axis_angle_to_rotation_vector, matrix_to_axis_angle,
                         quaternion_to_axis_angle, quaternion_to_rotation_vector,
                         rotation_vector_to_quaternion)
from .euler import check_sequence, euler_to_quaternion, quaternion_to_euler, SEQUENCES
from .interpolation import slerp
from .matrix import check_matrix, IDENTITY_MATRIX, matrix_to_quaternion, quaternion_to_matrix
from .pose import compose_pose_list, compose_poses, IDENTITY_POSE, invert_pose, pose_axes
from .quaternion import (angular_distance, check_frame, compose, conjugate, FRAMES, inverse,
                         is_unit, multiply, norm, normalize, rotate, rotate_many)
from .representations import Representations, representations
from .vectors import rotation_between

#: The identity rotation.
IDENTITY = (1.0, 0.0, 0.0, 0.0)

# The names for users. Helpers the project's own modules use (finite3, finite_number,
# unit3, quaternion_text, WXYZ) stay importable from here but are not part of it.
__all__ = [
    'ANTIPARALLEL_TOLERANCE', 'FRAMES', 'GIMBAL_LOCK_TOLERANCE', 'IDENTITY', 'IDENTITY_AXIS',
    'IDENTITY_MATRIX', 'IDENTITY_POSE', 'ORTHONORMAL_TOLERANCE', 'Representations',
    'RotationError', 'RotationOverflowError', 'SEQUENCES', 'UNIT_TOLERANCE', 'angular_distance',
    'axis_angle_to_matrix', 'axis_angle_to_quaternion', 'axis_angle_to_rotation_vector',
    'canonical', 'check_frame', 'check_matrix', 'check_sequence', 'compose', 'compose_pose_list',
    'compose_poses', 'conjugate', 'euler_to_quaternion', 'inverse', 'invert_pose', 'is_unit',
    'matrix_to_axis_angle', 'matrix_to_quaternion', 'multiply', 'norm', 'normalize', 'pose_axes',
    'quaternion_to_axis_angle', 'quaternion_to_euler', 'quaternion_to_matrix',
    'quaternion_to_rotation_vector', 'representations', 'rotate', 'rotate_many',
    'rotation_between', 'rotation_vector_to_quaternion', 'slerp',
]
