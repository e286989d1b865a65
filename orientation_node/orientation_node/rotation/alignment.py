r"""
Wahba's problem: the rotation that best maps one set of vectors onto another.

:func:`align_vectors` returns the rotation ``R`` (as a quaternion ``q``) minimising::

    L(q) = Σ wᵢ |tᵢ - R(q) sᵢ|²

over the pairs of target vectors ``tᵢ`` and source vectors ``sᵢ`` (Wahba 1965), the
same problem and argument order as scipy's ``Rotation.align_vectors(a, b)``
(``a ≈ R b``): with targets in a robot's frame and sources in a sensor's, ``R`` is the
orientation of the sensor frame in the robot's (``v_robot = R v_sensor``).

Method: Davenport's q-method (P. Davenport, 1968; F. L. Markley and D. Mortari,
"Quaternion attitude estimation using vector observations", J. Astronautical
Sciences 48, 2000). With ``B = Σ wᵢ tᵢ sᵢᵀ``, ``σ = tr B``, ``S = B + Bᵀ`` and
``z = (B₂₁ - B₁₂, B₀₂ - B₂₀, B₁₀ - B₀₁)``, for a unit Hamilton quaternion
``q = (w, x, y, z)``::

    Σ wᵢ tᵢᵀ R(q) sᵢ = qᵀ K q,      K = [[σ, zᵀ], [z, S - σ I]]      (4×4, symmetric)

so ``L = Σ wᵢ (|tᵢ|² + |sᵢ|²) - 2 qᵀ K q`` is least at the eigenvector of the
largest eigenvalue ``λ₁`` of ``K``. The eigenproblem is solved by the cyclic Jacobi
method (G. H. Golub and C. F. Van Loan, *Matrix Computations*, 4th ed., §8.5): every
step is an exact plane rotation, so the eigenvectors are orthonormal to rounding
and the rotation is within ``6 ε κ`` rad of the exact answer for the float inputs
(``ε = 2⁻⁵²``, ``κ = Σ wᵢ |tᵢ| |sᵢ| / (λ₁ - λ₂)``; measured against a 50-digit
solution, test_alignment.py), whatever the eigenvalues. That is the conditioning of
the eigenvector itself, which no method that forms ``B`` avoids in general: for two
unit pairs ``α`` apart ``κ`` is about ``2 / α²``, where the vectors themselves fix the
rotation to ``1e-16 / α``. scipy's ``Rotation.align_vectors`` (an SVD of ``B``) is
within ``4 ε κ``, typically several times closer; the two agree to 1e-12 rad for
``κ`` up to 750 (two unit pairs at least 3° apart). All four eigenvalues come out, so
the gap ``λ₁ - λ₂`` that decides whether the pairs determine the rotation is known
with the answer. (QUEST, Shuster and Oh 1981, finds ``λ₁`` by Newton's method on the
characteristic polynomial, and Horn's closed form, 1987, by the roots of that
quartic: both lose digits exactly when ``λ₁`` and ``λ₂`` are close, which is when the
answer is least certain.)

The rotation is determined when ``λ₁ - λ₂`` exceeds ``tol`` times
``Σ wᵢ |tᵢ| |sᵢ|`` (the largest ``λ₁`` can be): for two unit pairs an angle ``α``
apart the ratio is about ``α² / 2``, so the default :data:`ALIGNMENT_TOLERANCE`
refuses pairs closer than about 1.4e-5 rad to parallel. A single pair is the one
exception: it cannot fix the rotation about itself, and the answer is the shortest
rotation taking ``s₀`` to the direction of ``t₀`` (:func:`rotation_between`, as scipy
does for one pair).

The covariance: if each target is in error by independent isotropic noise of
variance ``1 / wᵢ`` per axis (``wᵢ = 1 / σᵢ²``, in the vectors' units), the
small rotation ``θ`` with ``R_true = exp([θ×]) R`` (about the target frame's axes) has,
to first order, the covariance [rad²]::

    P = F⁻¹,    F = Σ wᵢ (|uᵢ|² I - uᵢ uᵢᵀ),    uᵢ = R sᵢ

(the Fisher information of the pairs; Shuster's QUEST covariance for unit vectors).
With ``weights=None`` (all 1) it is the sensitivity per unit noise variance: multiply
by ``σ²``.
"""

from collections import namedtuple
import math

from ._base import (_fmt, _NOT_SEQUENCES, finite3, finite_number, real, RotationError,
                    RotationOverflowError, short_repr, unit4, canonical)
from .matrix import quaternion_to_matrix
from .vectors import rotation_between

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Iterable, List, Optional, Sequence, Tuple

    from ._types import Matrix3, RealLike, Vector3, Vector3Like

