"""
The floor of the math benchmark: minimal plain-Python rotations with the same input checks.

Each function does the least a correct implementation must: unpack, check the
input is finite and non-degenerate (raising ValueError), compute the closed form,
return a tuple. No tables, no error messages worth reading, no extra robustness
(no rescaling of huge or tiny inputs). orientation_node.rotation is held to within
1.5x of these.
"""

import math

_isfinite = math.isfinite
_hypot = math.hypot
_sqrt = math.sqrt
_sin = math.sin
_cos = math.cos
_atan2 = math.atan2


def _fin(*vals):
    for v in vals:
        if not _isfinite(v):
            raise ValueError('not finite')


def axis_angle_to_quaternion(axis, angle):
    x, y, z = axis
    n = _hypot(x, y, z)
    if not 0.0 < n < math.inf or not _isfinite(angle):
        raise ValueError('bad axis-angle')
    w = _cos(angle / 2)
    s = _sin(angle / 2) / n
    if w < 0:
        w, s = -w, -s
    return (w, x * s, y * s, z * s)


def axis_angle_to_matrix(axis, angle):
    x, y, z = axis
    n = _hypot(x, y, z)
    if not 0.0 < n < math.inf or not _isfinite(angle):
        raise ValueError('bad axis-angle')
    x, y, z = x / n, y / n, z / n
    c = _cos(angle)
    s = _sin(angle)
    v = 1 - c
    return ((c + x * x * v, x * y * v - z * s, x * z * v + y * s),
            (x * y * v + z * s, c + y * y * v, y * z * v - x * s),
            (x * z * v - y * s, y * z * v + x * s, c + z * z * v))


def quaternion_to_axis_angle(q):
    w, x, y, z = q
    n = _hypot(x, y, z)
    if not 0.0 < _hypot(w, n) < math.inf:
        raise ValueError('bad quaternion')
    if n == 0.0:
        return (1.0, 0.0, 0.0), 0.0
    if w < 0:
        w, n = -w, -n
    return (x / n, y / n, z / n), 2 * _atan2(abs(n), w)


def quaternion_to_matrix(q):
    w, x, y, z = q
    n2 = w * w + x * x + y * y + z * z
    if not 0.0 < n2 < math.inf:
        raise ValueError('bad quaternion')
    s = 2 / n2
    return ((1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)),
            (s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x)),
            (s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y)))


def matrix_to_quaternion(m, tol=1e-6):
    (a, b, c), (d, e, f), (g, h, i) = m
    err = _sqrt((a * a + b * b + c * c - 1) ** 2 + (d * d + e * e + f * f - 1) ** 2
                + (g * g + h * h + i * i - 1) ** 2 + 2 * ((a * d + b * e + c * f) ** 2
                + (a * g + b * h + c * i) ** 2 + (d * g + e * h + f * i) ** 2))
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    if not (err <= tol and det > 0):
        raise ValueError('not a rotation')
    tr = a + e + i
    if tr >= a and tr >= e and tr >= i:
        q = (1 + tr, h - f, c - g, d - b)
    elif a >= e and a >= i:
        q = (h - f, 1 + a - e - i, b + d, c + g)
    elif e >= i:
        q = (c - g, b + d, 1 - a + e - i, f + h)
    else:
        q = (d - b, c + g, f + h, 1 - a - e + i)
    n = _sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    if q[0] < 0:
        n = -n
    return (q[0] / n, q[1] / n, q[2] / n, q[3] / n)


def matrix_to_axis_angle(m):
    return quaternion_to_axis_angle(matrix_to_quaternion(m))


