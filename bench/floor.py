"""
The floor of the math benchmark: each op's own formula written out by hand, with no checks.

One rule for every op: the closed form orientation_node.rotation computes, for tuples of
floats, in the same operations and order (so on ordinary inputs it returns the very same
floats; test_bench.py checks that on seeded random inputs), with everything else left
out: no argument checks (type, length, finiteness, zero norms, the matrix's
orthonormality and determinant), no rescaling of huge or tiny inputs, no branches for
singular inputs (the identity, angles of exactly pi, gimbal lock of the Euler angles),
no table lookup (each Euler sequence is its own function). What a user writes who puts
the formula inline and trusts the input. ours / floor is then what the library's checks
and generality cost per call.
"""

import math

_hypot = math.hypot
_sqrt = math.sqrt
_sin = math.sin
_cos = math.cos
_atan2 = math.atan2
_PI = math.pi
_TWO_PI = 2.0 * math.pi
_HALF_PI = 0.5 * math.pi


def axis_angle_to_matrix(axis, angle):
    x, y, z = axis
    n = _hypot(x, y, z)
    x, y, z = x / n, y / n, z / n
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


def axis_angle_to_quaternion(axis, angle):
    x, y, z = axis
    n = _hypot(x, y, z)
    x, y, z = x / n, y / n, z / n
    h = 0.5 * angle
    w = _cos(h)
    s = _sin(h)
    if w < 0.0:
        w = -w
        s = -s
    return (w, x * s + 0.0, y * s + 0.0, z * s + 0.0)


def quaternion_to_axis_angle(q):
    w, x, y, z = q
    n = _hypot(x, y, z)
    if w < 0.0:
        w = -w
        n = -n
    return (x / n + 0.0, y / n + 0.0, z / n + 0.0), 2.0 * _atan2(abs(n), w)


def quaternion_to_matrix(q):
    w, x, y, z = q
    s = 2.0 / (w * w + x * x + y * y + z * z)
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


def matrix_to_quaternion(m):
    (a, b, c), (d, e, f), (g, h, i) = m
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
    return (w / n, x / n + 0.0, y / n + 0.0, z / n + 0.0)


def matrix_to_axis_angle(m):
    (a, b, c), (d, e, f), (g, h, i) = m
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
    w, x, y, z = w / n, x / n + 0.0, y / n + 0.0, z / n + 0.0
    n = _hypot(x, y, z)
    return (x / n + 0.0, y / n + 0.0, z / n + 0.0), 2.0 * _atan2(n, w)


def euler_to_quaternion_xyz(angles):
    """Extrinsic x, y, z (roll, pitch, yaw)."""
    c, b, a = angles
    h = 0.5 * a
    c0 = _cos(h)
    s0 = _sin(h)
    h = 0.5 * b
    c1 = _cos(h)
    s1 = _sin(h)
    h = 0.5 * c
    c2 = _cos(h)
    s2 = _sin(h)
    c0c1 = c0 * c1
    s0s1 = s0 * s1
    c0s1 = c0 * s1
    s0c1 = s0 * c1
    w = c0c1 * c2 + s0s1 * s2
    z = s0c1 * c2 - c0s1 * s2
    y = c0s1 * c2 + s0c1 * s2
    x = c0c1 * s2 - s0s1 * c2
    if w < 0.0:
        return (-w, 0.0 - x, 0.0 - y, 0.0 - z)
    return (w, x + 0.0, y + 0.0, z + 0.0)


def euler_to_quaternion_ZYX(angles):
    """Intrinsic Z, Y, X (yaw, pitch, roll): the same rotation as xyz reversed."""
    a, b, c = angles
    h = 0.5 * a
    c0 = _cos(h)
    s0 = _sin(h)
    h = 0.5 * b
    c1 = _cos(h)
    s1 = _sin(h)
    h = 0.5 * c
    c2 = _cos(h)
    s2 = _sin(h)
    c0c1 = c0 * c1
    s0s1 = s0 * s1
    c0s1 = c0 * s1
    s0c1 = s0 * c1
    w = c0c1 * c2 + s0s1 * s2
    z = s0c1 * c2 - c0s1 * s2
    y = c0s1 * c2 + s0c1 * s2
    x = c0c1 * s2 - s0s1 * c2
    if w < 0.0:
        return (-w, 0.0 - x, 0.0 - y, 0.0 - z)
    return (w, x + 0.0, y + 0.0, z + 0.0)