__all__ = ['align_vectors', 'Alignment', 'ALIGNMENT_TOLERANCE']

#: Relative eigenvalue gap ``(λ₁ - λ₂) / Σ wᵢ |tᵢ| |sᵢ|`` at or below which
#: :func:`align_vectors` refuses the pairs as not determining the rotation.
ALIGNMENT_TOLERANCE = 1e-10

#: The result of :func:`align_vectors`: ``rotation`` is the unit quaternion
#: ``(w, x, y, z)``, ``w >= 0``; ``rssd`` the root of the weighted sum of squared
#: residuals ``sqrt(Σ wᵢ |tᵢ - R sᵢ|²)``; ``covariance`` the 3×3 covariance [rad²] of the
#: rotation error about the target axes (module docstring), or None for a single pair.
Alignment = namedtuple('Alignment', ['rotation', 'rssd', 'covariance'])

_sqrt = math.sqrt
_frexp = math.frexp
_ldexp = math.ldexp
# Jacobi sweeps: a 4×4 converges quadratically in about five; the cap is never reached
_MAX_SWEEPS = 50
# off-diagonal size, relative to the matrix, below which the iteration stops
_CONVERGED = 1e-20


def _vectors(value: 'Any', field: str) -> 'List[Vector3]':
    """Return a sequence of 3-vectors as a list of float tuples; raise naming the bad one."""
    if isinstance(value, _NOT_SEQUENCES):
        raise RotationError(field, f'must be a sequence of 3-vectors, got {short_repr(value)}')
    try:
        items = list(value)
    except TypeError:
        raise RotationError(field, f'must be a sequence of 3-vectors, got '
                            f'{short_repr(value)}') from None
    out = []
    for index, v in enumerate(items):
        name = f'{field}[{index}]'
        x, y, z = finite3(v, name)
        out.append((real(x, name), real(y, name), real(z, name)))
    return out


def _weights(weights: 'Any', count: int) -> 'List[float]':
    if weights is None:
        return [1.0] * count
    if isinstance(weights, _NOT_SEQUENCES):
        raise RotationError('weights', f'must be a sequence of numbers, got '
                            f'{short_repr(weights)}')
    try:
        items = list(weights)
    except TypeError:
        raise RotationError('weights', f'must be a sequence of numbers, got '
                            f'{short_repr(weights)}') from None
    if len(items) != count:
        raise RotationError('weights', f'must have {count} elements (one per pair), got '
                            f'{len(items)}')
    out = []
    for index, w in enumerate(items):
        value = float(finite_number(w, f'weights[{index}]'))
        if value < 0.0:
            raise RotationError(f'weights[{index}]', f'{value!r} is negative')
        out.append(value)
    return out


def _exponent(value: float) -> int:
    """Return ``e`` with ``value * 2**-e`` in [0.5, 1), for a finite ``value`` > 0."""
    return _frexp(value)[1]


def _jacobi(a: 'List[List[float]]') -> 'Tuple[List[float], List[List[float]]]':
    """
    Return ``(eigenvalues, V)`` of the symmetric 4×4 ``a`` (changed in place).

    Column ``k`` of ``V`` is the unit eigenvector of ``eigenvalues[k]``. Cyclic Jacobi
    (Golub and Van Loan, §8.5.3): each rotation zeroes one off-diagonal pair.
    """
    v = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    size = _sqrt(sum(a[i][j] * a[i][j] for i in range(4) for j in range(4)))
    for _ in range(_MAX_SWEEPS):
        off = _sqrt(sum(a[p][q] * a[p][q] for p in range(3) for q in range(p + 1, 4)))
        if off <= _CONVERGED * size:
            break
        for p in range(3):
            for q in range(p + 1, 4):
                apq = a[p][q]
                if apq == 0.0:
                    continue
                theta = (a[q][q] - a[p][p]) / (2.0 * apq)
                if abs(theta) > 1e150:   # theta² would overflow: t = 1 / (2 theta) to rounding
                    t = 0.5 / theta
                else:
                    t = math.copysign(1.0, theta) / (abs(theta) + _sqrt(theta * theta + 1.0))
                c = 1.0 / _sqrt(t * t + 1.0)
                s = t * c
                for k in range(4):   # A J: columns p and q
                    akp, akq = a[k][p], a[k][q]
                    a[k][p] = c * akp - s * akq
                    a[k][q] = s * akp + c * akq
                for k in range(4):   # Jᵀ (A J): rows p and q
                    apk, aqk = a[p][k], a[q][k]
                    a[p][k] = c * apk - s * aqk
                    a[q][k] = s * apk + c * aqk
                a[p][q] = a[q][p] = 0.0   # what the two updates give, without the rounding
                for k in range(4):   # V J
                    vkp, vkq = v[k][p], v[k][q]
                    v[k][p] = c * vkp - s * vkq
                    v[k][q] = s * vkp + c * vkq
    return [a[i][i] for i in range(4)], v


