"""
Reliability over real DDS: floods of bad input, load, large requests, faults.

Everything here is bounded in time; the figures the README quotes come from these
tests (message counts, rates, memory).
"""

import math
import os
import subprocess
import sys
import time

from geometry_msgs.msg import Point, Pose, PoseStamped, Quaternion, Vector3
from hypothesis import given, HealthCheck, settings, strategies as st
from orientation_interfaces.msg import AxisAngle, EulerAngles, EulerParameters, Orientation
from orientation_interfaces.srv import (ComposePoses, ConvertAxisAngle, ConvertEulerAngles,
                                        ConvertEulerParameters, ConvertQuaternion,
                                        ConvertRotationMatrix, ConvertRotationVector,
                                        Interpolate, RotatePoints)
import pytest
from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import SetParameters
from std_srvs.srv import Trigger

from ros_harness import LATCHED

from orientation_node.rules.parameters import MAX_REQUEST_ELEMENTS
import orientation_node.rotation as rot

PEERS = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'load_peers.py')
NASTY = [math.nan, math.inf, -math.inf, 0.0, -0.0, 1e-320, 5e-324, -1e-320, 1e308, -1e308,
         1.7976931348623157e308, 1.0, -1.0, 0.5, 1e-8]
nasty = st.sampled_from(NASTY) | st.floats(width=64)
SEQUENCES = ['', 'xyz', 'ZYX', 'zxz', 'xxy', 'xYz', 'abc', 'x' * 1000, 'xyz ', 'XY', '\u00e9yz']
sequences = st.sampled_from(SEQUENCES) | st.text(max_size=8)
FLOOD = settings(derandomize=True, max_examples=60, deadline=None,
                 suppress_health_check=list(HealthCheck))


def q(x, y, z, w):
    return Quaternion(x=x, y=y, z=z, w=w)


def finite_unit_xyzw(msg, tol=1e-9):
    vals = (msg.x, msg.y, msg.z, msg.w)
    norm = math.sqrt(sum(v * v for v in vals))
    return all(math.isfinite(v) for v in vals) and abs(norm - 1.0) <= tol


def check_orientation(o):
    assert finite_unit_xyzw(o.quaternion)
    assert o.quaternion.w >= 0.0
    assert all(math.isfinite(v) for v in o.rotation_matrix)
    assert all(math.isfinite(v) for v in o.euler_angles.angles)
    a = o.axis_angle
    assert abs(math.hypot(a.axis.x, a.axis.y, a.axis.z) - 1.0) < 1e-9
    assert 0.0 <= a.angle <= math.pi and o.euler_angles.sequence


class Watch:
    """Collect everything the node publishes, to check it was all finite and unit."""

    def __init__(self, harness):
        self.h = harness
        self.quaternions = harness.collector(Quaternion, '/quaternion', 1000)
        self.orientations = harness.collector(Orientation, '/orientation', 1000)
        self.poses = harness.collector(PoseStamped, '/pose', LATCHED)

    def all_good(self):
        for m in self.quaternions:
            assert finite_unit_xyzw(m)
        for o in self.orientations:
            check_orientation(o)
        for p in self.poses:
            assert finite_unit_xyzw(p.pose.orientation)
            pos = p.pose.position
            assert all(math.isfinite(v) for v in (pos.x, pos.y, pos.z))


@pytest.fixture(scope='module')
def watch(node, harness):
    w = Watch(harness)
    assert harness.spin_until(lambda: w.poses and harness.node.count_subscribers('/axis_angle'),
                              20.0)
    return w


def answered(res):
    if res.success:
        return True
    assert res.message, 'a refusal must say why'
    return False


# The expected verdict of every generated request, from the rules as the README states
# them (with the library deciding what only arithmetic can: a matrix within the
# orthonormality tolerance, a result that overflows). The node tests prove the node
# answers exactly that; test_policy.py checks the refusal texts.

def _finite(values):
    return all(math.isfinite(v) for v in values)


def _rotation_ok(xyzw):
    return _finite(xyzw) and any(v != 0.0 for v in xyzw)


def _sequence_ok(seq):
    return seq == '' or seq in rot.SEQUENCES


