"""
Euler angles in all 12 sequences, to and from unit quaternions.

A sequence is three letters from ``xyz``:

* lower case, e.g. ``'xyz'``: **extrinsic**, rotations about the fixed axes, in
  order: first about fixed x by ``angles[0]``, then fixed y, then fixed z, so
  ``q = q_z(a2) q_y(a1) q_x(a0)``. ``'xyz'`` is ROS roll-pitch-yaw.
* upper case, e.g. ``'ZYX'``: **intrinsic**, each rotation about the axes moved by
  the ones before: ``q = q_Z(a0) q_Y(a1) q_X(a2)``. Intrinsic ``'ZYX'`` with
  ``(yaw, pitch, roll)`` is the same rotation as extrinsic ``'xyz'`` with
  ``(roll, pitch, yaw)``.

Tait-Bryan sequences (all three axes differ: xyz xzy yxz yzx zxy zyx) return the
middle angle in ``[-π/2, π/2]``; proper Euler sequences (first axis repeated:
xyx xzx yxy yzy zxz zyz) return it in ``[0, π]``; the first and third angles are
in ``(-π, π]``. At a singularity (middle angle within
:data:`GIMBAL_LOCK_TOLERANCE` of ±π/2, resp. 0 or π) only the sum or the
difference of the first and third angles is defined: the middle angle is
returned as exactly its singular value, the third angle is set to 0, the first
carries the rotation, and ``gimbal_lock`` is True. The returned angles then
describe the input rotation to within the middle angle's distance from the
singular value (at most the tolerance, as a rotation angle).

Both directions use one closed form for every sequence, driven by a table of
axis indices (no per-call loops or matrices). With the intrinsic axes
``(i, j, k)`` of parity ``ε`` and half-angle sines and cosines ``s, c``::

    Tait-Bryan:  w   = c0 c1 c2 - ε s0 s1 s2     v_i = s0 c1 c2 + ε c0 s1 s2
                 v_j = c0 s1 c2 - ε s0 c1 s2     v_k = ε s0 s1 c2 + c0 c1 s2
    proper:      w   = c1 cos(θ+)    v_i = c1 sin(θ+)
                 v_j = s1 cos(θ-)    v_m = ε s1 sin(θ-),   θ± = (a0 ± a2)/2

and the inverse reads ``θ±`` back with ``atan2`` from the same combinations.

Methods as published:

* E. Bernardes and S. Viollet, "Quaternion to Euler angles conversion: A
  direct, general and computationally efficient method", PLoS ONE
  17(11):e0276302, 2022 (the closed-form extraction of :func:`quaternion_to_euler`:
  the middle angle from ``2 atan2(|(c, d)|, |(a, b)|)``, the outer ones from the
  half-sum and half-difference ``θ±``, for all sequences through one axis table).
* K. Shoemake, "Euler angle conversion", Graphics Gems IV, 1994 (the axis-index
  and parity encoding of the 24 sequences).
"""

import math

from ._base import (_norm_error, canonical, floats, GIMBAL_LOCK_TOLERANCE,
                    real, RotationError, short_repr, unit4)

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Dict, Tuple

    from ._types import Quaternion, QuaternionLike, RealLike, Vector3, Vector3Like

    #: (i, j, k, eps, proper, extrinsic) of a sequence, as _table builds them.
    _Entry = Tuple[int, int, int, int, bool, bool]

__all__ = ['euler_to_quaternion', 'quaternion_to_euler', 'check_sequence', 'SEQUENCES']

_sin = math.sin
_cos = math.cos
_atan2 = math.atan2
_hypot = math.hypot
_PI = math.pi
_TWO_PI = 2.0 * math.pi
_HALF_PI = 0.5 * math.pi
_INF = math.inf
_isfinite = math.isfinite

_AXIS = {'x': 1, 'y': 2, 'z': 3}


def _table() -> 'Dict[str, _Entry]':
    """Build {sequence: (i, j, k, eps, proper, extrinsic)} with intrinsic axis order."""
    table = {}
    for first in 'xyz':
        for second in 'xyz':
            if second == first:
                continue
            for third in 'xyz':
                if third == second:
                    continue
                for extrinsic in (True, False):
                    seq = first + second + third
                    if not extrinsic:
                        seq = seq.upper()
                    # Extrinsic (a, b, c) about (i, j, k) = intrinsic (c, b, a) about (k, j, i).
                    axes = (third, second, first) if extrinsic else (first, second, third)
                    i, j, k = (_AXIS[a] for a in axes)
                    proper = i == k
                    m = 6 - i - j  # the axis not used by i and j
                    eps = 1 if (i, j, m) in ((1, 2, 3), (2, 3, 1), (3, 1, 2)) else -1
                    table[seq] = (i, j, k if not proper else m, eps, proper, extrinsic)
    return table