def euler_to_quaternion(angles, sequence='xyz'):
    if sequence != 'xyz':
        raise ValueError('only xyz in the floor')
    a, b, c = angles
    _fin(a, b, c)
    ca, sa = _cos(a / 2), _sin(a / 2)
    cb, sb = _cos(b / 2), _sin(b / 2)
    cc, sc = _cos(c / 2), _sin(c / 2)
    w = cc * cb * ca + sc * sb * sa
    x = cc * cb * sa - sc * sb * ca
    y = cc * sb * ca + sc * cb * sa
    z = sc * cb * ca - cc * sb * sa
    if w < 0:
        return (-w, -x, -y, -z)
    return (w, x, y, z)


def quaternion_to_euler(q, sequence='xyz'):
    if sequence != 'xyz':
        raise ValueError('only xyz in the floor')
    w, x, y, z = q
    n = _hypot(w, x, y, z)
    if not 0.0 < n < math.inf:
        raise ValueError('bad quaternion')
    w, x, y, z = w / n, x / n, y / n, z / n
    sp = 2 * (w * y - z * x)
    if abs(sp) >= 1 - 1e-12:
        return (2 * _atan2(x, w), math.copysign(math.pi / 2, sp), 0.0), True
    roll = _atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    yaw = _atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return (roll, math.asin(sp), yaw), False


def multiply(q1, q2):
    w1, x1, y1, z1 = q1
    w2, x2, y2, z2 = q2
    r = (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
         w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)
    _fin(*r)
    return r


def conjugate(q):
    w, x, y, z = q
    _fin(w, x, y, z)
    return (w, -x, -y, -z)


def inverse(q):
    w, x, y, z = q
    n2 = w * w + x * x + y * y + z * z
    if not 0.0 < n2 < math.inf:
        raise ValueError('bad quaternion')
    return (w / n2, -x / n2, -y / n2, -z / n2)


def normalize(q):
    w, x, y, z = q
    n = _hypot(w, x, y, z)
    if not 0.0 < n < math.inf:
        raise ValueError('bad quaternion')
    return (w / n, x / n, y / n, z / n)


def rotate(q, p):
    w, x, y, z = q
    n2 = w * w + x * x + y * y + z * z
    if not 0.0 < n2 < math.inf:
        raise ValueError('bad quaternion')
    px, py, pz = p
    _fin(px, py, pz)
    s = 2 / n2
    tx = s * (y * pz - z * py)
    ty = s * (z * px - x * pz)
    tz = s * (x * py - y * px)
    return (px + w * tx + y * tz - z * ty, py + w * ty + z * tx - x * tz,
            pz + w * tz + x * ty - y * tx)


def compose(q1, q2, frame='fixed'):
    if frame == 'fixed':
        q1, q2 = q2, q1
    elif frame != 'moving':
        raise ValueError('bad frame')
    return normalize(multiply(q1, q2))


def slerp(q1, q2, t):
    if not 0.0 <= t <= 1.0:
        raise ValueError('bad t')
    w1, x1, y1, z1 = normalize(q1)
    w2, x2, y2, z2 = normalize(q2)
    d = w1 * w2 + x1 * x2 + y1 * y2 + z1 * z2
    if d < 0:
        w2, x2, y2, z2, d = -w2, -x2, -y2, -z2, -d
    theta = math.acos(min(d, 1.0))
    s = _sin(theta)
    if s < 1e-12:
        a, b = 1 - t, t
    else:
        a, b = _sin((1 - t) * theta) / s, _sin(t * theta) / s
    return normalize((a * w1 + b * w2, a * x1 + b * x2, a * y1 + b * y2, a * z1 + b * z2))


def rotation_vector_to_quaternion(v):
    x, y, z = v
    angle = _hypot(x, y, z)
    if not angle < math.inf:
        raise ValueError('not finite')
    if angle == 0.0:
        return (1.0, 0.0, 0.0, 0.0)
    w = _cos(angle / 2)
    s = _sin(angle / 2) / angle
    if w < 0:
        w, s = -w, -s
    return (w, x * s, y * s, z * s)


def quaternion_to_rotation_vector(q):
    (x, y, z), angle = quaternion_to_axis_angle(q)
    return (x * angle, y * angle, z * angle)
