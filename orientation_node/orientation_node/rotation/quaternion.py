"""
Quaternion algebra: the Hamilton product and what follows from it.

Quaternions follow the README's "Conventions" (Hamilton, scalar first). The
Hamilton product of ``p = (p0, p)`` and ``q = (q0, q)`` is::

    p q = (p0 q0 - p . q,  p0 q + q0 p + p x q)

so ``i j = k``, ``j i = -k``, ``i i = j j = k k = -1``. The conjugate is
``q* = (w, -x, -y, -z)``, the norm ``|q| = sqrt(w² + x² + y² + z²)`` and the
inverse ``q⁻¹ = q* / |q|²``. A unit quaternion rotates a point as
``p' = q p q*``. :func:`compose` implements the composition rule of the README's
"Conventions" (``'fixed'`` and ``'moving'`` frames).

Functions that treat a quaternion as a rotation (``rotate``, ``compose``,
``angular_distance``) accept any non-zero finite quaternion and use its unit
direction; the algebra (``multiply``, ``conjugate``) works on any finite one.
"""

import math

from ._base import (_DOWN, _norm_error, _NOT_SEQUENCES, _scaled_norm, _UP, floats, real,
                    rotation_parts, RotationError, RotationOverflowError, SAFE_SQUARED_MAX,
                    SAFE_SQUARED_MIN, short_repr, UNIT_TOLERANCE, unit4)
from .matrix import quaternion_to_matrix

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Iterable, List, Sequence, Tuple

    from ._types import Quaternion, QuaternionLike, RealLike, Vector3, Vector3Like

__all__ = [
    'multiply', 'conjugate', 'inverse', 'norm', 'normalize', 'is_unit',
    'rotate', 'rotate_many', 'compose', 'angular_distance', 'FRAMES', 'check_frame',
]

#: The accepted values of the ``frame`` argument of :func:`compose`.
FRAMES = ('fixed', 'moving')

_hypot = math.hypot
_atan2 = math.atan2
_sqrt = math.sqrt
_isfinite = math.isfinite
#: compose renormalizes by the series ``1 - d/2 + 3d²/8`` of ``1/sqrt(1 + d)`` when
#: ``|d| = ||q|² - 1|`` is below this; its error ``5|d|³/16`` is then below 1e-18.
_NEWTON_RANGE = 1e-6


def _nonfinite_error(field: str, values: 'Sequence[RealLike]') -> RotationError:
    return _norm_error(field, values, 'overflows: the result is not finite',
                       RotationOverflowError)


def check_frame(frame: str) -> str:
    """
    Return ``frame`` if it is one of :data:`FRAMES` (``'fixed'``, ``'moving'``).

    >>> check_frame('moving')
    'moving'

    :raises RotationError: naming the frame (cut short if long) otherwise
    """
    if frame in FRAMES:
        return frame
    raise RotationError('frame', f"{short_repr(frame)} is not one of 'fixed', 'moving'")


def multiply(q1: 'QuaternionLike', q2: 'QuaternionLike') -> 'Quaternion':
    """
    Return the Hamilton product ``q1 q2``.

    ::

        (w1 w2 - x1 x2 - y1 y2 - z1 z2,
         w1 x2 + x1 w2 + y1 z2 - z1 y2,
         w1 y2 - x1 z2 + y1 w2 + z1 x2,
         w1 z2 + x1 y2 - y1 x2 + z1 w2)

    >>> multiply((0, 1, 0, 0), (0, 0, 1, 0))   # i j = k
    (0, 0, 0, 1)

    :param q1: quaternion ``(w, x, y, z)``, finite
    :param q2: quaternion ``(w, x, y, z)``, finite
    :returns: the product, not normalized
    :raises RotationError: if an input is not four finite numbers
    :raises RotationOverflowError: if the product of finite inputs overflows
    """
    if not ((type(q1) is tuple or type(q1) is list) and (type(q2) is tuple or type(q2) is list)):
        return multiply(floats(q1, 'q1', 4), floats(q2, 'q2', 4))
    try:
        w1, x1, y1, z1 = q1
        w2, x2, y2, z2 = q2
        w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
        x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2
        y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2
        z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2
        s = 0.0 + w + x + y + z   # 0.0 first: a huge int or a Decimal raises here
        if s < 1e999 and s > -1e999:   # finite (1e999: inf); an ordering: complex raises
            return (w, x, y, z)
    except (TypeError, ValueError, ArithmeticError):
        return multiply(floats(q1, 'q1', 4), floats(q2, 'q2', 4))
    for name, q in (('q1', q1), ('q2', q2)):
        if not all(_isfinite(c) for c in q):
            raise RotationError(name, '{} is not finite', quoted=[q])
    if _isfinite(w) and _isfinite(x) and _isfinite(y) and _isfinite(z):
        return (w, x, y, z)    # only the check's sum overflowed: the product is finite
    raise RotationOverflowError('q1', '{} times {} overflows', quoted=[q1, q2])