def _library_accepts(call, *args):
    try:
        call(*args)
    except rot.RotationError:
        return False
    return True


# ----------------------------------------------------------------------------- floods

@FLOOD
@given(x=nasty, y=nasty, z=nasty, angle=nasty, seq=sequences)
def test_flood_convert_axis_angle(node, harness, watch, x, y, z, angle, seq):
    req = ConvertAxisAngle.Request(euler_sequence=seq)
    req.axis_angle.axis.x, req.axis_angle.axis.y, req.axis_angle.axis.z = x, y, z
    req.axis_angle.angle = angle
    res = harness.call(ConvertAxisAngle, 'convert_axis_angle', req)
    good = (all(math.isfinite(v) for v in (x, y, z, angle)) and math.hypot(x, y, z) > 0
            and (seq == '' or seq in ('xyz', 'ZYX', 'zxz')))
    assert answered(res) == good, (res.message, x, y, z, angle, seq)
    if res.success:
        check_orientation(res.orientation)
    else:
        assert res.message.startswith(('axis_angle.', 'euler_sequence'))


@FLOOD
@given(vals=st.tuples(nasty, nasty, nasty, nasty), which=st.sampled_from(['q', 'ep']))
def test_flood_quaternion_and_euler_parameters(node, harness, watch, vals, which):
    if which == 'q':
        res = harness.call(ConvertQuaternion, 'convert_quaternion',
                           ConvertQuaternion.Request(quaternion=q(*vals)))
    else:
        ep = EulerParameters(e0=vals[0], e1=vals[1], e2=vals[2], e3=vals[3])
        res = harness.call(ConvertEulerParameters, 'convert_euler_parameters',
                           ConvertEulerParameters.Request(euler_parameters=ep))
    good = all(math.isfinite(v) for v in vals) and any(v != 0.0 for v in vals)
    assert answered(res) == good, (res.message, vals)
    if res.success:
        check_orientation(res.orientation)


@FLOOD
@given(m=st.lists(nasty, min_size=0, max_size=12))
def test_flood_rotation_matrix(node, harness, watch, m):
    req = (ConvertRotationMatrix.Request(rotation_matrix=m) if len(m) == 9
           else _matrix_request(m))
    res = harness.call(ConvertRotationMatrix, 'convert_rotation_matrix', req)
    v = req.rotation_matrix.tolist()
    good = _library_accepts(rot.check_matrix, (v[0:3], v[3:6], v[6:9]))
    assert answered(res) == good, (res.message, v)
    if res.success:
        check_orientation(res.orientation)


def _matrix_request(values):
    """float64[9] cannot hold another length: send 9 values derived from them instead."""
    padded = (list(values) + [0.0] * 9)[:9]
    return ConvertRotationMatrix.Request(rotation_matrix=padded)


@pytest.mark.parametrize('m,text', [
    ([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0], 'reflection'),
    ([-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0], 'reflection'),
    ([1.0, 0.3, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], 'not orthonormal'),
    ([2.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 2.0], 'not orthonormal'),
    ([0.0] * 9, 'not orthonormal'),
    ([1e308] * 9, 'not'),
    ([1e-320] * 9, 'not orthonormal'),
    ([math.nan] + [0.0] * 8, 'non-finite'),
])
def test_classic_bad_matrices(node, harness, watch, m, text):
    res = harness.call(ConvertRotationMatrix, 'convert_rotation_matrix',
                       ConvertRotationMatrix.Request(rotation_matrix=m))
    assert not res.success and text in res.message and 'rotation_matrix' in res.message


@FLOOD
@given(v=st.tuples(nasty, nasty, nasty), angles=st.tuples(nasty, nasty, nasty),
       seq=sequences, out_seq=sequences)