def euler_to_quaternion_zxz(angles):
    """Extrinsic z, x, z (proper Euler)."""
    a2, a1, a0 = angles
    h1 = 0.5 * a1
    c1 = _cos(h1)
    s1 = _sin(h1)
    hp = 0.5 * a0 + 0.5 * a2
    hm = 0.5 * a0 - 0.5 * a2
    w = c1 * _cos(hp)
    z = c1 * _sin(hp)
    x = s1 * _cos(hm)
    y = s1 * _sin(hm)
    if w < 0.0:
        return (-w, 0.0 - x, 0.0 - y, 0.0 - z)
    return (w, x + 0.0, y + 0.0, z + 0.0)


def euler_to_quaternion_ZXZ(angles):
    """Intrinsic Z, X, Z (proper Euler)."""
    a0, a1, a2 = angles
    h1 = 0.5 * a1
    c1 = _cos(h1)
    s1 = _sin(h1)
    hp = 0.5 * a0 + 0.5 * a2
    hm = 0.5 * a0 - 0.5 * a2
    w = c1 * _cos(hp)
    z = c1 * _sin(hp)
    x = s1 * _cos(hm)
    y = s1 * _sin(hm)
    if w < 0.0:
        return (-w, 0.0 - x, 0.0 - y, 0.0 - z)
    return (w, x + 0.0, y + 0.0, z + 0.0)


def quaternion_to_euler_xyz(q, tol=1e-9):
    """Extrinsic x, y, z: intrinsic axes z, y, x, odd parity."""
    w, x, y, z = q
    a = w - y
    b = z + x
    c = w + y
    d = z - x
    middle = 2.0 * _atan2(_hypot(c, d), _hypot(a, b))
    tp = _atan2(b, a)
    tm = _atan2(d, c)
    lock = middle <= tol or middle >= _PI - tol
    first = tp + tm
    third = tp - tm
    if first > _PI:
        first -= _TWO_PI
    elif first <= -_PI:
        first += _TWO_PI
    if third > _PI:
        third -= _TWO_PI
    elif third <= -_PI:
        third += _TWO_PI
    return (third + 0.0, middle - _HALF_PI, first + 0.0), lock


def quaternion_to_euler_ZYX(q, tol=1e-9):
    """Intrinsic Z, Y, X: odd parity."""
    w, x, y, z = q
    a = w - y
    b = z + x
    c = w + y
    d = z - x
    middle = 2.0 * _atan2(_hypot(c, d), _hypot(a, b))
    tp = _atan2(b, a)
    tm = _atan2(d, c)
    lock = middle <= tol or middle >= _PI - tol
    first = tp + tm
    third = tp - tm
    if first > _PI:
        first -= _TWO_PI
    elif first <= -_PI:
        first += _TWO_PI
    if third > _PI:
        third -= _TWO_PI
    elif third <= -_PI:
        third += _TWO_PI
    return (first + 0.0, middle - _HALF_PI, third + 0.0), lock


def quaternion_to_euler_zxz(q, tol=1e-9):
    """Extrinsic z, x, z: proper, intrinsic axes z, x, (y), even parity."""
    w, x, y, z = q
    middle = 2.0 * _atan2(_hypot(x, y), _hypot(w, z))
    tp = _atan2(z, w)
    tm = _atan2(y, x)
    lock = middle <= tol or middle >= _PI - tol
    first = tp + tm
    third = tp - tm
    if first > _PI:
        first -= _TWO_PI
    elif first <= -_PI:
        first += _TWO_PI
    if third > _PI:
        third -= _TWO_PI
    elif third <= -_PI:
        third += _TWO_PI
    return (third + 0.0, middle, first + 0.0), lock