def conjugate(q: 'QuaternionLike') -> 'Quaternion':
    """
    Return the conjugate ``q* = (w, -x, -y, -z)``.

    >>> conjugate((0.5, 0.5, -0.5, 0.5))
    (0.5, -0.5, 0.5, -0.5)

    :raises RotationError: if ``q`` is not four finite numbers
    """
    if type(q) is not tuple and type(q) is not list:
        return conjugate(floats(q, 'quaternion', 4))
    try:
        w, x, y, z = q
        s = 0.0 + w + x + y + z   # 0.0 first: a huge int or a Decimal raises here
        if s < 1e999 and s > -1e999:   # finite (1e999: inf); an ordering: complex raises
            return (w, -x, -y, -z)
    except (TypeError, ValueError, ArithmeticError):
        return conjugate(floats(q, 'quaternion', 4))
    if not (_isfinite(w) and _isfinite(x) and _isfinite(y) and _isfinite(z)):
        raise _norm_error('quaternion', (w, x, y, z))
    return (w, -x, -y, -z)   # only the check's sum overflowed


def norm(q: 'QuaternionLike') -> float:
    """
    Return ``|q| = sqrt(w² + x² + y² + z²)`` without intermediate overflow.

    >>> norm((1, 1, 1, 1))
    2.0

    :raises RotationError: if ``q`` is not four numbers or a component is not finite
    :raises RotationOverflowError: if the norm of finite components exceeds the
        largest float (about 1.8e308), e.g. ``(1.7e308, 1.7e308, 0, 0)``
    """
    if type(q) is not tuple and type(q) is not list:
        return norm(floats(q, 'quaternion', 4))
    try:
        w, x, y, z = q
        n = _hypot(w, x, y, z)
        if n < 1e999:   # the float inf, as a constant (it loads faster than a global)
            return n
    except (TypeError, ValueError, ArithmeticError):
        return norm(floats(q, 'quaternion', 4))
    raise _norm_error('quaternion', (w, x, y, z),
                      'has a norm above the largest float (about 1.8e308)',
                      RotationOverflowError)


def normalize(q: 'QuaternionLike') -> 'Quaternion':
    """
    Return the unit quaternion ``q / |q|`` (the sign is kept).

    Exact for every finite non-zero input, however large or small its components.

    >>> normalize((0, 0, 0, 2))
    (0.0, 0.0, 0.0, 1.0)

    :raises RotationError: if ``q`` is zero, not finite, or not four numbers
    """
    # unit4's own first statements, inline (a call less); anything else is unit4's
    if type(q) is tuple or type(q) is list:
        try:
            w, x, y, z = q
            n = _hypot(w, x, y, z)
            if n > 1e-150 and n < 1e150:
                return (w / n, x / n, y / n, z / n)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return unit4(q)


def is_unit(q: 'QuaternionLike', tol: 'RealLike' = UNIT_TOLERANCE) -> bool:
    """
    Return True if ``| |q| - 1 | <= tol``.

    >>> is_unit((1.0, 0.0, 0.0, 1e-6))
    True
    >>> is_unit((1.0, 0.0, 0.0, 1e-4))
    False

    :param q: quaternion ``(w, x, y, z)``
    :param tol: accepted ``| |q| - 1 |`` (default :data:`UNIT_TOLERANCE`)
    :raises RotationError: if ``q`` is not four finite numbers
    """
    try:
        if abs(norm(q) - 1.0) <= tol:   # an array tol raises here, as the truth of many
            return True
        return False
    except RotationOverflowError:
        return False
    except RotationError:   # a ValueError, which the next clause would take for tol's
        raise
    except (TypeError, ValueError, ArithmeticError):   # tol: an array, a Decimal NaN, ...
        return is_unit(q, real(tol, 'tol'))


