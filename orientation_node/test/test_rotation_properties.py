"""Property tests of orientation_node.rotation (hypothesis, derandomized so runs repeat)."""

import math

from hypothesis import given, HealthCheck, settings, strategies as st

import orientation_node.rotation as rot

settings.register_profile('orientation', derandomize=True, max_examples=300, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile('orientation')

finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)
wide = st.floats(allow_nan=False, allow_infinity=False)
angle = st.floats(min_value=-20.0, max_value=20.0, allow_nan=False)
vec3 = st.tuples(finite, finite, finite).filter(lambda v: math.hypot(*v) > 1e-6)
quat = st.tuples(finite, finite, finite, finite).filter(lambda q: math.hypot(*q) > 1e-6)


def same_rotation(q1, q2, tol):
    d = max(abs(a - b) for a, b in zip(q1, q2))
    s = max(abs(a + b) for a, b in zip(q1, q2))
    return min(d, s) <= tol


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
    tol = 1e-8 if lock else 1e-12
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
    got = rot.rotate(q, rot.unit3(a))
    ub = rot.unit3(b)
    assert max(abs(x - y) for x, y in zip(got, ub)) < 1e-7