def test_flood_rotation_vector_and_euler_angles(node, harness, watch, v, angles, seq, out_seq):
    req = ConvertRotationVector.Request()
    req.rotation_vector.x, req.rotation_vector.y, req.rotation_vector.z = v
    res = harness.call(ConvertRotationVector, 'convert_rotation_vector', req)
    finite = all(math.isfinite(c) for c in v) and math.hypot(*v) < math.inf
    assert answered(res) == finite
    if res.success:
        check_orientation(res.orientation)
    req = ConvertEulerAngles.Request(euler_angles=EulerAngles(sequence=seq, angles=angles),
                                     euler_sequence=out_seq)
    res = harness.call(ConvertEulerAngles, 'convert_euler_angles', req)
    good = _sequence_ok(seq) and _sequence_ok(out_seq) and _finite(angles)
    assert answered(res) == good, (res.message, seq, out_seq, angles)
    if res.success:
        check_orientation(res.orientation)
        assert res.orientation.euler_angles.sequence == (out_seq or 'xyz')
    else:
        assert len(res.message) < 400     # a 1000-character sequence is not echoed whole


@FLOOD
@given(rotation=st.tuples(nasty, nasty, nasty, nasty),
       points=st.lists(st.tuples(nasty, nasty, nasty), max_size=20),
       frame=st.sampled_from(['', 'fixed', 'moving', 'diag', 'FIXED', 'x' * 1000]))
def test_flood_rotate_points_and_compose_poses(node, harness, watch, rotation, points, frame):
    req = RotatePoints.Request(rotation=q(*rotation),
                               points=[Point(x=a, y=b, z=c) for a, b, c in points])
    res = harness.call(RotatePoints, 'rotate_points', req)
    x, y, z, w = rotation
    good = _rotation_ok(rotation) and _library_accepts(
        rot.rotate_many, rot.normalize((w, x, y, z)) if _rotation_ok(rotation) else None, points)
    assert answered(res) == good, (res.message, rotation, points)
    if res.success:
        assert len(res.points) == len(points)
        assert all(math.isfinite(c) for p in res.points for c in (p.x, p.y, p.z))
    poses = []
    for a, b, c in points:
        p = Pose()
        p.position.x, p.position.y, p.position.z = a, b, c
        p.orientation = q(*rotation)
        poses.append(p)
    res = harness.call(ComposePoses, 'compose_poses',
                       ComposePoses.Request(poses=poses, frame=frame))
    good = frame in ('', 'fixed', 'moving') and (not points or (
        _rotation_ok(rotation) and all(_finite(p) for p in points) and _library_accepts(
            rot.compose_pose_list, [(p, rot.normalize((w, x, y, z))) for p in points],
            frame or 'fixed')))
    assert answered(res) == good, (res.message, rotation, points, frame)
    if res.success:
        assert finite_unit_xyzw(res.pose.orientation)
        pos = res.pose.position
        assert all(math.isfinite(c) for c in (pos.x, pos.y, pos.z))
    else:
        assert res.message and len(res.message) < 400


@FLOOD
@given(start=st.tuples(nasty, nasty, nasty, nasty),
       fractions=st.lists(nasty | st.floats(0.0, 1.0), max_size=30))
def test_flood_interpolate(node, harness, watch, start, fractions):
    req = Interpolate.Request(start=q(*start), end=q(0.0, 0.0, 0.0, 1.0), fractions=fractions)
    res = harness.call(Interpolate, 'interpolate', req)
    good = _rotation_ok(start) and all(0.0 <= f <= 1.0 for f in fractions)
    assert answered(res) == good, (res.message, start, fractions)
    if res.success:
        assert len(res.quaternions) == len(fractions)
        assert all(finite_unit_xyzw(m) for m in res.quaternions)
        assert all(0.0 <= f <= 1.0 for f in fractions)