def inverse(q: 'QuaternionLike') -> 'Quaternion':
    """
    Return the inverse ``q⁻¹ = q* / |q|²``, so that ``q q⁻¹ = (1, 0, 0, 0)``.

    Exact to rounding for every finite non-zero ``q`` whose inverse is a float: a
    ``q`` whose ``|q|²`` is out of range is scaled by an exact power of two ``s``
    first, ``q⁻¹ = (q s)* / |q s|² · s``, so ``(1.7e308, 1.7e308, 0, 0)`` has the
    (subnormal) inverse ``(2.9e-309, -2.9e-309, -0, -0)``.

    >>> inverse((0.0, 0.0, 2.0, 0.0))
    (0.0, -0.0, -0.5, -0.0)

    :raises RotationError: if ``q`` is zero, not finite, or not four numbers
    :raises RotationOverflowError: if the inverse exceeds the float range (``|q|``
        below about 5.6e-309)
    """
    if type(q) is not tuple and type(q) is not list:
        return inverse(floats(q, 'quaternion', 4))
    try:
        w, x, y, z = q
        n2 = w * w + x * x + y * y + z * z
        if SAFE_SQUARED_MIN < n2 < SAFE_SQUARED_MAX:
            return (w / n2, -x / n2, -y / n2, -z / n2)
    except (TypeError, ValueError, ArithmeticError):
        return inverse(floats(q, 'quaternion', 4))
    w, x, y, z = floats((w, x, y, z), 'quaternion', 4)
    s, _ = _scaled_norm('quaternion', (w, x, y, z))
    ws, xs, ys, zs = w * s, x * s, y * s, z * s
    n2 = ws * ws + xs * xs + ys * ys + zs * zs
    out = (ws / n2 * s, -xs / n2 * s, -ys / n2 * s, -zs / n2 * s)
    if s == _DOWN or all(_isfinite(c) for c in out):
        return out
    raise RotationOverflowError('quaternion', '{} has an inverse beyond the largest float',
                                quoted=[(w, x, y, z)])


def rotate(q: 'QuaternionLike', p: 'Vector3Like') -> 'Vector3':
    """
    Rotate the 3-vector ``p`` by the rotation ``q``: ``p' = q p q*``.

    Computed as ``t = 2 v x p``, ``p' = p + w t + v x t`` with ``q = (w, v)``
    scaled by ``1 / |q|²``, so any non-zero ``q`` is used as its unit direction.

    >>> h = 0.5
    >>> tuple(round(c, 12) + 0.0 for c in rotate((h, h, h, h), (1.0, 0.0, 0.0)))
    (0.0, 1.0, 0.0)

    :param q: rotation ``(w, x, y, z)``, non-zero
    :param p: point ``(x, y, z)``
    :returns: the rotated point
    :raises RotationError: if ``q`` is zero or not finite, or ``p`` is not finite
    """
    # The fast path: the general path's statements where none of its checks fires
    # (rotation_parts inline), returning only what it would return; all else goes there.
    if (type(q) is tuple or type(q) is list) and (type(p) is tuple or type(p) is list):
        try:
            w, x, y, z = q
            px, py, pz = p
            n2 = 0.0 + w * w + x * x + y * y + z * z   # 0.0 first: a Decimal raises here
            if n2 > 1e-290 and n2 < 1e290:
                s = 2.0 / n2
                tx = s * (y * pz - z * py)
                ty = s * (z * px - x * pz)
                tz = s * (x * py - y * px)
                rx = px + w * tx + y * tz - z * ty
                ry = py + w * ty + z * tx - x * tz
                rz = pz + w * tz + x * ty - y * tx
                t = rx + ry + rz
                if t < 1e999 and t > -1e999:   # an ordering: a complex raises
                    return (rx, ry, rz)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _rotate(q, p)


def _rotate(q: 'QuaternionLike', p: 'Vector3Like') -> 'Vector3':
    """Take the general path of :func:`rotate`: every input, every check."""
    w, x, y, z, n2 = rotation_parts(q)
    if type(p) is not tuple and type(p) is not list:
        return rotate((w, x, y, z), floats(p, 'point', 3))
    try:
        px, py, pz = p
        s = 2.0 / n2
        tx = s * (y * pz - z * py)
        ty = s * (z * px - x * pz)
        tz = s * (x * py - y * px)
        rx = px + w * tx + y * tz - z * ty
        ry = py + w * ty + z * tx - x * tz
        rz = pz + w * tz + x * ty - y * tx
        t = rx + ry + rz
        if t - t <= 0.0:   # an ordering, which complex values do not have
            return (rx, ry, rz)
    except (TypeError, ValueError, ArithmeticError):
        return rotate(floats((w, x, y, z), 'quaternion', 4), floats(p, 'point', 3))
    return _rotate_scaled(q, (px, py, pz), 'point')


