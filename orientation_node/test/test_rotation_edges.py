"""
Edge sweep of orientation_node.rotation against a 50-digit reference (test/exact.py).

Every public conversion, both directions, on inputs where floating point cancels:
angles within 1e-12..1e-6 of 0 and of π, exactly π (w = 0.0 and w = 6e-17),
vectors within 1e-12..1e-6 of parallel and of opposite, matrices of such rotations,
Euler middle angles 1e-12..1e-6 from the singular value on both sides of
GIMBAL_LOCK_TOLERANCE. The error of each result is the rotation angle between it
and the exact answer, limit LIMIT except where a documented tolerance says otherwise.
Randomness is seeded.
"""

import math
import random

import exact as X
from helpers import check_axis_angle_rules, check_quaternion_rules
import pytest

import orientation_node.rotation as rot

LIMIT = 1e-12
PI = math.pi
SEED = 20261214

# distances from a singular value, both sides of GIMBAL_LOCK_TOLERANCE (1e-9)
DELTAS = [1e-12, 1e-11, 1e-10, 0.999e-9, 1.001e-9, 1e-8, 1e-7, 1e-6]
EDGE_ANGLES = ([0.0] + DELTAS + [-d for d in DELTAS]
               + [PI - d for d in DELTAS] + [PI, -PI] + [-(PI - d) for d in DELTAS]
               + [2 * PI - d for d in DELTAS] + [2 * PI, PI + 1e-9])


def _axes(n, seed):
    rng = random.Random(seed)
    out = [(1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0),
           (0.0, -3.0, 4.0), (-1.0, -1.0, -1.0), (1e-3, -1.0, 1e-9)]
    while len(out) < n:
        out.append(tuple(rng.gauss(0.0, 1.0) for _ in range(3)))
    return out


AXES = _axes(16, SEED)
CASES = [(axis, angle) for axis in AXES for angle in EDGE_ANGLES]


def _ids(cases):
    return [f'{i}' for i in range(len(cases))]


# --------------------------------------------------------------------- the two reproducers

def test_pi_about_minus_x_comes_back_about_plus_x_exactly():
    q = rot.axis_angle_to_quaternion((-1, 0, 0), PI)
    assert q[0] == math.cos(PI / 2) and q[0] > 0.0   # 6.1e-17, not 0
    assert rot.quaternion_to_axis_angle(q) == ((1.0, 0.0, 0.0), PI)
    assert rot.matrix_to_axis_angle(rot.axis_angle_to_matrix((-1, 0, 0), PI)) == (
        (1.0, 0.0, 0.0), PI)
    assert rot.quaternion_to_rotation_vector(q) == (PI, 0.0, 0.0)


@pytest.mark.parametrize('w', [0.0, 6.123233995736766e-17, 1e-17, -1e-17, -0.0])
@pytest.mark.parametrize('v', [(-1.0, 0.0, 0.0), (0.0, -0.6, 0.8), (0.0, 0.0, -1.0),
                               (-0.6, 0.0, -0.8)])
def test_outputs_at_pi_follow_the_tie_rule(w, v):
    axis, angle = rot.quaternion_to_axis_angle((w,) + v)
    assert angle == PI
    assert axis == tuple(-c + 0.0 for c in v)
    assert rot.quaternion_to_rotation_vector((w,) + v) == tuple(PI * c for c in axis)


def test_outside_pi_the_axis_keeps_its_sign():
    # |w| = 1e-15: the angle is below math.pi, so the axis is not flipped
    axis, angle = rot.quaternion_to_axis_angle((1e-15, -1.0, 0.0, 0.0))
    assert angle < PI and axis == (-1.0, 0.0, 0.0)


def test_rotation_between_near_opposite_reproducers():
    a = (1, 1, 1)
    b = (-1.0000000000007072, -1.0000000000007072, -0.9999999999985858)
    q = rot.rotation_between(a, b)
    assert q[0] >= 0.0
    assert _mapping_error(q, a, b) <= LIMIT
    q = rot.rotation_between((1, 0, 0), (-1, 1e-7, 0))
    assert _mapping_error(q, (1, 0, 0), (-1, 1e-7, 0)) <= 1e-15
    assert X.q_error(q, _exact_between((1, 0, 0), (-1, 1e-7, 0))) <= 1e-15