def test_flood_topics_leave_pose_unchanged(node, harness, watch):
    """Thousands of bad messages on every topic: nothing published, pose unchanged."""
    assert harness.call(Trigger, 'reset').success
    harness.spin_for(0.2)
    n = harness.node
    pubs = {'aa': n.create_publisher(AxisAngle, '/axis_angle', 100),
            'ep': n.create_publisher(EulerParameters, '/euler_parameters', 100),
            'ea': n.create_publisher(EulerAngles, '/euler_angles', 100)}
    assert harness.spin_until(lambda: all(p.get_subscription_count() for p in pubs.values()))
    # the node may still be working through what an earlier test of the module sent (its
    # inputs are keep-all): counted from when no answer has come for a second
    settled = len(watch.quaternions) + 1
    deadline = time.monotonic() + 60.0
    while len(watch.quaternions) != settled and time.monotonic() < deadline:
        settled = len(watch.quaternions)
        harness.spin_for(1.0)
    assert len(watch.quaternions) == settled, 'the node kept answering earlier inputs'
    before_q = len(watch.quaternions)
    before_p = len(watch.poses)
    pose = watch.poses[-1].pose
    bad = [v for v in NASTY if not math.isfinite(v)] + [0.0, -0.0]
    sent = 0
    for a, b in [(a, b) for a in bad for b in bad] * 4:
        m = AxisAngle()
        m.axis.x, m.axis.y, m.axis.z, m.angle = a, b, 0.0, 1.0
        pubs['aa'].publish(m)
        m = AxisAngle()
        m.axis.x, m.axis.y, m.axis.z, m.angle = 1.0, 0.0, 0.0, a if a != 0 else math.nan
        pubs['aa'].publish(m)
        pubs['ep'].publish(EulerParameters(e0=a, e1=b, e2=0.0, e3=0.0))
        for seq in SEQUENCES[4:] + ['xyz']:
            angles = ([a if not math.isfinite(a) else math.nan, 0.0, 0.0] if seq == 'xyz'
                      else [0.1, 0.2, 0.3])
            pubs['ea'].publish(EulerAngles(sequence=seq, angles=angles))
            sent += 1
        sent += 3
        harness.spin_for(0.001)
    harness.spin_for(1.0)
    assert sent >= 1000
    assert len(watch.quaternions) == before_q
    assert len(watch.poses) == before_p
    assert watch.poses[-1].pose == pose
    assert node.alive()
    # every valid message sent afterwards is answered
    for i in range(20):
        m = AxisAngle()
        m.axis.z, m.angle = 1.0, 0.01
        pubs['aa'].publish(m)
        assert harness.spin_until(lambda: len(watch.quaternions) >= before_q + i + 1, 10.0)
    watch.all_good()
    assert harness.call(Trigger, 'reset').success
    for p in pubs.values():
        n.destroy_publisher(p)


def test_everything_published_was_finite_and_unit(node, harness, watch):
    # stands alone: one valid input of its own, then every message seen so far is checked
    pub = harness.node.create_publisher(AxisAngle, '/axis_angle', 10)
    try:
        assert harness.spin_until(lambda: pub.get_subscription_count() > 0, 10.0)
        before = len(watch.quaternions)
        m = AxisAngle()
        m.axis.z, m.angle = 1.0, 0.25
        pub.publish(m)
        assert harness.spin_until(lambda: len(watch.quaternions) > before, 10.0)
    finally:
        harness.node.destroy_publisher(pub)
    assert watch.quaternions and watch.poses
    watch.all_good()
    assert harness.call(Trigger, 'reset').success


# ----------------------------------------------------------------------------- large requests

def set_param(harness, name, value):
    v = ParameterValue(type=ParameterType.PARAMETER_INTEGER, integer_value=value)
    res = harness.call(SetParameters, 'set_parameters', SetParameters.Request(
        parameters=[Parameter(name=name, value=v)]))
    return res.results[0]