_SEQ = _table()
#: The 12 extrinsic and 12 intrinsic sequence names.
SEQUENCES = tuple(sorted(_SEQ))


def _lookup(sequence: str) -> '_Entry':
    try:
        return _SEQ[sequence]
    except (KeyError, TypeError):
        pass
    raise RotationError(
        'sequence', f'{short_repr(sequence)} is not one of the 24 Euler sequences: three '
        "letters from 'xyz', no letter twice in a row, all lower case (extrinsic) or all upper "
        "case (intrinsic), e.g. 'xyz', 'ZYX', 'zxz'")


def check_sequence(sequence: str) -> str:
    """
    Return ``sequence`` if it names one of the 24 Euler sequences.

    >>> check_sequence('ZYX')
    'ZYX'

    :raises RotationError: naming the sequence otherwise
    """
    _lookup(sequence)
    return sequence


def euler_to_quaternion(angles: 'Vector3Like', sequence: str = 'xyz',
                        signed: bool = False) -> 'Quaternion':
    """
    Return the unit quaternion ``(w, x, y, z)``, ``w >= 0``, of three Euler angles.

    With ``signed=True`` the sign is left as the product of the three elementary
    rotations ``(cos(a/2), sin(a/2) e)`` gives it (``w`` may be negative), which is
    what tf_transformations and transforms3d return.

    >>> import math
    >>> q = euler_to_quaternion((0.0, 0.0, math.pi / 2), 'xyz')   # yaw 90°
    >>> tuple(round(c, 12) for c in q)
    (0.707106781187, 0.0, 0.0, 0.707106781187)
    >>> q2 = euler_to_quaternion((math.pi / 2, 0.0, 0.0), 'ZYX')
    >>> tuple(round(c, 12) for c in q2)
    (0.707106781187, 0.0, 0.0, 0.707106781187)

    :param angles: three finite angles [rad], in sequence order
    :param sequence: e.g. ``'xyz'`` (extrinsic) or ``'ZYX'`` (intrinsic)
    :raises RotationError: for an unknown sequence or angles that are not three
        finite numbers
    """
    # The fast path: the general path's statements where none of its checks fires,
    # returning only what it would return; all else goes there. Its check of the
    # angles is left out: an infinite angle makes cos raise, a NaN makes w NaN, which
    # none of the returns below takes.
    if type(angles) is tuple or type(angles) is list:
        try:
            i, j, k, eps, proper, extrinsic = _SEQ[sequence]
            if extrinsic:
                a2, a1, a0 = angles
            else:
                a0, a1, a2 = angles
            if proper:
                h1 = 0.5 * a1
                c1 = _cos(h1)
                s1 = _sin(h1)
                hp = 0.5 * a0 + 0.5 * a2
                hm = 0.5 * a0 - 0.5 * a2
                w = c1 * _cos(hp)
                vi = c1 * _sin(hp)
                vj = s1 * _cos(hm)
                vk = s1 * _sin(hm) if eps > 0 else -s1 * _sin(hm)   # eps * s1 * ..., exactly
            else:
                h = 0.5 * a0
                c0 = _cos(h)
                s0 = _sin(h)
                h = 0.5 * a1
                c1 = _cos(h)
                s1 = _sin(h)
                h = 0.5 * a2
                c2 = _cos(h)
                s2 = _sin(h)
                c0c1 = c0 * c1
                s0s1 = s0 * s1
                c0s1 = c0 * s1
                s0c1 = s0 * c1
                if eps > 0:
                    w = c0c1 * c2 - s0s1 * s2
                    vi = s0c1 * c2 + c0s1 * s2
                    vj = c0s1 * c2 - s0c1 * s2
                    vk = s0s1 * c2 + c0c1 * s2
                else:
                    w = c0c1 * c2 + s0s1 * s2
                    vi = s0c1 * c2 - c0s1 * s2
                    vj = c0s1 * c2 + s0c1 * s2
                    vk = c0c1 * s2 - s0s1 * c2
            # (x, y, z) has vi at index i, vj at j, vk at k
            if i == 3:   # first: xyz and ZYX (roll, pitch, yaw) have i = 3, j = 2
                if j == 2:
                    x, y, z = vk, vj, vi
                else:
                    x, y, z = vj, vk, vi
            elif i == 1:
                if j == 2:
                    x, y, z = vi, vj, vk
                else:
                    x, y, z = vi, vk, vj
            elif j == 1:
                x, y, z = vj, vi, vk
            else:
                x, y, z = vk, vi, vj
            if not signed:   # w == 0 (the tie-break) and NaN: the general path's
                if w > 0.0:
                    return (w, x + 0.0, y + 0.0, z + 0.0)
                if w < 0.0:
                    return (-w, 0.0 - x, 0.0 - y, 0.0 - z)
            elif w == w:   # not NaN
                return (w + 0.0, x + 0.0, y + 0.0, z + 0.0)
        except (KeyError, TypeError, ValueError, ArithmeticError):
            pass
    return _euler_to_quaternion(angles, sequence, signed)