# --------------------------------------------------------------------- axis-angle

@pytest.mark.parametrize('axis,angle', CASES, ids=_ids(CASES))
def test_axis_angle_both_ways(axis, angle):
    ref = X.axis_angle_q(axis, angle)
    q = rot.axis_angle_to_quaternion(axis, angle)
    check_quaternion_rules(q)
    assert X.q_error(q, ref) <= LIMIT
    m = rot.axis_angle_to_matrix(axis, angle)
    assert X.matrix_error(m, X.matrix_of(ref)) <= LIMIT
    # back: the exact rotation of the float quaternion and of the float matrix
    for source, back in ((q, rot.quaternion_to_axis_angle(q)),
                         (None, rot.matrix_to_axis_angle(m))):
        check_axis_angle_rules(*back)
        target = ref if source is None else tuple(X.D(c) for c in source)
        assert X.q_error(rot.axis_angle_to_quaternion(*back), target) <= LIMIT
        assert X.q_error(X.to_float(X.axis_angle_q(*back)), target) <= LIMIT
    neg = tuple(-c for c in q)
    assert rot.quaternion_to_axis_angle(neg) == rot.quaternion_to_axis_angle(q)


@pytest.mark.parametrize('axis,angle', CASES, ids=_ids(CASES))
def test_rotation_vector_both_ways(axis, angle):
    u = X.to_float(X.unit(axis))
    v = tuple(c * angle for c in u)
    q = rot.rotation_vector_to_quaternion(v)
    check_quaternion_rules(q)
    assert X.q_error(q, X.rotation_vector_q(v)) <= LIMIT
    back = rot.quaternion_to_rotation_vector(q)
    assert math.hypot(*back) <= PI * (1.0 + 4e-16)   # |axis| = 1 to rounding
    assert X.q_error(X.to_float(X.rotation_vector_q(back)), tuple(X.D(c) for c in q)) <= LIMIT
    axis_out, angle_out = rot.quaternion_to_axis_angle(q)
    assert back == tuple(c * angle_out for c in axis_out)


# --------------------------------------------------------------------- matrices

@pytest.mark.parametrize('axis,angle', CASES, ids=_ids(CASES))
def test_matrix_quaternion_both_ways(axis, angle):
    ref = X.axis_angle_q(axis, angle)
    m = X.to_float(X.matrix_of(ref))
    q = rot.matrix_to_quaternion(m)
    check_quaternion_rules(q)
    assert X.q_error(q, ref) <= LIMIT
    qf = X.to_float(ref)
    assert X.matrix_error(rot.quaternion_to_matrix(qf), X.matrix_of(qf)) <= LIMIT
    assert X.matrix_error(rot.quaternion_to_matrix(tuple(-c for c in qf)),
                          X.matrix_of(qf)) <= LIMIT


@pytest.mark.parametrize('v', [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0),
                               (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0),
                               (0.0, 0.6, -0.8), (-0.6, 0.0, 0.8), (0.6, -0.8, 0.0)])
def test_matrix_of_a_half_turn_gives_the_tie_quaternion(v):
    # an exact half-turn matrix: 2 v vᵀ - I; w comes out as exactly 0
    m = tuple(tuple(2 * a * b - (1.0 if i == j else 0.0) for j, b in enumerate(v))
              for i, a in enumerate(v))
    q = rot.matrix_to_quaternion(m)
    check_quaternion_rules(q)
    assert X.q_error(q, (0, *v)) <= 1e-15
    axis, angle = rot.matrix_to_axis_angle(m)
    assert angle == PI
    check_axis_angle_rules(axis, angle)


# --------------------------------------------------------------------- Euler angles

def _euler_cases():
    rng = random.Random(SEED + 1)
    cases = []
    for seq in rot.SEQUENCES:
        proper = seq[0].lower() == seq[2].lower()
        singular = [0.0, PI] if proper else [PI / 2, -PI / 2]
        for s in singular:
            for d in DELTAS + [0.0]:
                for sign in (-1, 1):
                    middle = s + sign * d
                    outer = (rng.uniform(-PI, PI), rng.uniform(-PI, PI))
                    cases.append((seq, (outer[0], middle, outer[1])))
    return cases


EULER_CASES = _euler_cases()