def test_large_requests_finish_and_limit_refuses(node, harness):
    n = 100_000
    points = [Point(x=float(i), y=1.0, z=0.0) for i in range(n)]
    # both clients answered once first, so the calls below test the node
    assert harness.call(RotatePoints, 'rotate_points', RotatePoints.Request(
        rotation=q(0.0, 0.0, 0.0, 1.0), points=[Point()])).success
    assert not harness.call(ConvertAxisAngle, 'convert_axis_angle', ConvertAxisAngle.Request(
        axis_angle=AxisAngle(angle=1.0))).success       # a zero axis: refused, but answered
    big = harness.client(RotatePoints, 'rotate_points')
    assert big.wait_for_service(timeout_sec=10)
    t0 = time.perf_counter()
    future = big.call_async(RotatePoints.Request(rotation=q(0.0, 0.0, 0.0, 1.0), points=points))
    # another caller meanwhile: answered too, at most after the big one
    small = harness.client(ConvertAxisAngle, 'convert_axis_angle').call_async(
        ConvertAxisAngle.Request(axis_angle=AxisAngle(angle=1.0)))
    assert harness.spin_until(lambda: future.done() and small.done(), 60.0)
    elapsed = time.perf_counter() - t0
    res = future.result()
    assert res.success and len(res.points) == n
    assert (res.points[5].x, res.points[5].y, res.points[5].z) == (5.0, 1.0, 0.0)
    assert not small.result().success       # zero axis: refused, but answered
    poses = [Pose() for _ in range(n)]
    for p in poses:
        p.orientation.w = 1.0
        p.position.x = 1e-3
    t1 = time.perf_counter()
    res = harness.call(ComposePoses, 'compose_poses', ComposePoses.Request(poses=poses),
                       timeout=60.0)
    compose_elapsed = time.perf_counter() - t1
    assert res.success and res.pose.position.x == pytest.approx(100.0)
    print(f'\n100000 points rotated in {elapsed:.2f} s, 100000 poses composed in '
          f'{compose_elapsed:.2f} s (round trips)')
    assert set_param(harness, 'max_request_elements', 1000).successful
    try:
        res = harness.call(RotatePoints, 'rotate_points', RotatePoints.Request(
            rotation=q(0.0, 0.0, 0.0, 1.0), points=points[:1001]))
        assert not res.success
        assert res.message == ('points has 1001 elements, more than max_request_elements '
                               '(1000); send a sensor_msgs/PointCloud2 to ~/rotate_cloud '
                               'instead')
        res = harness.call(ComposePoses, 'compose_poses', ComposePoses.Request(
            poses=poses[:1001]))
        assert not res.success and res.message.startswith('poses has 1001 elements')
        res = harness.call(Interpolate, 'interpolate', Interpolate.Request(
            start=q(0.0, 0.0, 0.0, 1.0), end=q(0.0, 0.0, 0.0, 1.0), fractions=[0.5] * 1001))
        assert not res.success and res.message.startswith('fractions has 1001 elements')
        res = harness.call(RotatePoints, 'rotate_points', RotatePoints.Request(
            rotation=q(0.0, 0.0, 0.0, 1.0), points=points[:1000]))
        assert res.success
    finally:
        assert set_param(harness, 'max_request_elements', MAX_REQUEST_ELEMENTS).successful


BIG_CALLER = '''
import sys, time, rclpy
from geometry_msgs.msg import Point, Quaternion
from orientation_interfaces.srv import RotatePoints
rclpy.init()
node = rclpy.create_node("big_caller")
client = node.create_client(RotatePoints, "/orientation_node/rotate_points")
client.wait_for_service(timeout_sec=10)
req = RotatePoints.Request(rotation=Quaternion(w=1.0),
                           points=[Point(x=float(i)) for i in range(int(sys.argv[1]))])
future = client.call_async(req)
while not future.done():
    rclpy.spin_once(node, timeout_sec=0.01)
print(time.monotonic(), future.result().message, flush=True)
'''


