"""
Axis-angle and rotation-vector representations.

A rotation by the angle ``φ`` [rad] about the unit axis ``û`` (right-handed) has,
in the seed text's notation, the matrix::

    R = I cos φ + û ûᵀ vers φ + ũ sin φ,    vers φ = 1 - cos φ

where ``ũ`` is the skew-symmetric cross-product matrix of ``û``, and the Euler
parameters (unit quaternion, scalar first)::

    e0 = cos(φ/2),   (e1, e2, e3) = û sin(φ/2)

The seed's inverse, ``cos φ = (tr R - 1)/2`` and ``ũ = (R - Rᵀ) / (2 sin φ)``,
loses all accuracy near ``φ = 0`` and fails at ``φ = π``; here matrices go
through the Shepperd quaternion instead and the angle is ``2 atan2(|v|, w)``,
exact over the whole range (Kahan's ``atan2`` form of the angle between vectors;
W. Kahan, "How futile are mindless assessments of roundoff in floating-point
computation?", 2006, §12).

Canonical outputs: a unit axis and an angle in ``[0, π]``; whenever the returned
angle is ``math.pi`` the axis's first non-zero component is positive (decided on
the returned angle, so it holds for inputs whose ``w`` is 6e-17 as well as 0);
the identity is angle ``0`` about :data:`IDENTITY_AXIS` ``(1, 0, 0)``. A rotation
vector is ``axis * angle``.
"""

import math

from ._base import (_fmt, _norm_error, _scaled_norm, finite_number, flip_at_pi, floats,
                    IDENTITY_AXIS, ORTHONORMAL_TOLERANCE, real, RotationError,
                    RotationOverflowError, SAFE_NORM_MAX, SAFE_NORM_MIN, unit3)
from .matrix import matrix_to_quaternion

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from ._types import (AxisAngle, Matrix3, MatrixLike, Quaternion, QuaternionLike, RealLike,
                         Vector3, Vector3Like)

__all__ = [
    'axis_angle_to_matrix', 'matrix_to_axis_angle',
    'axis_angle_to_quaternion', 'quaternion_to_axis_angle',
    'rotation_vector_to_quaternion', 'quaternion_to_rotation_vector',
    'axis_angle_to_rotation_vector',
]

_hypot = math.hypot
_sin = math.sin
_cos = math.cos
_atan2 = math.atan2
_PI = math.pi
_isfinite = math.isfinite


def axis_angle_to_matrix(axis: 'Vector3Like', angle: 'RealLike') -> 'Matrix3':
    """
    Return ``R = I cos φ + û ûᵀ vers φ + ũ sin φ`` for the axis ``û`` and angle ``φ``.

    Seed Example 1, the cube turned by π/4 about its diagonal (1, 1, 1):

    >>> import math
    >>> R = axis_angle_to_matrix((1, 1, 1), math.pi / 4)
    >>> for row in R:
    ...     print([round(v, 6) for v in row])
    [0.804738, -0.310617, 0.505879]
    [0.505879, 0.804738, -0.310617]
    [-0.310617, 0.505879, 0.804738]

    :param axis: rotation axis, any non-zero finite length
    :param angle: rotation angle [rad], finite
    :returns: 3×3 rotation matrix, rows as tuples
    :raises RotationError: if the axis is zero or not finite, or the angle not finite
    """
    # The fast path: the general path's statements (unit3 and finite_number inline) where
    # none of its checks fires, returning what it would return; all else goes there.
    if type(axis) is tuple or type(axis) is list:
        try:
            x, y, z = axis
            n = _hypot(x, y, z)
            f = angle * 1.0
            if n > 1e-150 and n < 1e150 and f - f <= 0.0 and type(f) is float:
                x = x / n
                y = y / n
                z = z / n
                c = _cos(f)
                s = _sin(f)
                v = 1.0 - c
                xv = x * v
                yv = y * v
                zv = z * v
                xy = xv * y
                xz = xv * z
                yz = yv * z
                xs = x * s
                ys = y * s
                zs = z * s
                return ((c + xv * x, xy - zs, xz + ys),
                        (xy + zs, c + yv * y, yz - xs),
                        (xz - ys, yz + xs, c + zv * z))
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _axis_angle_to_matrix(axis, angle)