@pytest.mark.parametrize('seq,angles', EULER_CASES, ids=_ids(EULER_CASES))
def test_euler_both_ways_near_gimbal_lock(seq, angles):
    tol = rot.GIMBAL_LOCK_TOLERANCE
    ref = X.euler_q(angles, seq)
    q = rot.euler_to_quaternion(angles, seq)
    check_quaternion_rules(q)
    assert X.q_error(q, ref) <= LIMIT
    back, lock = rot.quaternion_to_euler(q, seq)
    first, middle, third = back
    assert -PI < first <= PI and -PI < third <= PI
    proper = seq[0].lower() == seq[2].lower()
    if proper:
        assert 0.0 <= middle <= PI
        distance = min(middle, PI - middle)
    else:
        assert -PI / 2 <= middle <= PI / 2
        distance = PI / 2 - abs(middle)
    err = X.q_error(X.to_float(X.euler_q(back, seq)), tuple(X.D(c) for c in q))
    true_distance = abs(abs(angles[1]) - (PI / 2 if not proper else 0.0))
    if proper:
        true_distance = min(abs(angles[1]), abs(PI - abs(angles[1])))
    if lock:
        assert true_distance <= tol
        assert third == 0.0
        assert middle in ((0.0, PI) if proper else (-PI / 2, PI / 2))
        # snapping the middle angle moves the rotation by its distance from the singularity
        assert err <= true_distance + LIMIT
        return
    assert distance > tol and true_distance > tol
    assert err <= LIMIT
    # away from the lock, the middle angle itself is well conditioned
    exact_middle = abs(angles[1]) if proper else angles[1]
    if proper and exact_middle > PI:
        exact_middle = 2 * PI - exact_middle
    if not proper and abs(exact_middle) > PI / 2:
        exact_middle = math.copysign(PI, exact_middle) - exact_middle
    assert abs(middle - exact_middle) <= 1e-15 + 4e-16 * abs(exact_middle)


# --------------------------------------------------------------------- vectors

def _exact_between(a, b):
    """Return the shortest rotation a -> b: about â × b̂ by the angle between them."""
    axis = X.cross(X.unit(a), X.unit(b))
    return X.axis_angle_q(axis, X.vector_angle(a, b))


def _mapping_error(q, a, b):
    """Angle [rad] between the rotated a and the direction of b."""
    ra = X.rotate(tuple(X.D(c) for c in q), a)
    return float(X.vector_angle(ra, b))


def _vector_pairs():
    rng = random.Random(SEED + 2)
    pairs = []
    for _ in range(12):
        a = tuple(rng.gauss(0.0, 1.0) for _ in range(3))
        perp = X.unit(X.cross(a, tuple(rng.gauss(0.0, 1.0) for _ in range(3))))
        for d in DELTAS + [3e-12, 1.5e-12]:
            for angle in (d, PI - d):
                b = X.to_float(X.rotate(X.axis_angle_q(perp, angle), a))
                scale = rng.choice((0.5, 1.0, 3.0))
                b = tuple(c * scale for c in b)
                pairs.append((a, b))
    pairs.append(((1.0, 0.0, 0.0), (1.0, 1e-300, 0.0)))
    pairs.append(((0.0, 0.0, 2.0), (1e-12, 0.0, -1.0)))
    pairs.append(((1.0, 2.0, 3.0), (-2.0, -4.0, -6.0)))
    return pairs


PAIRS = _vector_pairs()


@pytest.mark.parametrize('a,b', PAIRS, ids=_ids(PAIRS))
def test_rotation_between_near_parallel_and_opposite(a, b):
    q = rot.rotation_between(a, b)
    check_quaternion_rules(q)
    h = float(X.norm([x + y for x, y in zip(X.unit(a), X.unit(b))]))
    tol = rot.ANTIPARALLEL_TOLERANCE
    if q[0] == 0.0:
        # the documented half-turn, chosen only at |â + b̂| <= tol (to rounding):
        # a goes to -â, within the tolerance of b
        assert h <= tol * (1 + 1e-9)
        assert _mapping_error(q, a, b) <= tol * (1 + 1e-9)
        assert abs(sum(x * y for x, y in zip(q[1:], X.to_float(X.unit(a))))) <= 1e-16
        return
    assert h > tol * (1 - 1e-9)
    assert _mapping_error(q, a, b) <= LIMIT
    # shortest: the rotation angle is the angle between the vectors
    angle = float(2 * X.atan2(X.norm(q[1:]), X.D(q[0])))
    assert abs(angle - float(X.vector_angle(a, b))) <= LIMIT
    # the axis: exact to the conditioning of the problem near opposite vectors (the
    # inputs' own rounding of 1e-16 turns the exact axis by 1e-16 / |â + b̂|)
    assert X.q_error(q, _exact_between(a, b)) <= LIMIT + 2e-15 / h