def _rotate_scaled(q: 'QuaternionLike', p: 'Sequence[RealLike]', field: str) -> 'Vector3':
    """
    Rotate a point whose rotation overflowed on the way: scaled down by 2**-600 first.

    Rotation is linear, so the point rotated at 2**-600 of its size and scaled back
    is the answer whenever that answer is a float.
    """
    x, y, z = p
    if not (_isfinite(x) and _isfinite(y) and _isfinite(z)):
        raise _norm_error(field, p)
    rx, ry, rz = rotate(q, (x * _DOWN, y * _DOWN, z * _DOWN))
    out = (rx * _UP, ry * _UP, rz * _UP)
    if all(_isfinite(c) for c in out):
        return out
    raise _nonfinite_error(field, p)


def rotate_many(q: 'QuaternionLike', points: 'Iterable[Vector3Like]') -> 'List[Vector3]':
    """
    Rotate every point of ``points`` by ``q``; return a list of ``(x, y, z)`` tuples.

    The rotation matrix is formed once, so each point costs nine multiplications.

    >>> [tuple(round(c, 12) + 0.0 for c in p) for p in rotate_many((0, 0, 0, 1), [(1, 2, 3)])]
    [(-1.0, -2.0, 3.0)]

    :param q: rotation ``(w, x, y, z)``, non-zero
    :param points: a list, tuple or other iterable (read once) of points, each three
        numbers; not a mapping, set, string or bytes
    :raises RotationError: naming ``points[i]`` for the first invalid point
    """
    if type(q) is not tuple and type(q) is not list:
        q = floats(q, 'quaternion', 4)   # read once: the retries below use q again
    (a, b, c), (d, e, f), (g, h, i) = quaternion_to_matrix(q)
    if type(points) is not list and type(points) is not tuple:
        points = _listed(points)
    if not _SEQUENCE_TYPES.issuperset(map(type, points)):
        # a point that is not a tuple or list (an array row, an iterator, a mapping, ...)
        return rotate_many(q, _points_as_floats(points))
    try:
        out = [(a * x + b * y + c * z, d * x + e * y + f * z, g * x + h * y + i * z)
               for x, y, z in points]
    except (TypeError, ValueError, ArithmeticError):
        # a point that is not three numbers, or numbers a float does not compute with
        return rotate_many(q, _points_as_floats(points))
    try:
        total = sum(map(sum, out))
        if total - total <= 0.0:   # an ordering, which complex values do not have
            return out
    except (TypeError, ValueError):   # a complex, an array's truth
        return rotate_many(q, _points_as_floats(points))
    # a non-finite input, a point whose rotation overflowed on the way, or only the
    # total overflowed: redo the points that did not come out finite
    for index, (x, y, z) in enumerate(out):
        if (x - x) + (y - y) + (z - z) != 0.0:
            out[index] = _rotate_scaled(q, tuple(points[index]), f'points[{index}]')
    return out


#: The types of point the fast path of :func:`rotate_many` unpacks.
_SEQUENCE_TYPES = frozenset((tuple, list))


def _listed(points: 'Any') -> 'List[Any]':
    """Return the points of an iterable that is not a list or tuple, as a list (read once)."""
    if not isinstance(points, _NOT_SEQUENCES):
        try:
            return list(points)
        except TypeError:
            pass
    raise RotationError('points', f'must be a sequence of points, got {short_repr(points)}')


def _points_as_floats(points: 'Iterable[Any]') -> 'List[Tuple[float, ...]]':
    """Return a list or tuple of points as tuples of floats; raise naming the first bad one."""
    return [floats(p, f'points[{index}]', 3) for index, p in enumerate(points)]


