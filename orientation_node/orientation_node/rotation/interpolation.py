"""
Spherical linear interpolation of rotations.

``slerp(q1, q2, t)`` walks the shortest great arc from ``q1`` to ``q2`` (or to
``-q2``, the same rotation, whichever is nearer) at constant angular speed::

    θ = 2 atan2(|u1 - u2|, |u1 + u2|)          (the 4-D angle, in [0, π/2])
    slerp = sin((1 - t) θ)/sin θ · u1 + sin(t θ)/sin θ · u2

with unit ``u1``, ``u2``. The ``atan2`` form of ``θ`` stays accurate for nearly
equal inputs, where ``acos(u1 · u2)`` loses half the digits; nearly opposite
rotations (3-D angle near π) are at ``θ`` near π/2, far from any division by
zero. ``t`` must be in ``[0, 1]``.

Methods as published:

* K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH '85,
  Computer Graphics 19(3):245-254, 1985 (slerp).
* W. Kahan, "How futile are mindless assessments of roundoff in floating-point
  computation?", 2006, §12 (the ``2 atan2(|u - v|, |u + v|)`` angle between
  unit vectors, used here instead of ``acos(u · v)``).
"""

import math

from ._base import finite_number, RotationError, unit4

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from ._types import Quaternion, QuaternionLike, RealLike

__all__ = ['slerp', 'slerp_arc']

_sin = math.sin
_atan2 = math.atan2
_hypot = math.hypot
_PI = math.pi
#: Below this sin θ (inputs equal to within rounding) the weights ``sin(tθ)/sin θ``
#: would divide by (nearly) zero; their limits ``1 - t`` and ``t`` are used instead.
_MIN_SIN = 1e-300
#: A spun angle (θ plus half turns) whose sine is below this is a whole number of half
#: turns: the arc's plane is undefined there and :func:`slerp_arc` returns its start
#: (four machine epsilons, the threshold of tf_transformations' ``quaternion_slerp``).
_HALF_TURNS_SIN = 4.0 * 2.220446049250313e-16


def slerp(q1: 'QuaternionLike', q2: 'QuaternionLike', t: 'RealLike') -> 'Quaternion':
    """
    Return the unit quaternion a fraction ``t`` of the shortest way from ``q1`` to ``q2``.

    >>> import math
    >>> s = math.sqrt(0.5)
    >>> q = slerp((1.0, 0.0, 0.0, 0.0), (s, 0.0, 0.0, s), 0.5)   # half of 90° about z
    >>> tuple(round(c, 12) for c in q)
    (0.923879532511, 0.0, 0.0, 0.382683432365)

    :param q1: start rotation ``(w, x, y, z)``, non-zero
    :param q2: end rotation ``(w, x, y, z)``, non-zero
    :param t: fraction in ``[0, 1]``; 0 gives ``q1``, 1 gives ``q2`` or ``-q2``
    :returns: unit quaternion
    :raises RotationError: if ``t`` is outside ``[0, 1]`` or an input is invalid
    """
    # The fast path: the general path's statements (unit4 and slerp_arc inline) where
    # none of its checks fires, returning what it would return; all else goes there.
    # slerp_arc's test for a whole number of half turns is left out: without spin the
    # angle is at most π/2 (the shorter way), where it never holds.
    if (type(q1) is tuple or type(q1) is list) and (type(q2) is tuple or type(q2) is list):
        try:
            w1, x1, y1, z1 = q1
            w2, x2, y2, z2 = q2
            n1 = _hypot(w1, x1, y1, z1)
            n2 = _hypot(w2, x2, y2, z2)
            if (0.0 <= t * 1.0 <= 1.0 and n1 > 1e-150 and n1 < 1e150
                    and n2 > 1e-150 and n2 < 1e150):
                w1, x1, y1, z1 = w1 / n1, x1 / n1, y1 / n1, z1 / n1
                w2, x2, y2, z2 = w2 / n2, x2 / n2, y2 / n2, z2 / n2
                if w1 * w2 + x1 * x2 + y1 * y2 + z1 * z2 < 0.0:
                    w2 = -w2
                    x2 = -x2
                    y2 = -y2
                    z2 = -z2
                theta = 2.0 * _atan2(_hypot(w1 - w2, x1 - x2, y1 - y2, z1 - z2),
                                     _hypot(w1 + w2, x1 + x2, y1 + y2, z1 + z2))
                s = _sin(theta)
                if s > _MIN_SIN:
                    a = _sin((1.0 - t) * theta) / s
                    b = _sin(t * theta) / s
                    w = a * w1 + b * w2
                    x = a * x1 + b * x2
                    y = a * y1 + b * y2
                    z = a * z1 + b * z2
                    n = _hypot(w, x, y, z)
                    return (w / n, x / n, y / n, z / n)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _slerp(q1, q2, t)