def test_inputs_are_answered_while_a_big_request_is_read(node, harness):
    """
    The worker thread reads and serves it: an input sent meanwhile is answered first.

    The request is over max_request_elements, so its answer is a short refusal that
    leaves as soon as the node has read it (a long read: 600 000 Point objects); the
    input goes out once the node's memory shows it is reading. On one thread the
    input would wait until the refusal had gone out.
    """
    answered = []
    sub = harness.node.create_subscription(Quaternion, 'quaternion',
                                           lambda m: answered.append(time.monotonic()), 100)
    pub = harness.node.create_publisher(AxisAngle, 'axis_angle', 10)
    assert set_param(harness, 'max_request_elements', 1000).successful
    try:
        assert harness.spin_until(lambda: pub.get_subscription_count() > 0)
        base = node.rss_kib()
        caller = subprocess.Popen([sys.executable, '-c', BIG_CALLER, '600000'],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            assert harness.spin_until(lambda: node.rss_kib() > base + 30_000
                                      or caller.poll() is not None, 120.0)
            pub.publish(AxisAngle(axis=Vector3(z=1.0), angle=0.5))
            assert harness.spin_until(lambda: caller.poll() is not None, 120.0)
            out, err = caller.communicate(timeout=30)
        finally:
            if caller.poll() is None:
                caller.kill()
        refused_at, message = out.split(' ', 1)
        assert message.startswith('points has 600000 elements, more than'), err
        assert harness.spin_until(lambda: answered, 10.0)
        assert answered[0] < float(refused_at), 'the input waited for the big request'
    finally:
        assert set_param(harness, 'max_request_elements', MAX_REQUEST_ELEMENTS).successful
        harness.node.destroy_publisher(pub)
        harness.node.destroy_subscription(sub)


# ----------------------------------------------------------------------------- faults

PUBLISHER_SCRIPT = '''
import rclpy, time
from orientation_interfaces.msg import AxisAngle
rclpy.init()
node = rclpy.create_node("vanishing_publisher")
pub = node.create_publisher(AxisAngle, "/axis_angle", 10)
while pub.get_subscription_count() == 0:
    rclpy.spin_once(node, timeout_sec=0.05)
m = AxisAngle()
m.axis.x = 1.0
m.angle = 0.25
for _ in range(50):
    pub.publish(m)
    time.sleep(0.002)
import os
os._exit(0)
'''


def run_script(code):
    return subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=60, env=os.environ.copy())


def test_publisher_that_disappears(node, harness, watch):
    assert harness.call(Trigger, 'reset').success
    before = len(watch.quaternions)
    out = run_script(PUBLISHER_SCRIPT)
    assert out.returncode == 0, out.stderr
    assert harness.spin_until(lambda: len(watch.quaternions) >= before + 50, 10.0)
    assert node.alive()
    assert harness.call(Trigger, 'reset').success


def test_two_clients_at_once_get_their_own_answers(node, harness):
    """Two clients with calls in flight at the same time; each answer matches its call."""
    a = harness.node.create_client(ConvertAxisAngle, '/orientation_node/convert_axis_angle')
    b = harness.node.create_client(ConvertAxisAngle, '/orientation_node/convert_axis_angle')
    assert a.wait_for_service(timeout_sec=10) and b.wait_for_service(timeout_sec=10)
    checked = 0
    for i in range(100):
        batch = []
        for k in range(3):   # 3 calls in flight per client (the request queue is 10 deep)
            for client, axis in ((a, 'x'), (b, 'z')):
                req = ConvertAxisAngle.Request()
                setattr(req.axis_angle.axis, axis, 1.0)
                req.axis_angle.angle = 0.001 * (3 * i + k + 1)
                batch.append((axis, req.axis_angle.angle, client.call_async(req)))
        assert harness.spin_until(lambda: all(f.done() for _, _, f in batch), 10.0)
        for axis, angle, f in batch:
            o = f.result().orientation
            assert o.axis_angle.angle == pytest.approx(angle, abs=1e-12)
            assert getattr(o.axis_angle.axis, axis) == pytest.approx(1.0)
            checked += 1
    assert checked == 600
    harness.node.destroy_client(a)
    harness.node.destroy_client(b)


def test_concurrent_topic_input_never_corrupts_the_pose(node, harness, watch):
    """Two sender processes at once; rotations about z commute, so the sum must come out."""
    assert harness.call(Trigger, 'reset').success
    harness.spin_for(0.2)
    env = os.environ.copy()
    senders = [subprocess.Popen([sys.executable, PEERS, 'send', '500', '250', kind, angle],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                env=env)
               for kind, angle in (('axis_angle', '0.003'), ('euler_angles', '-0.001'))]
    for proc in senders:
        out, err = proc.communicate(timeout=60)
        assert proc.returncode == 0, err
    expected = 500 * (0.003 - 0.001)
    assert harness.spin_until(lambda: abs(2 * math.atan2(watch.poses[-1].pose.orientation.z,
                                                         watch.poses[-1].pose.orientation.w)
                                          - expected) < 1e-9, 10.0), watch.poses[-1]
    assert harness.call(Trigger, 'reset').success
