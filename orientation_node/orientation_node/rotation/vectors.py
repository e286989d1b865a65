"""
Rotations between vectors.

``rotation_between(a, b)`` is the shortest rotation taking the direction of
``a`` to the direction of ``b``: about the axis ``a × b`` by the angle between
them, as the unit quaternion ``(1 + â·b̂, â × b̂)`` normalized. When ``a`` and
``b`` are antiparallel (``|â + b̂|`` below :data:`ANTIPARALLEL_TOLERANCE`) every
half-turn about an axis perpendicular to ``a`` is shortest; the one chosen is
about ``â × e``, with ``e`` the coordinate axis along ``a``'s smallest component,
normalized, so the answer is deterministic.
"""

import math

from ._base import ANTIPARALLEL_TOLERANCE, canonical, unit3

__all__ = ['rotation_between']

_hypot = math.hypot


def rotation_between(a, b, tol=ANTIPARALLEL_TOLERANCE):
    """
    Return the unit quaternion ``(w, x, y, z)``, ``w >= 0``, of the shortest rotation a → b.

    >>> q = rotation_between((1.0, 0.0, 0.0), (0.0, 2.0, 0.0))   # 90° about z
    >>> tuple(round(c, 12) for c in q)
    (0.707106781187, 0.0, 0.0, 0.707106781187)
    >>> rotation_between((0.0, 0.0, 1.0), (0.0, 0.0, -1.0))      # antiparallel
    (0.0, 0.0, 1.0, 0.0)

    :param a: non-zero finite 3-vector
    :param b: non-zero finite 3-vector
    :param tol: antiparallel threshold on ``|â + b̂|``
    :raises RotationError: if a vector is zero or not finite
    """
    ax, ay, az = unit3(a, 'a')
    bx, by, bz = unit3(b, 'b')
    if _hypot(ax + bx, ay + by, az + bz) > tol:
        w = 1.0 + ax * bx + ay * by + az * bz
        x = ay * bz - az * by
        y = az * bx - ax * bz
        z = ax * by - ay * bx
        n = _hypot(w, x, y, z)
        return (w / n, x / n + 0.0, y / n + 0.0, z / n + 0.0)
    fx, fy, fz = abs(ax), abs(ay), abs(az)
    if fx <= fy and fx <= fz:
        x, y, z = 0.0, az, -ay       # a × (1, 0, 0)
    elif fy <= fz:
        x, y, z = -az, 0.0, ax       # a × (0, 1, 0)
    else:
        x, y, z = ay, -ax, 0.0       # a × (0, 0, 1)
    n = _hypot(x, y, z)
    x, y, z = x / n + 0.0, y / n + 0.0, z / n + 0.0
    return canonical((0.0, x, y, z))