def compose(q1: 'QuaternionLike', q2: 'QuaternionLike', frame: str = 'fixed') -> 'Quaternion':
    """
    Return the rotation ``q1`` followed by ``q2``, as a unit quaternion.

    ::

        frame 'fixed':   q = q2 q1   (both rotations about the fixed axes)
        frame 'moving':  q = q1 q2   (q2 about the axes already moved by q1)

    The product is renormalized, so long chains of compositions stay unit.

    >>> import math
    >>> s = math.sqrt(0.5)
    >>> qx, qz = (s, s, 0.0, 0.0), (s, 0.0, 0.0, s)   # 90° about x, 90° about z
    >>> tuple(round(c, 12) for c in compose(qx, qz, 'fixed'))
    (0.5, 0.5, 0.5, 0.5)
    >>> tuple(round(c, 12) for c in compose(qx, qz, 'moving'))
    (0.5, 0.5, -0.5, 0.5)

    :param q1: first rotation ``(w, x, y, z)``, non-zero
    :param q2: second rotation ``(w, x, y, z)``, non-zero
    :param frame: ``'fixed'`` or ``'moving'``
    :returns: the composed unit quaternion
    :raises RotationError: for an unknown frame or a zero or non-finite input
    """
    # The fast path: the general path's statements (multiply's inline) where none of
    # its checks fires, returning only what it would return; all else goes there.
    if ((type(q1) is tuple or type(q1) is list) and (type(q2) is tuple or type(q2) is list)
            and (frame == 'fixed' or frame == 'moving')):
        try:
            if frame == 'fixed':
                w1, x1, y1, z1 = q2
                w2, x2, y2, z2 = q1
            else:
                w1, x1, y1, z1 = q1
                w2, x2, y2, z2 = q2
            w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
            x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2
            y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2
            z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2
            s = 0.0 + w + x + y + z   # multiply's check
            if s < 1e999 and s > -1e999:
                n2 = w * w + x * x + y * y + z * z
                d = n2 - 1.0
                if d < 1e-6 and d > -1e-6:   # _NEWTON_RANGE
                    s = 1.0 - 0.5 * d + 0.375 * d * d
                    return (w * s, x * s, y * s, z * s)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _compose(q1, q2, frame)


def _compose(q1: 'QuaternionLike', q2: 'QuaternionLike', frame: str) -> 'Quaternion':
    """Take the general path of :func:`compose`: every input, every check."""
    if frame == 'fixed':
        a, b = q2, q1
    elif frame == 'moving':
        a, b = q1, q2
    else:
        check_frame(frame)
    if not ((type(q1) is tuple or type(q1) is list) and (type(q2) is tuple or type(q2) is list)):
        # read once: the retries below read q1 and q2 again
        return compose(floats(q1, 'q1', 4), floats(q2, 'q2', 4), frame)
    try:
        w, x, y, z = multiply(a, b)
    except RotationOverflowError:
        # only finite non-zero factors have a product that overflows
        return compose(unit4(q1), unit4(q2), frame)
    except RotationError:
        # multiply checked the factors in product order (q2 first for 'fixed'): name
        # the first bad one in the caller's order, by position
        unit4(q1, 'q1')
        unit4(q2, 'q2')
        raise
    n2 = w * w + x * x + y * y + z * z
    d = n2 - 1.0
    if -_NEWTON_RANGE < d < _NEWTON_RANGE:
        # Second-order series of 1/sqrt(n2) about 1: error O(d³) < 1e-18 relative,
        # and exact to rounding for the d ~ 1e-16 of unit inputs.
        s = 1.0 - 0.5 * d + 0.375 * d * d
        return (w * s, x * s, y * s, z * s)
    if SAFE_SQUARED_MIN < n2 < SAFE_SQUARED_MAX:
        s = 1.0 / _sqrt(n2)
        return (w * s, x * s, y * s, z * s)
    ua = unit4(q1, 'q1')
    ub = unit4(q2, 'q2')
    return compose(ua, ub, frame)


def angular_distance(q1: 'QuaternionLike', q2: 'QuaternionLike') -> float:
    """
    Return the angle [rad] in [0, π] of the rotation that takes ``q1`` to ``q2``.

    Equal to the angle of ``q1⁻¹ q2``; ``q`` and ``-q`` are the same rotation.
    Computed as ``4 atan2(min(a, b), max(a, b))`` with ``a = |u1 - u2|``,
    ``b = |u1 + u2|`` of the unit quaternions, accurate for tiny and near-π angles.

    >>> import math
    >>> round(angular_distance((1, 0, 0, 0), (0, 0, 0, 1)), 12) == round(math.pi, 12)
    True

    :raises RotationError: if an input is zero, not finite or not four numbers
    """
    w1, x1, y1, z1 = unit4(q1, 'q1')
    w2, x2, y2, z2 = unit4(q2, 'q2')
    a = _hypot(w1 - w2, x1 - x2, y1 - y2, z1 - z2)
    b = _hypot(w1 + w2, x1 + x2, y1 + y2, z1 + z2)
    if a > b:
        a, b = b, a
    return 4.0 * _atan2(a, b)