def quaternion_to_euler_ZXZ(q, tol=1e-9):
    """Intrinsic Z, X, Z: proper, even parity."""
    w, x, y, z = q
    middle = 2.0 * _atan2(_hypot(x, y), _hypot(w, z))
    tp = _atan2(z, w)
    tm = _atan2(y, x)
    lock = middle <= tol or middle >= _PI - tol
    first = tp + tm
    third = tp - tm
    if first > _PI:
        first -= _TWO_PI
    elif first <= -_PI:
        first += _TWO_PI
    if third > _PI:
        third -= _TWO_PI
    elif third <= -_PI:
        third += _TWO_PI
    return (first + 0.0, middle, third + 0.0), lock


def multiply(q1, q2):
    w1, x1, y1, z1 = q1
    w2, x2, y2, z2 = q2
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def conjugate(q):
    w, x, y, z = q
    return (w, -x, -y, -z)


def inverse(q):
    w, x, y, z = q
    n2 = w * w + x * x + y * y + z * z
    return (w / n2, -x / n2, -y / n2, -z / n2)


def normalize(q):
    w, x, y, z = q
    n = _hypot(w, x, y, z)
    return (w / n, x / n, y / n, z / n)


def rotate(q, p):
    w, x, y, z = q
    px, py, pz = p
    s = 2.0 / (w * w + x * x + y * y + z * z)
    tx = s * (y * pz - z * py)
    ty = s * (z * px - x * pz)
    tz = s * (x * py - y * px)
    return (px + w * tx + y * tz - z * ty, py + w * ty + z * tx - x * tz,
            pz + w * tz + x * ty - y * tx)


def compose(q1, q2):
    """Frame 'moving': ``q1 q2``, renormalized by the library's series of 1 / sqrt(n2)."""
    w1, x1, y1, z1 = q1
    w2, x2, y2, z2 = q2
    w = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2
    x = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2
    y = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2
    z = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2
    n2 = w * w + x * x + y * y + z * z
    d = n2 - 1.0
    if -1e-6 < d < 1e-6:
        s = 1.0 - 0.5 * d + 0.375 * d * d
    else:
        s = 1.0 / _sqrt(n2)
    return (w * s, x * s, y * s, z * s)


def slerp(q1, q2, t):
    w1, x1, y1, z1 = q1
    n = _hypot(w1, x1, y1, z1)
    w1, x1, y1, z1 = w1 / n, x1 / n, y1 / n, z1 / n
    w2, x2, y2, z2 = q2
    n = _hypot(w2, x2, y2, z2)
    w2, x2, y2, z2 = w2 / n, x2 / n, y2 / n, z2 / n
    if w1 * w2 + x1 * x2 + y1 * y2 + z1 * z2 < 0.0:
        w2, x2, y2, z2 = -w2, -x2, -y2, -z2
    theta = 2.0 * _atan2(_hypot(w1 - w2, x1 - x2, y1 - y2, z1 - z2),
                         _hypot(w1 + w2, x1 + x2, y1 + y2, z1 + z2))
    s = _sin(theta)
    a = _sin((1.0 - t) * theta) / s
    b = _sin(t * theta) / s
    w, x, y, z = a * w1 + b * w2, a * x1 + b * x2, a * y1 + b * y2, a * z1 + b * z2
    n = _hypot(w, x, y, z)
    return (w / n, x / n, y / n, z / n)


def rotation_vector_to_quaternion(v):
    x, y, z = v
    angle = _hypot(x, y, z)
    h = 0.5 * angle
    w = _cos(h)
    s = _sin(h) / angle
    if w < 0.0:
        w = -w
        s = -s
    return (w, x * s + 0.0, y * s + 0.0, z * s + 0.0)


def quaternion_to_rotation_vector(q):
    w, x, y, z = q
    n = _hypot(x, y, z)
    if w < 0.0:
        w = -w
        n = -n
    angle = 2.0 * _atan2(abs(n), w)
    return ((x / n + 0.0) * angle, (y / n + 0.0) * angle, (z / n + 0.0) * angle)
