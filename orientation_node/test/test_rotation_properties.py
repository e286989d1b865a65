"""
Property tests of orientation_node.rotation (hypothesis; the derandomized profile is in conftest).

The canonical-form rules of the README are checked over the edge sets of
test_rotation_edges (angles within 1e-12..1e-6 of 0 and π, exactly π, Euler
middle angles about the singular values), with hypothesis choosing the axes.
"""

import math

from hypothesis import given, strategies as st

from helpers import check_axis_angle_rules, check_quaternion_rules, same_rotation

import orientation_node.rotation as rot


finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)
wide = st.floats(allow_nan=False, allow_infinity=False)
angle = st.floats(min_value=-20.0, max_value=20.0, allow_nan=False)
vec3 = st.tuples(finite, finite, finite).filter(lambda v: math.hypot(*v) > 1e-6)
quat = st.tuples(finite, finite, finite, finite).filter(lambda q: math.hypot(*q) > 1e-6)


@given(vec3, angle)
def test_axis_angle_quaternion_matrix_agree(axis, phi):
    q = rot.axis_angle_to_quaternion(axis, phi)
    assert abs(rot.norm(q) - 1.0) < 1e-15 and q[0] >= 0.0
    m = rot.axis_angle_to_matrix(axis, phi)
    assert same_rotation(rot.matrix_to_quaternion(m), q, 1e-12)
    back_axis, back_angle = rot.quaternion_to_axis_angle(q)
    assert 0.0 <= back_angle <= math.pi
    assert same_rotation(rot.axis_angle_to_quaternion(back_axis, back_angle), q, 1e-12)


@given(quat, st.sampled_from(rot.SEQUENCES))
def test_euler_round_trip(q, seq):
    u = rot.normalize(q)
    angles, lock = rot.quaternion_to_euler(q, seq)
    # a quaternion difference is half the rotation angle
    tol = rot.GIMBAL_LOCK_TOLERANCE / 2 + 1e-12 if lock else 1e-12
    assert same_rotation(rot.euler_to_quaternion(angles, seq), u, tol)


@given(quat, quat, st.tuples(finite, finite, finite))
def test_compose_acts_like_successive_rotation(q1, q2, p):
    fixed = rot.compose(q1, q2, 'fixed')
    moving = rot.compose(q1, q2, 'moving')
    scale = 1.0 + max(abs(c) for c in p)
    step = rot.rotate(q2, rot.rotate(q1, p))
    assert max(abs(a - b) for a, b in zip(rot.rotate(fixed, p), step)) < 1e-9 * scale
    step = rot.rotate(q1, rot.rotate(q2, p))
    assert max(abs(a - b) for a, b in zip(rot.rotate(moving, p), step)) < 1e-9 * scale
    assert abs(rot.norm(fixed) - 1.0) < 1e-14


@given(st.tuples(wide, wide, wide, wide).filter(lambda q: any(q)))
def test_normalize_any_finite_quaternion(q):
    assert abs(rot.norm(rot.normalize(q)) - 1.0) < 1e-15


@given(quat, quat, st.floats(min_value=0.0, max_value=1.0))
def test_slerp_is_on_the_shortest_arc(q1, q2, t):
    r = rot.slerp(q1, q2, t)
    total = rot.angular_distance(q1, q2)
    assert abs(rot.norm(r) - 1.0) < 1e-14
    assert abs(rot.angular_distance(q1, r) - t * total) < 1e-9
    assert abs(rot.angular_distance(r, q2) - (1 - t) * total) < 1e-9


@given(vec3, vec3)
def test_rotation_between_maps_a_to_b(a, b):
    q = rot.rotation_between(a, b)
    ua = rot.unit3(a)
    got = rot.rotate(q, ua)
    ub = rot.unit3(b)
    # within rounding, except for vectors antiparallel within ANTIPARALLEL_TOLERANCE: one
    # fixed half-turn is used for those, which takes a to within that tolerance of b
    # (e.g. (0, 1e4, 1e-8) and (0, -1, 0), 1e-12 rad from opposite)
    near_opposite = math.hypot(*(x + y for x, y in zip(ua, ub))) <= rot.ANTIPARALLEL_TOLERANCE
    bound = rot.ANTIPARALLEL_TOLERANCE + 1e-14 if near_opposite else 1e-14
    assert max(abs(x - y) for x, y in zip(got, ub)) < bound


# ----------------------------------------------------------------------------- edge sets

PI = math.pi
DELTAS = [1e-12, 1e-11, 1e-10, 0.999e-9, 1.001e-9, 1e-8, 1e-7, 1e-6]
edge_angle = st.sampled_from(
    [0.0, PI, -PI, 2 * PI] + DELTAS + [-d for d in DELTAS] + [PI - d for d in DELTAS]
    + [d - PI for d in DELTAS] + [PI + d for d in DELTAS] + [2 * PI - d for d in DELTAS])
axis_component = st.one_of(st.sampled_from([0.0, -0.0, 1.0, -1.0, 1e-9, -1e-9]), finite)
edge_axis = st.tuples(axis_component, axis_component, axis_component).filter(
    lambda v: math.hypot(*v) > 1e-6)


@given(edge_axis, edge_angle)
def test_canonical_rules_hold_on_the_edges(axis, phi):
    q = rot.axis_angle_to_quaternion(axis, phi)
    check_quaternion_rules(q)
    m = rot.axis_angle_to_matrix(axis, phi)
    check_quaternion_rules(rot.matrix_to_quaternion(m))
    for out in (rot.quaternion_to_axis_angle(q), rot.matrix_to_axis_angle(m),
                rot.quaternion_to_axis_angle(tuple(-c for c in q))):
        check_axis_angle_rules(*out)
    v = tuple(c * phi for c in rot.unit3(axis))
    check_quaternion_rules(rot.rotation_vector_to_quaternion(v))
    assert math.hypot(*rot.quaternion_to_rotation_vector(q)) <= PI * (1 + 4e-16)


@given(edge_axis, edge_axis, edge_angle)
def test_canonical_at_exactly_pi_with_w_zero_or_tiny(axis, _, phi):
    u = rot.unit3(axis)
    for w in (0.0, -0.0, math.cos(PI / 2), -math.cos(PI / 2)):
        check_axis_angle_rules(*rot.quaternion_to_axis_angle((w,) + u))
        check_quaternion_rules(rot.canonical(rot.normalize((w,) + u)))


@given(st.sampled_from(rot.SEQUENCES), st.floats(-PI, PI), st.floats(-PI, PI),
       st.sampled_from(DELTAS + [0.0]), st.sampled_from([-1.0, 1.0]), st.booleans())
def test_euler_ranges_on_the_edges(seq, a0, a2, delta, sign, other_singularity):
    proper = seq[0].lower() == seq[2].lower()
    if proper:
        middle = (PI if other_singularity else 0.0) + sign * delta
    else:
        middle = (-PI / 2 if other_singularity else PI / 2) + sign * delta
    q = rot.euler_to_quaternion((a0, middle, a2), seq)
    check_quaternion_rules(q)
    (first, mid, third), lock = rot.quaternion_to_euler(q, seq)
    assert -PI < first <= PI and -PI < third <= PI
    assert (0.0 <= mid <= PI) if proper else (-PI / 2 <= mid <= PI / 2)
    if lock:
        assert third == 0.0
        assert mid in ((0.0, PI) if proper else (-PI / 2, PI / 2))
    assert lock == (delta < rot.GIMBAL_LOCK_TOLERANCE)