def _axis_angle_to_matrix(axis: 'Vector3Like', angle: 'RealLike') -> 'Matrix3':
    """Take the general path of :func:`axis_angle_to_matrix`: every input, every check."""
    x, y, z = unit3(axis, 'axis')
    angle = finite_number(angle, 'angle')
    c = _cos(angle)
    s = _sin(angle)
    v = 1.0 - c
    xv = x * v
    yv = y * v
    zv = z * v
    xy = xv * y
    xz = xv * z
    yz = yv * z
    xs = x * s
    ys = y * s
    zs = z * s
    return ((c + xv * x, xy - zs, xz + ys),
            (xy + zs, c + yv * y, yz - xs),
            (xz - ys, yz + xs, c + zv * z))


def axis_angle_to_quaternion(axis: 'Vector3Like', angle: 'RealLike') -> 'Quaternion':
    """
    Return the unit quaternion ``(cos(φ/2), û sin(φ/2))``, made canonical (``w >= 0``).

    >>> import math
    >>> q = axis_angle_to_quaternion((0, 0, 2), math.pi / 2)
    >>> tuple(round(c, 12) for c in q)
    (0.707106781187, 0.0, 0.0, 0.707106781187)

    :param axis: rotation axis, any non-zero finite length
    :param angle: rotation angle [rad], finite
    :returns: unit quaternion ``(w, x, y, z)`` with ``w >= 0``
    :raises RotationError: if the axis is zero or not finite, or the angle not finite
    """
    # The fast path: the general path's statements where none of its checks fires,
    # returning what it would return; all else goes there.
    if type(axis) is tuple or type(axis) is list:
        try:
            x, y, z = axis
            n = _hypot(x, y, z)
            if n > 1e-150 and n < 1e150 and angle - angle == 0.0:
                h = 0.5 * angle
                w = _cos(h)
                s = _sin(h)
                if w < 0.0:
                    w = -w
                    s = -s
                return (w, x / n * s + 0.0, y / n * s + 0.0, z / n * s + 0.0)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _axis_angle_to_quaternion(axis, angle)


def _axis_angle_to_quaternion(axis: 'Vector3Like', angle: 'RealLike') -> 'Quaternion':
    """Take the general path of :func:`axis_angle_to_quaternion`: every input, every check."""
    # unit3 and finite_number inlined for the common case (this is the node's per-input
    # call); anything else goes through them, for their checks and error messages, with
    # ``axis`` itself: only a tuple or a list is read here, and those can be read again
    # (an int beyond the float range, a Decimal or a complex raises in the try: the same;
    # an axis that is not a tuple or list goes to unit3 as it is)
    ok = type(axis) is tuple or type(axis) is list
    if ok:
        try:
            x, y, z = axis
            n = _hypot(x, y, z)
            ok = SAFE_NORM_MIN < n < SAFE_NORM_MAX and angle - angle == 0.0
            if ok:
                x, y, z = x / n, y / n, z / n
                h = 0.5 * angle
                w = _cos(h)
        except (TypeError, ValueError, ArithmeticError):
            ok = False
    if not ok:
        x, y, z = unit3(axis, 'axis')
        angle = finite_number(angle, 'angle')
        h = 0.5 * angle
        w = _cos(h)
    s = _sin(h)
    if w < 0.0:
        w = -w
        s = -s
    # w is never 0.0 (cos of a float never is), so no tie-break at w = 0 is needed
    return (w, x * s + 0.0, y * s + 0.0, z * s + 0.0)


def quaternion_to_axis_angle(q: 'QuaternionLike') -> 'AxisAngle':
    """
    Return ``(axis, angle)``: unit axis and angle [rad] in ``[0, π]`` of ``q``.

    ``angle = 2 atan2(|v|, |w|)`` for ``q = (w, v)``, accurate near 0 and π;
    ``q`` and ``-q`` give the same result. The identity gives ``IDENTITY_AXIS``
    and 0; whenever the returned angle is ``math.pi`` the axis's first non-zero
    component is positive.

    >>> quaternion_to_axis_angle(axis_angle_to_quaternion((-1, 0, 0), math.pi))
    ((1.0, 0.0, 0.0), 3.141592653589793)

    >>> quaternion_to_axis_angle((0.0, 0.0, -1.0, 0.0))
    ((0.0, 1.0, 0.0), 3.141592653589793)

    :param q: quaternion ``(w, x, y, z)``, non-zero
    :raises RotationError: if ``q`` is zero, not finite or not four numbers
    """
    # The fast path: the general path's statements where none of its checks fires and
    # the angle is below π (where the tie-break is), returning what it would return;
    # all else goes there. Its w + n is finite exactly where w is (n is in range).
    if type(q) is tuple or type(q) is list:
        try:
            w, x, y, z = q
            n = _hypot(x, y, z)
            if n > 1e-150 and n < 1e150 and w < 1e999 and w > -1e999:
                if w < 0.0:
                    w = -w
                    n = -n
                angle = 2.0 * _atan2(abs(n), w)
                if angle < _PI:
                    return (x / n + 0.0, y / n + 0.0, z / n + 0.0), angle
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _quaternion_to_axis_angle(q)


