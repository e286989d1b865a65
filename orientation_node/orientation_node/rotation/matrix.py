"""
Rotation matrices: 3×3 tuples of row tuples acting on column vectors, ``p' = R p``.

From the Euler parameters ``(e0, e1, e2, e3)`` (the unit quaternion ``(w, x, y, z)``)
the seed text's matrix is::

    R = [[e0²+e1²-e2²-e3²,  2(e1e2 - e0e3),    2(e1e3 + e0e2)  ],
         [2(e1e2 + e0e3),    e0²-e1²+e2²-e3²,  2(e2e3 - e0e1)  ],
         [2(e1e3 - e0e2),    2(e2e3 + e0e1),    e0²-e1²-e2²+e3²]]

The inverse, :func:`matrix_to_quaternion`, uses the largest pivot among
``tr R, R00, R11, R22`` (Shepperd's method), so it is stable for every rotation,
including those by π. A matrix is accepted when its rows are orthonormal
(``|R Rᵀ - I|_F <= tol``, :data:`ORTHONORMAL_TOLERANCE` by default) and
``det R > 0``; a reflection or a skewed matrix is refused with the measured error
and determinant.

Methods as published:

* S. W. Shepperd, "Quaternion from rotation matrix", Journal of Guidance and
  Control 1(3):223-224, 1978 (the largest-pivot method of
  :func:`matrix_to_quaternion`).
"""

import math

from ._base import (_at_most, _NOT_SEQUENCES, _to_float, canonical, floats, given,
                    ORTHONORMAL_TOLERANCE, real, rotation_parts, RotationError)

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Sequence, Tuple

    from ._types import Matrix3, MatrixLike, Quaternion, QuaternionLike, RealLike

__all__ = ['quaternion_to_matrix', 'matrix_to_quaternion', 'check_matrix', 'IDENTITY_MATRIX']

#: The 3×3 identity.
IDENTITY_MATRIX = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))

_sqrt = math.sqrt
_isfinite = math.isfinite


def quaternion_to_matrix(q: 'QuaternionLike') -> 'Matrix3':
    """
    Return the rotation matrix of the quaternion ``q = (w, x, y, z)``.

    Any non-zero ``q`` is used as its unit direction (the entries are scaled
    by ``2 / |q|²``), so ``q`` and ``-q`` give the same matrix.

    >>> quaternion_to_matrix((0.0, 0.0, 0.0, 1.0))   # π about z
    ((-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0))

    :param q: quaternion ``(w, x, y, z)``, non-zero
    :returns: 3×3 rotation matrix, rows as tuples
    :raises RotationError: if ``q`` is zero, not finite or not four numbers
    """
    # The fast path: the general path's statements (rotation_parts inline) where none of
    # its checks fires, returning what it would return; all else goes there.
    if type(q) is tuple or type(q) is list:
        try:
            w, x, y, z = q
            n2 = 0.0 + w * w + x * x + y * y + z * z   # 0.0 first: a Decimal raises here
            if n2 > 1e-290 and n2 < 1e290:
                s = 2.0 / n2
                xs = x * s
                ys = y * s
                zs = z * s
                wx = w * xs
                wy = w * ys
                wz = w * zs
                xx = x * xs
                xy = x * ys
                xz = x * zs
                yy = y * ys
                yz = y * zs
                zz = z * zs
                return ((1.0 - (yy + zz), xy - wz, xz + wy),
                        (xy + wz, 1.0 - (xx + zz), yz - wx),
                        (xz - wy, yz + wx, 1.0 - (xx + yy)))
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _quaternion_to_matrix(q)


def _quaternion_to_matrix(q: 'QuaternionLike') -> 'Matrix3':
    """Take the general path of :func:`quaternion_to_matrix`: every input, every check."""
    w, x, y, z, n2 = rotation_parts(q)
    try:
        s = 2.0 / n2
        xs = x * s
    except (TypeError, ValueError, ArithmeticError):   # all Decimals, which rotation_parts keeps
        return quaternion_to_matrix(floats((w, x, y, z), 'quaternion', 4))
    ys = y * s
    zs = z * s
    wx = w * xs
    wy = w * ys
    wz = w * zs
    xx = x * xs
    xy = x * ys
    xz = x * zs
    yy = y * ys
    yz = y * zs
    zz = z * zs
    return ((1.0 - (yy + zz), xy - wz, xz + wy),
            (xy + wz, 1.0 - (xx + zz), yz - wx),
            (xz - wy, yz + wx, 1.0 - (xx + yy)))