def _euler_to_quaternion(angles: 'Vector3Like', sequence: str, signed: bool) -> 'Quaternion':
    """Take the general path of :func:`euler_to_quaternion`: every input, every check."""
    i, j, k, eps, proper, extrinsic = _lookup(sequence)
    if type(angles) is not tuple and type(angles) is not list:
        return euler_to_quaternion(floats(angles, 'angles', 3), sequence, signed)
    try:
        if extrinsic:
            a2, a1, a0 = angles
        else:
            a0, a1, a2 = angles
        t = a0 + a1 + a2
        t = t - t   # in the try: strings add up, but do not subtract
        if not t == 0.0 and not (_isfinite(a0) and _isfinite(a1) and _isfinite(a2)):
            raise _norm_error('angles', tuple(angles))
        if proper:
            h1 = 0.5 * a1
            c1 = _cos(h1)
            s1 = _sin(h1)
            # halves first: (a0 ± a2) / 2 without overflow for angles near the float limit
            hp = 0.5 * a0 + 0.5 * a2
            hm = 0.5 * a0 - 0.5 * a2
            w = c1 * _cos(hp)
            vi = c1 * _sin(hp)
            vj = s1 * _cos(hm)
            vk = eps * s1 * _sin(hm)
        else:
            h = 0.5 * a0
            c0 = _cos(h)
            s0 = _sin(h)
            h = 0.5 * a1
            c1 = _cos(h)
            s1 = _sin(h)
            h = 0.5 * a2
            c2 = _cos(h)
            s2 = _sin(h)
            c0c1 = c0 * c1
            s0s1 = s0 * s1
            c0s1 = c0 * s1
            s0c1 = s0 * c1
            if eps > 0:
                w = c0c1 * c2 - s0s1 * s2
                vi = s0c1 * c2 + c0s1 * s2
                vj = c0s1 * c2 - s0c1 * s2
                vk = s0s1 * c2 + c0c1 * s2
            else:
                w = c0c1 * c2 + s0s1 * s2
                vi = s0c1 * c2 - c0s1 * s2
                vj = c0s1 * c2 + s0c1 * s2
                vk = c0c1 * s2 - s0s1 * c2
        q = [w, 0.0, 0.0, 0.0]
        q[i] = vi
        q[j] = vj
        q[k] = vk
        if signed:
            return (w + 0.0, q[1] + 0.0, q[2] + 0.0, q[3] + 0.0)
        if w < 0.0:
            return (-w, 0.0 - q[1], 0.0 - q[2], 0.0 - q[3])
        if w == 0.0:
            return canonical(q)
        return (w, q[1] + 0.0, q[2] + 0.0, q[3] + 0.0)
    except RotationError:
        raise
    except (TypeError, ValueError, ArithmeticError):
        return euler_to_quaternion(floats(angles, 'angles', 3), sequence, signed)