def _quaternion_to_axis_angle(q: 'QuaternionLike') -> 'AxisAngle':
    """Take the general path of :func:`quaternion_to_axis_angle`: every input, every check."""
    if type(q) is not tuple and type(q) is not list:
        return quaternion_to_axis_angle(floats(q, 'quaternion', 4))
    try:
        w, x, y, z = q
        n = _hypot(x, y, z)
        t = w + n
        finite = t - t == 0.0
        if finite and SAFE_NORM_MIN < n < SAFE_NORM_MAX:
            if w < 0.0:   # in the try: a complex w has no order
                w = -w
                n = -n
            angle = 2.0 * _atan2(abs(n), w)
            # The tie-break is decided on the returned angle, not on w == 0: every |w|
            # below ~1e-16 |v| already rounds the angle to math.pi. It goes by the returned
            # components: one that underflows to 0.0 there (5e-324 / 10) leaves the sign
            # to the next.
            if angle == _PI and flip_at_pi(x / n, y / n, z / n):
                n = -n
            return (x / n + 0.0, y / n + 0.0, z / n + 0.0), angle
    except (TypeError, ValueError, ArithmeticError):
        return quaternion_to_axis_angle(floats(q, 'quaternion', 4))
    w, x, y, z = floats((w, x, y, z), 'quaternion', 4)
    if not finite:
        # a non-finite component, or finite ones whose sum overflowed: rescale those
        scale, _ = _scaled_norm('quaternion', (w, x, y, z))
        return quaternion_to_axis_angle((w * scale, x * scale, y * scale, z * scale))
    if n == 0.0:
        if w == 0.0:
            raise _norm_error('quaternion', (w, x, y, z))
        return IDENTITY_AXIS, 0.0
    if n < 1.0 and abs(w) > SAFE_NORM_MIN:
        # Tiny vector part of a near-identity rotation: atan2 keeps the tiny
        # angle, and the axis is the direction of the vector part.
        x, y, z = unit3((x, y, z))   # finite and non-zero: cannot fail
        if w < 0.0:
            x, y, z = -x, -y, -z
        return (x + 0.0, y + 0.0, z + 0.0), 2.0 * _atan2(n, abs(w))
    # All of q tiny, or a huge component: rescale the whole quaternion exactly.
    scale, _ = _scaled_norm('quaternion', (w, x, y, z))
    return quaternion_to_axis_angle((w * scale, x * scale, y * scale, z * scale))


def matrix_to_axis_angle(m: 'MatrixLike', tol: 'RealLike' = ORTHONORMAL_TOLERANCE) -> 'AxisAngle':
    """
    Return ``(axis, angle)`` of a rotation matrix, robust near ``φ = 0`` and ``φ = π``.

    Goes through :func:`matrix_to_quaternion` (Shepperd) and
    :func:`quaternion_to_axis_angle`, so the angle is in ``[0, π]`` and the axis
    sign at an angle of ``math.pi`` is deterministic (first non-zero component positive).

    >>> axis, angle = matrix_to_axis_angle(((1, 0, 0), (0, -1, 0), (0, 0, -1)))
    >>> axis, round(angle, 12)
    ((1.0, 0.0, 0.0), 3.14159265359)

    :param m: 3×3 rotation matrix, rows as sequences
    :param tol: accepted ``|R Rᵀ - I|_F`` (default :data:`ORTHONORMAL_TOLERANCE`)
    :raises RotationError: if ``m`` is not a rotation within ``tol``
    """
    return quaternion_to_axis_angle(matrix_to_quaternion(m, tol))


