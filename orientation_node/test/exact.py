"""
High-precision reference rotations for the edge tests (decimal, 50 digits).

An independent computation of the answers the float library should give: the
inputs (floats) are taken exactly as Decimals, every step runs at 50 significant
digits, and the errors of the library's results are measured as rotation angles.
Standard library only; no code is shared with :mod:`orientation_node.rotation`.
"""

from decimal import Decimal, localcontext
import math

PREC = 50
_CTX_PREC = PREC + 10
# pi to 60 digits
PI = Decimal('3.14159265358979323846264338327950288419716939937510582097494')
HALF_PI = PI / 2
ZERO = Decimal(0)
ONE = Decimal(1)


def D(x):
    """Return the exact Decimal of a float (or int, or Decimal)."""
    return x if isinstance(x, Decimal) else Decimal(x)


def _sin_cos_series(x):
    """Return (sin x, cos x) by Taylor series for |x| <= pi/4."""
    x2 = x * x
    s = term = x
    n = 1
    eps = Decimal(10) ** -(_CTX_PREC + 2)
    while abs(term) > eps:
        term = -term * x2 / ((n + 1) * (n + 2))
        s += term
        n += 2
    c = term = ONE
    n = 0
    while abs(term) > eps:
        term = -term * x2 / ((n + 1) * (n + 2))
        c += term
        n += 2
    return s, c


def sin_cos(x):
    """Return (sin x, cos x) of a Decimal or float angle [rad]."""
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        x = D(x)
        k = (x / HALF_PI).to_integral_value()
        r = x - k * HALF_PI
        s, c = _sin_cos_series(r)
        k = int(k) % 4
        if k == 0:
            out = (s, c)
        elif k == 1:
            out = (c, -s)
        elif k == 2:
            out = (-s, -c)
        else:
            out = (-c, s)
    return +out[0], +out[1]


def sqrt(x):
    """Return the square root of a non-negative Decimal."""
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        return D(x).sqrt()


def atan(x):
    """Return the arc tangent of a Decimal."""
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        x = D(x)
        if x < 0:
            return -atan(-x)
        if x > 1:
            return HALF_PI - atan(ONE / x)
        halvings = 0
        while x > Decimal('0.1'):
            x = x / (ONE + (ONE + x * x).sqrt())
            halvings += 1
        x2 = x * x
        s = term = x
        n = 1
        eps = Decimal(10) ** -(_CTX_PREC + 2)
        while abs(term) > eps:
            term = -term * x2
            n += 2
            s += term / n
        return s * (2 ** halvings)


def atan2(y, x):
    """Return the angle of the point (x, y), in (-pi, pi], of Decimals."""
    y, x = D(y), D(x)
    if x > 0:
        return atan(y / x)
    if x < 0:
        return atan(y / x) + (PI if y >= 0 else -PI)
    if y > 0:
        return HALF_PI
    if y < 0:
        return -HALF_PI
    return ZERO


def norm(v):
    """Return the Euclidean norm of a sequence of Decimals."""
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        return sum((D(c) * D(c) for c in v), ZERO).sqrt()


def unit(v):
    """Return v / |v| in Decimals."""
    n = norm(v)
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        return tuple(D(c) / n for c in v)


def cross(a, b):
    """Return a x b of Decimal 3-vectors."""
    a0, a1, a2 = (D(c) for c in a)
    b0, b1, b2 = (D(c) for c in b)
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        return (a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0)


def qmul(p, q):
    """Return the Hamilton product p q of Decimal quaternions (w, x, y, z)."""
    w1, x1, y1, z1 = (D(c) for c in p)
    w2, x2, y2, z2 = (D(c) for c in q)
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def conj(q):
    """Return the conjugate of a quaternion, in Decimals."""
    w, x, y, z = (D(c) for c in q)
    return (w, -x, -y, -z)


def axis_angle_q(axis, angle):
    """Return the unit quaternion of a rotation by angle about axis (any length)."""
    u = unit(axis)
    s, c = sin_cos(D(angle) / 2)
    return (c, u[0] * s, u[1] * s, u[2] * s)


def rotation_vector_q(v):
    """Return the unit quaternion of the rotation vector v (the zero vector: identity)."""
    n = norm(v)
    if n == 0:
        return (ONE, ZERO, ZERO, ZERO)
    return axis_angle_q(v, n)


_BASIS = {'x': (1, 0, 0), 'y': (0, 1, 0), 'z': (0, 0, 1)}


def euler_q(angles, sequence):
    """
    Return the quaternion of Euler angles as a product of elementary rotations.

    Extrinsic 'abc' (about the fixed axes): q = q_c(a2) q_b(a1) q_a(a0);
    intrinsic 'ABC' (moving axes): q = q_A(a0) q_B(a1) q_C(a2).
    """
    qs = [axis_angle_q(_BASIS[letter.lower()], a) for letter, a in zip(sequence, angles)]
    if sequence.islower():
        return qmul(qs[2], qmul(qs[1], qs[0]))
    return qmul(qs[0], qmul(qs[1], qs[2]))


def angle_between_q(p, q):
    """
    Return the angle [rad] of the rotation taking p to q (any norms; q and -q equal).

    2 atan2(|v|, |w|) of the relative rotation p* q, in Decimals.
    """
    r = qmul(conj(unit(p)), unit(q))
    return 2 * atan2(norm(r[1:]), abs(r[0]))