def quaternion_to_euler(q: 'QuaternionLike', sequence: str = 'xyz',
                        tol: 'RealLike' = GIMBAL_LOCK_TOLERANCE) -> 'Tuple[Vector3, bool]':
    """
    Return ``(angles, gimbal_lock)`` for the rotation ``q`` in the given sequence.

    ``angles`` are in sequence order [rad]. At a singularity the middle angle is
    its singular value, the third angle is 0 and ``gimbal_lock`` is True; the
    angles reconstruct the rotation to within ``tol`` [rad].

    >>> import math
    >>> angles, lock = quaternion_to_euler((math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0), 'xyz')
    >>> [round(a, 9) + 0.0 for a in angles], lock   # pitch +90°: gimbal lock
    ([0.0, 1.570796327, 0.0], True)

    :param q: rotation ``(w, x, y, z)``, non-zero (any norm; ``q`` ≡ ``-q``)
    :param sequence: e.g. ``'xyz'`` (extrinsic) or ``'ZYX'`` (intrinsic)
    :param tol: gimbal-lock threshold [rad] on the middle angle (default
        :data:`GIMBAL_LOCK_TOLERANCE`)
    :raises RotationError: for an unknown sequence or a zero or non-finite ``q``
    """
    # The fast path: the general path's statements where none of its checks fires and
    # the angles are not locked, returning only what it would return; all else goes
    # there. Its check 0 < |q|² < inf is replaced by one on |a, b| and |c, d| (|q|² is
    # the sum of their squares, or half of it), which holds only where that one does.
    if type(q) is tuple or type(q) is list:
        try:
            i, j, k, eps, proper, extrinsic = _SEQ[sequence]
            w, x, y, z = q
            if proper:   # a, b, c, d: w, vi, vj, eps * vk
                a = w
                b = q[i]
                c = q[j]
                d = q[k] if eps > 0 else -q[k]
            else:
                vi = q[i]
                vj = q[j]
                vk = q[k]
                a = w - vj
                c = w + vj
                if eps > 0:   # b, d: vi - eps * vk, vi + eps * vk, exactly
                    b = vi - vk
                    d = vi + vk
                else:
                    b = vi + vk
                    d = vi - vk
            mag_ab = _hypot(a, b)
            mag_cd = _hypot(c, d)
            if mag_ab < 1e150 and mag_cd < 1e150 and (mag_ab > 1e-150 or mag_cd > 1e-150):
                middle = 2.0 * _atan2(mag_cd, mag_ab)
                if middle > tol and middle < _PI - tol:
                    tp = _atan2(b, a)
                    tm = _atan2(d, c)
                    first = tp + tm
                    if proper:
                        third = tp - tm
                    else:
                        middle -= _HALF_PI
                        # -eps * (tp - tm), but for the sign of a zero, which + 0.0 drops
                        third = tp - tm if eps < 0 else tm - tp
                    if first > _PI:
                        first -= _TWO_PI
                    elif first <= -_PI:
                        first += _TWO_PI
                    if third > _PI:
                        third -= _TWO_PI
                    elif third <= -_PI:
                        third += _TWO_PI
                    if extrinsic:
                        return (third + 0.0, middle, first + 0.0), False
                    return (first + 0.0, middle, third + 0.0), False
        except (KeyError, TypeError, ValueError, ArithmeticError):
            pass
    return _quaternion_to_euler(q, sequence, tol)


def _quaternion_to_euler(q: 'QuaternionLike', sequence: str,
                         tol: 'RealLike') -> 'Tuple[Vector3, bool]':
    """Take the general path of :func:`quaternion_to_euler`: every input, every check."""
    i, j, k, eps, proper, extrinsic = _lookup(sequence)
    if type(q) is not tuple and type(q) is not list:
        return quaternion_to_euler(floats(q, 'quaternion', 4), sequence, tol)
    try:
        w, x, y, z = q
        t = w * w + x * x + y * y + z * z
        if not 0.0 < t < _INF:
            w, x, y, z = unit4(q)
        qq = (w, x, y, z)
        vi = qq[i]
        vj = qq[j]
        vk = qq[k]
        if proper:
            a = w
            b = vi
            c = vj
            d = eps * vk
        else:
            ek = eps * vk
            a = w - vj
            b = vi - ek
            c = w + vj
            d = vi + ek
        mag_ab = _hypot(a, b)
        mag_cd = _hypot(c, d)
        middle = 2.0 * _atan2(mag_cd, mag_ab)   # in [0, π]
        # At a lock only a0 + a2 (middle 0) or a0 - a2 (middle π) is defined: the whole of
        # it goes to the intrinsic first angle, or, for an extrinsic sequence, whose third
        # angle is the intrinsic first, to the intrinsic third.
        # The middle angle is set to its singular value: the angles then describe a
        # rotation within the middle angle's distance from it (<= tol) of q, where
        # keeping the middle angle and zeroing the third could miss by twice that.
        lock = True
        locked_low = middle <= tol   # a tol that is not a number: the retry below names it
        if locked_low:
            middle = 0.0
            total = 2.0 * _atan2(b, a)
            first, third = (0.0, total) if extrinsic else (total, 0.0)
        elif middle >= _PI - tol:
            middle = _PI
            total = 2.0 * _atan2(d, c)
            first, third = (0.0, -total) if extrinsic else (total, 0.0)
        else:
            lock = False
            tp = _atan2(b, a)
            tm = _atan2(d, c)
            first = tp + tm
            third = tp - tm
        if not proper:
            middle -= _HALF_PI
            third = -eps * third
        if first > _PI:
            first -= _TWO_PI
        elif first <= -_PI:
            first += _TWO_PI
        if third > _PI:
            third -= _TWO_PI
        elif third <= -_PI:
            third += _TWO_PI
        if extrinsic:
            return (third + 0.0, middle, first + 0.0), lock
        return (first + 0.0, middle, third + 0.0), lock
    except RotationError:
        raise
    except (TypeError, ValueError, ArithmeticError):
        return quaternion_to_euler(floats(q, 'quaternion', 4), sequence, real(tol, 'tol'))