# --------------------------------------------------------------------- algebra and slerp

def _quaternion_pairs():
    rng = random.Random(SEED + 3)
    pairs = []
    for _ in range(8):
        axis = tuple(rng.gauss(0.0, 1.0) for _ in range(3))
        base = X.to_float(X.axis_angle_q(axis, rng.uniform(-PI, PI)))
        other_axis = tuple(rng.gauss(0.0, 1.0) for _ in range(3))
        for angle in DELTAS + [PI - d for d in DELTAS] + [PI]:
            step = X.axis_angle_q(other_axis, angle)
            pairs.append((base, X.to_float(X.qmul(base, step))))
    return pairs


QPAIRS = _quaternion_pairs()


@pytest.mark.parametrize('q1,q2', QPAIRS, ids=_ids(QPAIRS))
def test_distance_compose_and_rotate_at_the_edges(q1, q2):
    d1, d2 = (tuple(X.D(c) for c in q) for q in (q1, q2))
    exact = float(X.angle_between_q(d1, d2))
    assert abs(rot.angular_distance(q1, q2) - exact) <= LIMIT
    assert abs(rot.angular_distance(q1, tuple(-c for c in q2)) - exact) <= LIMIT
    for frame, product in (('fixed', X.qmul(d2, d1)), ('moving', X.qmul(d1, d2))):
        assert X.q_error(rot.compose(q1, q2, frame), product) <= LIMIT
    assert X.q_error(rot.multiply(rot.inverse(q1), q2), X.qmul(X.conj(d1), d2)) <= LIMIT
    p = (0.3, -1.2, 2.0)
    assert float(X.vector_angle(rot.rotate(q2, p), X.rotate(d2, p))) <= LIMIT


@pytest.mark.parametrize('q1,q2', QPAIRS, ids=_ids(QPAIRS))
@pytest.mark.parametrize('t', [0.0, 1e-9, 0.25, 0.5, 1.0 - 1e-9, 1.0])
def test_slerp_at_the_edges(q1, q2, t):
    out = rot.slerp(q1, q2, t)
    assert abs(math.hypot(*out) - 1.0) <= 4e-16
    assert X.q_error(out, X.slerp(q1, q2, t)) <= LIMIT


# An exact zero w from Euler angles: a1 = a2 = π makes w = c0 c1 c2 - s0 s1 s2 with
# c1 c2 = cos(π/2)² a double, and a0 = 2 cos(π/2)² (sin of its half is itself) cancels it.
_C2 = math.cos(math.pi / 2) ** 2


@pytest.mark.parametrize('angles, sequence, expected', [
    ((2 * _C2, math.pi, math.pi), 'zyx', (0.0, math.cos(math.pi / 2), math.cos(math.pi / 2),
                                          1.0)),
    ((-2 * _C2, math.pi, math.pi), 'xyz', (0.0, 1.0, -math.cos(math.pi / 2),
                                           -math.cos(math.pi / 2))),
])
def test_euler_angles_with_an_exact_zero_w_give_the_canonical_sign(angles, sequence, expected):
    q = rot.euler_to_quaternion(angles, sequence)
    assert q == expected and math.copysign(1.0, q[0]) == 1.0      # +0.0, never -0.0
    assert q == rot.canonical(rot.euler_to_quaternion(angles, sequence, signed=True))


def test_values_that_are_not_numbers_are_quoted_as_given_in_messages():
    from orientation_node.rotation._base import _fmt
    assert _fmt((1, 2.5, -3)) == '(1.0, 2.5, -3.0)'
    assert _fmt(('a', 1)) == "('a', 1)"
    assert _fmt((1j, 0.0)) == '(1j, 0.0)'