def q_error(q_float, q_exact):
    """Return the rotation angle [rad] between a float quaternion and the reference."""
    return float(angle_between_q(tuple(D(c) for c in q_float), q_exact))


def matrix_of(q):
    """Return the rotation matrix (rows) of a quaternion of any norm, in Decimals."""
    w, x, y, z = unit(q)
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        return ((1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)),
                (2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)),
                (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)))


def matrix_error(m_float, m_exact):
    """
    Return the rotation angle [rad] between a float matrix and a reference rotation.

    For rotations ``|R1 - R2|_F = 2 sqrt(2) sin(θ/2)``, so ``|R1 - R2|_F / sqrt(2)``
    is the angle to first order (and an upper bound for small ones).
    """
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        total = ZERO
        for r1, r2 in zip(m_float, m_exact):
            for a, b in zip(r1, r2):
                d = D(a) - D(b)
                total += d * d
        return float(total.sqrt() / D(2).sqrt())


def to_float(values):
    """Round a tuple of Decimals (or rows of them) to floats."""
    if isinstance(values[0], tuple):
        return tuple(to_float(r) for r in values)
    return tuple(float(c) for c in values)


def rotate(q, p):
    """Rotate the vector p by the quaternion q (any norm): q p q*, in Decimals."""
    u = unit(q)
    r = qmul(qmul(u, (ZERO, D(p[0]), D(p[1]), D(p[2]))), conj(u))
    return r[1:]


def vector_angle(a, b):
    """Return the angle [rad] between two vectors, 2 atan2(|â - b̂|, |â + b̂|), in Decimals."""
    ua, ub = unit(a), unit(b)
    return 2 * atan2(norm([x - y for x, y in zip(ua, ub)]),
                     norm([x + y for x, y in zip(ua, ub)]))


def slerp(q1, q2, t):
    """Return the shortest-path slerp of two quaternions at t, as q1 (q1* q2)^t."""
    u1, u2 = unit(q1), unit(q2)
    if sum(a * b for a, b in zip(u1, u2)) < 0:
        u2 = tuple(-c for c in u2)
    r = qmul(conj(u1), u2)
    n = norm(r[1:])
    if n == 0:
        return u1
    half = atan2(n, r[0])
    s, c = sin_cos(half * D(t))
    power = (c, r[1] / n * s, r[2] / n * s, r[3] / n * s)
    return qmul(u1, power)


assert abs(float(PI) - math.pi) < 1e-15


def wahba_q(targets, sources, weights, start):
    """
    Return the unit quaternion (w, x, y, z) minimising Σ wᵢ |tᵢ - R sᵢ|², in Decimals.

    The float inputs taken exactly; the eigenvector of the largest eigenvalue of
    Davenport's K (the same K as any q-method: B = Σ wᵢ tᵢ sᵢᵀ) by Rayleigh quotient
    iteration from ``start`` (a float answer close enough to pick that eigenvector: the
    caller checks that its Rayleigh quotient is the largest eigenvalue). The 4×4
    solves are Gaussian elimination with partial pivoting at 60 digits.
    """
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        b = [[ZERO] * 3 for _ in range(3)]
        for w, t, s in zip(weights, targets, sources):
            for r in range(3):
                for c in range(3):
                    b[r][c] += D(w) * D(t[r]) * D(s[c])
        sigma = b[0][0] + b[1][1] + b[2][2]
        z = [b[2][1] - b[1][2], b[0][2] - b[2][0], b[1][0] - b[0][1]]
        k = [[sigma] + z] + [[z[r]] + [b[r][c] + b[c][r] - (sigma if r == c else ZERO)
                                       for c in range(3)] for r in range(3)]
        x = unit(start)
        for _ in range(20):
            kx = [sum(k[i][j] * x[j] for j in range(4)) for i in range(4)]
            rho = sum(a * c for a, c in zip(x, kx))
            if norm([a - rho * c for a, c in zip(kx, x)]) < Decimal(10) ** -PREC * (abs(rho) + 1):
                break
            rho += Decimal(10) ** -PREC * (abs(rho) + 1)   # never exactly singular
            m = [[k[i][j] - (rho if i == j else ZERO) for j in range(4)] + [x[i]]
                 for i in range(4)]
            for col in range(4):
                pivot = max(range(col, 4), key=lambda r: abs(m[r][col]))
                m[col], m[pivot] = m[pivot], m[col]
                for r in range(col + 1, 4):
                    f = m[r][col] / m[col][col]
                    m[r] = [a - f * c for a, c in zip(m[r], m[col])]
            y = [ZERO] * 4
            for r in range(3, -1, -1):
                y[r] = (m[r][4] - sum(m[r][j] * y[j] for j in range(r + 1, 4))) / m[r][r]
            x = unit(y)
        return x, rho


def shortest_q(s, t):
    """Return the shortest rotation taking the direction of s to that of t, in Decimals."""
    with localcontext() as ctx:
        ctx.prec = _CTX_PREC
        d = sum((D(a) * D(b) for a, b in zip(s, t)), ZERO)
        return unit((norm(s) * norm(t) + d,) + cross(s, t))