def _unpack(m: 'MatrixLike') -> 'Tuple[RealLike, ...]':
    """Return the nine entries of ``m``: as they are from a tuple or list of tuples or lists."""
    if type(m) is tuple or type(m) is list:
        try:
            r0, r1, r2 = m
            if ((type(r0) is tuple or type(r0) is list) and (type(r1) is tuple or type(r1) is list)
                    and (type(r2) is tuple or type(r2) is list)):
                a, b, c = r0
                d, e, f = r1
                g, h, i = r2
                a + b + c + d + e + f + g + h + i
                return a, b, c, d, e, f, g, h, i
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _floats_of(m)


def _rows(m: 'MatrixLike', values: 'Sequence[RealLike]') -> 'MatrixLike':
    """Return ``m`` to convert again: itself if a tuple or list, else its nine read entries."""
    if type(m) is tuple or type(m) is list:
        return m
    return (values[0:3], values[3:6], values[6:9])   # an iterator cannot be read again


def _floats_of(m: 'Any') -> 'Tuple[float, ...]':
    """Return the nine entries of ``m`` as floats, or raise the RotationError saying why."""
    error = RotationError('matrix', f'must be 3 rows of 3 numbers, got {given(m)}')
    if isinstance(m, _NOT_SEQUENCES):
        raise error
    try:
        rows = _at_most(m, 3)
        if len(rows) != 3:
            raise error
        out = []  # type: ignore[var-annotated]  # floats
        for row in rows:
            if isinstance(row, _NOT_SEQUENCES):
                raise error
            row = _at_most(row, 3)
            if len(row) != 3:
                raise error
            out.extend(_to_float(v) for v in row)
    except OverflowError:
        raise RotationError('matrix', 'must hold numbers within the float range '
                            f'(about ±1.8e308), got {m!r}') from None
    except TypeError:
        raise error from None
    return tuple(out)


def _measure(a: 'RealLike', b: 'RealLike', c: 'RealLike', d: 'RealLike', e: 'RealLike',
             f: 'RealLike', g: 'RealLike', h: 'RealLike', i: 'RealLike') -> 'Tuple[float, Any]':
    """Return (|R Rᵀ - I|_F, det R)."""
    e00 = a * a + b * b + c * c - 1.0
    e11 = d * d + e * e + f * f - 1.0
    e22 = g * g + h * h + i * i - 1.0
    e01 = a * d + b * e + c * f
    e02 = a * g + b * h + c * i
    e12 = d * g + e * h + f * i
    err = _sqrt(e00 * e00 + e11 * e11 + e22 * e22 + 2.0 * (e01 * e01 + e02 * e02 + e12 * e12))
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    return err, det


def _matrix_error(values: 'Sequence[RealLike]', err: 'RealLike', det: 'RealLike',
                  tol: 'RealLike') -> RotationError:
    det = float(det)   # a matrix of Fractions has an exact det, which '{:g}' does not format
    if not tol >= 0.0:
        return RotationError('tol', f'must be a number >= 0, got {tol!r}')
    for v in values:
        if not _isfinite(v):
            return RotationError('matrix', f'has a non-finite entry {v!r}')
    if err <= tol and det <= 0.0:
        # within a tolerance of 1 or more even a singular matrix is near enough to I
        kind = 'a reflection' if det < 0.0 else 'singular'
        return RotationError(
            'matrix', f'is {kind}, not a rotation: det = {det:.6g} '
            f'(|R Rᵀ - I| = {err:.3g})')
    return RotationError(
        'matrix', f'is not orthonormal: |R Rᵀ - I| = {err:.3g} > tolerance {tol:g} '
        f'(det = {det:.6g})')


def check_matrix(m: 'MatrixLike',
                 tol: 'RealLike' = ORTHONORMAL_TOLERANCE) -> 'Tuple[float, float]':
    """
    Return ``(error, det)`` of a 3×3 matrix after checking it is a rotation.

    ``error`` is the Frobenius norm ``|R Rᵀ - I|``.

    >>> check_matrix(((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    (0.0, 1)

    :param m: 3×3 matrix, rows as sequences
    :param tol: largest accepted ``error`` (default :data:`ORTHONORMAL_TOLERANCE`)
    :raises RotationError: if ``error > tol``, ``det <= 0`` or an entry is not finite
    """
    values = _unpack(m)
    try:
        err, det = _measure(*values)
        rotation = err <= tol and det > 0.0
    except (TypeError, ValueError, ArithmeticError):   # Decimals, a complex, a huge int, a bad tol
        values = _floats_of(_rows(m, values))
        return check_matrix((values[0:3], values[3:6], values[6:9]), real(tol, 'tol'))
    if rotation:
        return err, det
    raise _matrix_error(values, err, det, tol)