def _slerp(q1: 'QuaternionLike', q2: 'QuaternionLike', t: 'RealLike') -> 'Quaternion':
    """Take the general path of :func:`slerp`: every input, every check."""
    try:
        inside = 0.0 <= t * 1.0 <= 1.0   # * 1.0: a Decimal raises, and is converted below
    except (TypeError, ValueError, ArithmeticError):   # not a float (None, a string, a Decimal)
        inside = False
    if not inside:
        t0 = t
        t = finite_number(t, 't')
        if not 0.0 <= t <= 1.0:
            raise RotationError('t', f'{t0!r} is outside [0, 1]')
    w, x, y, z = slerp_arc(unit4(q1, 'q1'), unit4(q2, 'q2'), t)
    n = _hypot(w, x, y, z)
    return (w / n, x / n, y / n, z / n)


def slerp_arc(u1: 'Quaternion', u2: 'Quaternion', t: 'RealLike', spin: int = 0,
              shortest: bool = True) -> 'Quaternion':
    """
    Return the point a fraction ``t`` along the great arc from ``u1`` to ``u2`` (unit inputs).

    The one computation of the angle and the weights: :func:`slerp` checks and
    normalizes around it, and :func:`orientation_node.transformations.quaternion_slerp`
    calls it with tf_transformations' options. ``t`` may be any finite number
    (outside ``[0, 1]`` it extrapolates); ``spin`` adds that many half turns to the
    4-D angle; ``shortest`` first negates ``u2`` when it is farther than ``-u2``.
    Where the spun angle is a whole non-zero number of half turns the arc is
    undefined and ``u1`` is returned. The result is unit up to rounding, not normalized.

    >>> [round(c, 12) for c in slerp_arc((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), 0.5)]
    [0.707106781187, 0.0, 0.0, 0.707106781187]

    :param u1: start, unit ``(w, x, y, z)``, unchecked
    :param u2: end, unit ``(w, x, y, z)``, unchecked
    :param t: fraction, finite
    :param spin: whole number of extra half turns of the 4-D angle
    :param shortest: take the shorter way (``u2`` or ``-u2``)
    """
    w1, x1, y1, z1 = u1
    w2, x2, y2, z2 = u2
    if shortest and w1 * w2 + x1 * x2 + y1 * y2 + z1 * z2 < 0.0:
        w2 = -w2
        x2 = -x2
        y2 = -y2
        z2 = -z2
    theta = 2.0 * _atan2(_hypot(w1 - w2, x1 - x2, y1 - y2, z1 - z2),
                         _hypot(w1 + w2, x1 + x2, y1 + y2, z1 + z2))
    if spin:
        theta += spin * _PI
    s = _sin(theta)
    if abs(theta) > 1.0 and abs(s) < _HALF_TURNS_SIN:
        return (w1, x1, y1, z1)
    if abs(s) > _MIN_SIN:
        a = _sin((1.0 - t) * theta) / s
        b = _sin(t * theta) / s
    else:
        a = 1.0 - t
        b = t  # type: ignore[assignment]  # t as given, any real number
    return (a * w1 + b * w2, a * x1 + b * x2, a * y1 + b * y2, a * z1 + b * z2)