def _parallel(vectors: 'Sequence[Vector3]', tol: float) -> bool:
    """Return True if every vector is within ``tol`` [rad] of the first one's line."""
    ax, ay, az = vectors[0]
    na = math.hypot(ax, ay, az)
    for bx, by, bz in vectors[1:]:
        nb = math.hypot(bx, by, bz)
        cross = math.hypot(ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx)
        if cross > tol * na * nb:
            return False
    return True


def _degenerate(targets: 'Sequence[Vector3]', sources: 'Sequence[Vector3]',
                gap: float, tol: float) -> RotationError:
    """Return the error for pairs that do not determine the rotation, saying why."""
    angle = _sqrt(2.0 * tol)   # the angle between two unit pairs whose gap is tol
    for field, vectors in (('sources', sources), ('targets', targets)):
        if _parallel(vectors, angle):
            return RotationError(field, f'are all parallel (within {angle:.2g} rad, as '
                                 f'weighted): the rotation about them is not determined; '
                                 'add a pair in another direction, or give one pair for '
                                 'the shortest rotation')
    return RotationError('sources', f'and targets do not determine the rotation: relative '
                         f'eigenvalue gap {gap:.3g} is at most tol {tol:g}')


def _inverse3(m: 'List[List[float]]') -> 'Optional[Matrix3]':
    """Return the inverse of a symmetric positive definite 3×3, or None if it is singular."""
    (a, b, c), (_, e, f), (_, _, i) = m
    c00 = e * i - f * f
    c01 = c * f - b * i
    c02 = b * f - c * e
    c11 = a * i - c * c
    c12 = b * c - a * f
    c22 = a * e - b * b
    det = a * c00 + b * c01 + c * c02
    if not det > 0.0:
        return None
    return ((c00 / det, c01 / det, c02 / det), (c01 / det, c11 / det, c12 / det),
            (c02 / det, c12 / det, c22 / det))