def matrix_to_quaternion(m: 'MatrixLike', tol: 'RealLike' = ORTHONORMAL_TOLERANCE) -> 'Quaternion':
    """
    Return the unit quaternion ``(w, x, y, z)`` with ``w >= 0`` of a rotation matrix.

    Shepperd's method: the largest of ``tr R, R00, R11, R22`` picks the component
    computed from a square root; the others follow from sums and differences of
    off-diagonal pairs. The result is normalized (so a matrix that is
    orthonormal only within ``tol`` still gives a unit quaternion) and made
    canonical (see :func:`canonical`).

    >>> q = matrix_to_quaternion(((0, -1, 0), (1, 0, 0), (0, 0, 1)))  # 90° about z
    >>> tuple(round(c, 12) for c in q)
    (0.707106781187, 0.0, 0.0, 0.707106781187)

    :param m: 3×3 matrix, rows as sequences
    :param tol: accepted ``|R Rᵀ - I|_F`` (default :data:`ORTHONORMAL_TOLERANCE`)
    :raises RotationError: for a non-orthonormal matrix, a reflection, or a
        non-finite entry, with the measured error and determinant
    """
    # The fast path: the general path's statements (_unpack and _measure inline) where
    # none of its checks fires, returning what it would return; all else goes there.
    # _unpack's sum of the entries is left out: each entry meets a float in _measure's
    # squares minus 1.0, so what that sum refuses raises there too.
    if type(m) is tuple or type(m) is list:
        try:
            r0, r1, r2 = m
            if ((type(r0) is tuple or type(r0) is list) and (type(r1) is tuple or type(r1) is list)
                    and (type(r2) is tuple or type(r2) is list)):
                a, b, c = r0
                d, e, f = r1
                g, h, i = r2
                e00 = a * a + b * b + c * c - 1.0
                e11 = d * d + e * e + f * f - 1.0
                e22 = g * g + h * h + i * i - 1.0
                e01 = a * d + b * e + c * f
                e02 = a * g + b * h + c * i
                e12 = d * g + e * h + f * i
                err = _sqrt(e00 * e00 + e11 * e11 + e22 * e22
                            + 2.0 * (e01 * e01 + e02 * e02 + e12 * e12))
                det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
                if err <= tol and det > 0.0:
                    tr = a + e + i
                    if tr >= a and tr >= e and tr >= i:
                        w, x, y, z = 1.0 + tr, h - f, c - g, d - b
                    elif a >= e and a >= i:
                        w, x, y, z = h - f, 1.0 + a - e - i, b + d, c + g
                    elif e >= i:
                        w, x, y, z = c - g, b + d, 1.0 - a + e - i, f + h
                    else:
                        w, x, y, z = d - b, c + g, f + h, 1.0 - a - e + i
                    n = _sqrt(w * w + x * x + y * y + z * z)
                    if w < 0.0:
                        n = -n
                    w /= n
                    if w > 0.0:
                        return (w, x / n + 0.0, y / n + 0.0, z / n + 0.0)
        except (TypeError, ValueError, ArithmeticError):
            pass
    return _matrix_to_quaternion(m, tol)


def _matrix_to_quaternion(m: 'MatrixLike', tol: 'RealLike') -> 'Quaternion':
    """Take the general path of :func:`matrix_to_quaternion`: every input, every check."""
    values = _unpack(m)
    a, b, c, d, e, f, g, h, i = values
    try:
        err, det = _measure(a, b, c, d, e, f, g, h, i)
        rotation = err <= tol and det > 0.0
    except (TypeError, ValueError, ArithmeticError):   # Decimals, a complex, a huge int, a bad tol
        values = _floats_of(_rows(m, values))
        return matrix_to_quaternion((values[0:3], values[3:6], values[6:9]), real(tol, 'tol'))
    if not rotation:
        raise _matrix_error(values, err, det, tol)
    tr = a + e + i
    if tr >= a and tr >= e and tr >= i:
        t = 1.0 + tr
        w, x, y, z = t, h - f, c - g, d - b
    elif a >= e and a >= i:
        t = 1.0 + a - e - i
        w, x, y, z = h - f, t, b + d, c + g
    elif e >= i:
        t = 1.0 - a + e - i
        w, x, y, z = c - g, b + d, t, f + h
    else:
        t = 1.0 - a - e + i
        w, x, y, z = d - b, c + g, f + h, t
    n = _sqrt(w * w + x * x + y * y + z * z)
    if w < 0.0:
        n = -n
    w /= n
    x /= n
    y /= n
    z /= n
    if w == 0.0:
        return canonical((w, x, y, z))
    return (w, x + 0.0, y + 0.0, z + 0.0)   # w > 0 here