def rotation_vector_to_quaternion(v: 'Vector3Like') -> 'Quaternion':
    """
    Return the unit quaternion (``w >= 0``) of the rotation vector ``v = axis * angle``.

    The zero vector is the identity rotation ``(1, 0, 0, 0)``.

    >>> import math
    >>> q = rotation_vector_to_quaternion((math.pi, 0.0, 0.0))
    >>> tuple(round(c, 12) for c in q)
    (0.0, 1.0, 0.0, 0.0)

    :param v: rotation vector [rad], finite
    :raises RotationError: if ``v`` is not three finite numbers
    :raises RotationOverflowError: if its length (the angle) exceeds the largest float
    """
    if type(v) is not tuple and type(v) is not list:
        return rotation_vector_to_quaternion(floats(v, 'rotation_vector', 3))
    try:
        x, y, z = v
        angle = _hypot(x, y, z)
        if SAFE_NORM_MIN < angle < SAFE_NORM_MAX:
            h = 0.5 * angle
            w = _cos(h)
            s = _sin(h) / angle
            if w < 0.0:
                w = -w
                s = -s
            return (w, x * s + 0.0, y * s + 0.0, z * s + 0.0)
    except (TypeError, ValueError, ArithmeticError):
        return rotation_vector_to_quaternion(floats(v, 'rotation_vector', 3))
    x, y, z = floats((x, y, z), 'rotation_vector', 3)
    if angle == 0.0:
        return (1.0, 0.0, 0.0, 0.0)
    if not angle < math.inf:
        raise _norm_error('rotation_vector', (x, y, z),
                          'has a length (the angle) above the largest float',
                          RotationOverflowError)
    if angle < 1.0:
        # |v| < SAFE_NORM_MIN: sin(|v|/2) = |v|/2 exactly in floating point.
        return (1.0, 0.5 * x + 0.0, 0.5 * y + 0.0, 0.5 * z + 0.0)
    return axis_angle_to_quaternion((x, y, z), angle)


def quaternion_to_rotation_vector(q: 'QuaternionLike') -> 'Vector3':
    """
    Return the rotation vector ``axis * angle`` [rad] of ``q``, with ``|v|`` in ``[0, π]``.

    >>> quaternion_to_rotation_vector((1.0, 0.0, 0.0, 0.0))
    (0.0, 0.0, 0.0)

    :raises RotationError: if ``q`` is zero, not finite or not four numbers
    """
    # quaternion_to_axis_angle's axis is unit and its angle in [0, π], so the product
    # is finite and needs none of axis_angle_to_rotation_vector's checks. The fast path:
    # its statements inline where none of its checks fires and the angle is below π
    # (where its tie-break is), the same floats; all else goes through it.
    if type(q) is tuple or type(q) is list:
        try:
            w, x, y, z = q
            n = _hypot(x, y, z)
            if n > 1e-150 and n < 1e150 and w < 1e999 and w > -1e999:
                if w < 0.0:
                    w = -w
                    n = -n
                angle = 2.0 * _atan2(abs(n), w)
                if angle < _PI:
                    return ((x / n + 0.0) * angle, (y / n + 0.0) * angle, (z / n + 0.0) * angle)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _quaternion_to_rotation_vector(q)


def _quaternion_to_rotation_vector(q: 'QuaternionLike') -> 'Vector3':
    """Take the general path of :func:`quaternion_to_rotation_vector`: every input, every check."""
    (x, y, z), angle = quaternion_to_axis_angle(q)
    return (x * angle, y * angle, z * angle)


def axis_angle_to_rotation_vector(axis: 'Vector3Like', angle: 'RealLike') -> 'Vector3':
    """
    Return ``axis * angle`` for a unit ``axis`` (as the outputs here have).

    The axis is not checked to be unit; only the product is checked to be finite.

    >>> axis_angle_to_rotation_vector((0.0, 0.0, 1.0), 0.5)
    (0.0, 0.0, 0.5)

    :raises RotationError: if ``axis`` is not three numbers or ``angle`` not a number
    :raises RotationOverflowError: if a component of the product exceeds the largest float
    """
    if type(axis) is not tuple and type(axis) is not list:
        return axis_angle_to_rotation_vector(floats(axis, 'axis', 3), real(angle, 'angle'))
    try:
        x, y, z = axis
        v = (x * angle, y * angle, z * angle)
        # an ordering, which complex values do not have
        if (v[0] - v[0]) + (v[1] - v[1]) + (v[2] - v[2]) <= 0.0:
            return v
    except (TypeError, ValueError, ArithmeticError):
        return axis_angle_to_rotation_vector(floats(axis, 'axis', 3), real(angle, 'angle'))
    x, y, z = floats((x, y, z), 'axis', 3)   # Decimals: the message quotes floats
    angle = real(angle, 'angle')
    for c in (x, y, z):
        if not _isfinite(c):
            raise RotationError('axis', f'{_fmt((x, y, z))} is not finite')
    if not _isfinite(angle):
        raise RotationError('angle', f'{angle!r} is not finite')
    raise RotationOverflowError('axis', f'{_fmt((x, y, z))} times angle {angle!r} is not finite')