def align_vectors(targets: 'Iterable[Vector3Like]', sources: 'Iterable[Vector3Like]',
                  weights: 'Optional[Iterable[RealLike]]' = None,
                  tol: 'RealLike' = ALIGNMENT_TOLERANCE) -> 'Alignment':
    """
    Return ``Alignment(q, rssd, covariance)`` of the rotation minimising Σ wᵢ|tᵢ - R sᵢ|².

    >>> s = math.sqrt(0.5)
    >>> q, rssd, cov = align_vectors([(0, 1, 0), (-1, 0, 0)], [(1, 0, 0), (0, 1, 0)])
    >>> [round(c, 12) + 0.0 for c in q], rssd < 1e-15    # 90° about z
    ([0.707106781187, 0.0, 0.0, 0.707106781187], True)
    >>> [round(c, 12) + 0.0 for c in cov[2]]    # about z: both pairs see it
    [0.0, 0.0, 0.5]
    >>> align_vectors([(0, 0, 2)], [(1, 0, 0)])    # one pair: the shortest rotation
    Alignment(rotation=(0.7071067811865476, 0.0, -0.7071067811865475, 0.0), rssd=1.0, \
covariance=None)

    :param targets: the vectors ``tᵢ`` (in the frame the rotation maps into), each three
        finite numbers; non-zero where its weight is not zero
    :param sources: the vectors ``sᵢ``, as many as targets
    :param weights: ``wᵢ >= 0``, finite, one per pair (None: all 1); inverse noise
        variances make ``covariance`` a covariance (module docstring)
    :param tol: relative eigenvalue gap at or below which the pairs are refused, finite
        and >= 0 (default :data:`ALIGNMENT_TOLERANCE`)
    :returns: ``Alignment(rotation, rssd, covariance)``: the unit quaternion
        ``(w, x, y, z)`` with ``w >= 0``, the root of the weighted sum of squared
        residuals, and the 3×3 covariance [rad²] of the rotation error (None for one pair)
    :raises RotationError: naming the argument: no pairs, a count that differs, a vector
        that is not three finite numbers or is zero, a negative or non-finite weight, all
        weights zero, or pairs that do not determine the rotation (all parallel)
    """
    t_all = _vectors(targets, 'targets')
    s_all = _vectors(sources, 'sources')
    if not t_all:
        raise RotationError('targets', 'must hold at least one vector, got none')
    if len(s_all) != len(t_all):
        raise RotationError('sources', f'must have as many vectors as targets '
                            f'({len(t_all)}), got {len(s_all)}')
    w_all = _weights(weights, len(t_all))
    tol_value = float(finite_number(tol, 'tol'))
    if tol_value < 0.0:
        raise RotationError('tol', f'{tol_value!r} is negative')
    used = [i for i, w in enumerate(w_all) if w > 0.0]
    if not used:
        raise RotationError('weights', 'are all zero: no pair counts')
    for i in used:
        for field, v in (('targets', t_all[i]), ('sources', s_all[i])):
            if v == (0.0, 0.0, 0.0):
                raise RotationError(f'{field}[{i}]', f'{_fmt(v)} is zero: it has no direction')
    if len(t_all) == 1:
        return _one_pair(t_all[0], s_all[0], w_all[0])
    t = [t_all[i] for i in used]
    s = [s_all[i] for i in used]
    w = [w_all[i] for i in used]
    # exact powers of two (2**-ve, 2**-we) that bring the vectors and the weights near 1: no
    # square or product below can overflow or underflow, and the argmax does not change
    ve = _exponent(max(max(abs(c) for c in v) for v in t + s))
    we = _exponent(max(w))
    t = [(_ldexp(x, -ve), _ldexp(y, -ve), _ldexp(z, -ve)) for x, y, z in t]
    s = [(_ldexp(x, -ve), _ldexp(y, -ve), _ldexp(z, -ve)) for x, y, z in s]
    w = [_ldexp(wi, -we) for wi in w]
    b = [[0.0] * 3 for _ in range(3)]
    scale = 0.0
    for wi, ti, si in zip(w, t, s):
        for r in range(3):
            wt = wi * ti[r]
            row = b[r]
            row[0] += wt * si[0]
            row[1] += wt * si[1]
            row[2] += wt * si[2]
        scale += wi * math.hypot(*ti) * math.hypot(*si)
    sigma = b[0][0] + b[1][1] + b[2][2]
    zx, zy, zz = b[2][1] - b[1][2], b[0][2] - b[2][0], b[1][0] - b[0][1]
    k = [[sigma, zx, zy, zz],
         [zx, 2.0 * b[0][0] - sigma, b[0][1] + b[1][0], b[0][2] + b[2][0]],
         [zy, b[0][1] + b[1][0], 2.0 * b[1][1] - sigma, b[1][2] + b[2][1]],
         [zz, b[0][2] + b[2][0], b[1][2] + b[2][1], 2.0 * b[2][2] - sigma]]
    values, vectors = _jacobi(k)
    order = sorted(range(4), key=values.__getitem__, reverse=True)
    gap = (values[order[0]] - values[order[1]]) / scale
    if not gap > tol_value:
        raise _degenerate(t, s, gap, tol_value)
    best = order[0]
    q = canonical(unit4([vectors[r][best] for r in range(4)]))
    m = quaternion_to_matrix(q)
    total = 0.0
    f = [[0.0] * 3 for _ in range(3)]
    for wi, ti, si in zip(w, t, s):
        u = [m[r][0] * si[0] + m[r][1] * si[1] + m[r][2] * si[2] for r in range(3)]
        total += wi * ((ti[0] - u[0]) ** 2 + (ti[1] - u[1]) ** 2 + (ti[2] - u[2]) ** 2)
        u2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2]
        for r in range(3):
            for c in range(3):
                f[r][c] += wi * ((u2 if r == c else 0.0) - u[r] * u[c])
    covariance = _inverse3(f)
    if covariance is None:   # the gap test refuses such sets first, unless tol is 0
        raise _degenerate(t, s, gap, tol_value)
    # back to the caller's units: residuals scale by 2**(ve + we/2), F by 2**(2 ve + we)
    try:
        rssd = _ldexp(_sqrt(total) * _sqrt(_ldexp(1.0, we % 2)), we // 2 + ve)
        cov = tuple(tuple(_ldexp(c, -we - 2 * ve) for c in row) for row in covariance)
    except OverflowError:
        rssd = math.inf
        cov = ()
    if not (math.isfinite(rssd) and all(math.isfinite(c) for row in cov for c in row)):
        raise RotationOverflowError('weights', 'and vectors give a residual or covariance '
                                    'beyond the float range')
    return Alignment(q, rssd, cov)


def _one_pair(t: 'Vector3', s: 'Vector3', w: float) -> 'Alignment':
    """Return the shortest rotation taking ``s`` to the direction of ``t``, for one pair."""
    q = rotation_between(s, t)
    m = quaternion_to_matrix(q)
    u = [m[r][0] * s[0] + m[r][1] * s[1] + m[r][2] * s[2] for r in range(3)]
    rssd = _sqrt(w) * math.hypot(t[0] - u[0], t[1] - u[1], t[2] - u[2])
    if not math.isfinite(rssd):
        raise RotationOverflowError('weights', 'and vectors give a residual beyond the float '
                                    'range')
    return Alignment(q, rssd, None)
