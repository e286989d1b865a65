"""Topics in and out, the composed pose in both modes, reset, and parameters, over DDS."""

import math

from geometry_msgs.msg import Pose, PoseStamped, Quaternion
from orientation_interfaces.msg import AxisAngle, EulerAngles, EulerParameters, Orientation
from orientation_interfaces.srv import ComposePoses
from rcl_interfaces.srv import DescribeParameters
import pytest
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage

from helpers import axis_angle_msg as axis_angle, same_rotation, xyzw
from ros_harness import LATCHED

PI = math.pi
S = math.sqrt(0.5)


def same(a, b, tol=1e-9):
    return same_rotation(a, b, tol)


class Topics:
    """Publishers to and collectors from the node's topics."""

    def __init__(self, harness):
        self.h = harness
        n = harness.node
        self.axis_angle = n.create_publisher(AxisAngle, '/axis_angle', 10)
        self.euler_parameters = n.create_publisher(EulerParameters, '/euler_parameters', 10)
        self.euler_angles = n.create_publisher(EulerAngles, '/euler_angles', 10)
        self.quaternions = harness.collector(Quaternion, '/quaternion')
        self.orientations = harness.collector(Orientation, '/orientation')
        self.poses = harness.collector(PoseStamped, '/pose', LATCHED)

    def connected(self):
        n = self.h.node
        return self.h.spin_until(lambda: (
            self.axis_angle.get_subscription_count() > 0
            and self.euler_parameters.get_subscription_count() > 0
            and self.euler_angles.get_subscription_count() > 0
            and n.count_publishers('/quaternion') > 0
            and n.count_publishers('/orientation') > 0
            and len(self.poses) > 0), 20.0)

    def send(self, publisher, msg, expect=1, timeout=10.0):
        """Publish and wait until ``expect`` new quaternions arrived; return them."""
        start = len(self.quaternions)
        publisher.publish(msg)
        if expect:
            assert self.h.spin_until(lambda: len(self.quaternions) >= start + expect, timeout)
            # not asserted here: the node publishes orientation only once it has matched
            # this subscriber; the tests that read orientations check them themselves
            self.h.spin_until(lambda: len(self.orientations) >= len(self.quaternions), 5.0)
            self.h.spin_for(0.05)
        else:
            self.h.spin_for(0.5)
        return self.quaternions[start:]

    def last_pose(self):
        return self.poses[-1].pose

    def reset(self):
        before = len(self.poses)
        res = self.h.call(Trigger, 'reset')
        assert res.success
        assert self.h.spin_until(lambda: len(self.poses) > before, 5.0)


@pytest.fixture(scope='module')
def topics(node, harness):
    t = Topics(harness)
    assert t.connected()
    return t


def set_params(harness, **values):
    return harness.set_parameters(**values)


def get_param(harness, name):
    from rcl_interfaces.srv import GetParameters
    res = harness.call(GetParameters, 'get_parameters', GetParameters.Request(names=[name]))
    return res.values[0]


@pytest.fixture
def params(harness):
    """Return set(**values): sets parameters, restored after the test, also when it fails."""
    saved = {}

    def set_(**values):
        for name in values:
            if name not in saved:
                saved[name] = harness.get_parameters(name.replace('__', '.'))[0]
        return harness.set_parameters(**values)
    yield set_
    if saved:
        results = harness.set_parameters(**saved)
        assert all(r.successful for r in results), [r.reason for r in results]
        # what the restored initial pose and frame mean for the composed pose
        harness.call(Trigger, 'reset')


def test_euler_parameters_default_is_the_identity():
    ep = EulerParameters()
    assert (ep.e0, ep.e1, ep.e2, ep.e3) == (1.0, 0.0, 0.0, 0.0)


def test_latched_pose_at_start_is_initial_pose(topics):
    p = topics.poses[0]
    assert p.header.frame_id == 'world'
    assert xyzw(p.pose.orientation) == (0.0, 0.0, 0.0, 1.0)
    assert (p.pose.position.x, p.pose.position.y, p.pose.position.z) == (0.0, 0.0, 0.0)


def test_axis_angle_topic_seed_example(topics):
    out = topics.send(topics.axis_angle, axis_angle(1, 1, 1, 2.0943951))
    assert same(xyzw(out[0]), (0.5, 0.5, 0.5, 0.5), 1e-7)
    o = topics.orientations[-1]
    assert same(xyzw(o.quaternion), (0.5, 0.5, 0.5, 0.5), 1e-7)
    assert o.euler_angles.sequence == 'xyz'
    assert same(xyzw(topics.last_pose().orientation), (0.5, 0.5, 0.5, 0.5), 1e-7)
    assert topics.poses[-1].header.stamp.sec > 0
    topics.reset()


def test_a_burst_comes_back_whole_and_in_order(topics, harness):
    # 300 inputs at once queue behind the one the executor takes: the node works through
    # them in their order (node._create_input), losing none and composing each once
    h = harness
    topics.reset()
    burst = h.node.create_publisher(AxisAngle, '/axis_angle', 1000)
    got = h.collector(Quaternion, '/quaternion', 1000)
    assert h.spin_until(lambda: burst.get_subscription_count() > 0, 20.0)
    for _ in range(10):     # an identity until it comes back: the node has matched `got`
        burst.publish(axis_angle(0, 0, 1, 0.0))
        if h.spin_until(lambda: got, 1.0):
            break
    assert got and h.spin_until(lambda: topics.last_pose().orientation.w == 1.0, 5.0)
    h.spin_for(0.2)
    del got[:]
    angles = [i * 1e-3 for i in range(1, 301)]
    for angle in angles:
        burst.publish(axis_angle(0, 0, 1, angle))
    assert h.spin_until(lambda: len(got) >= len(angles), 30.0), len(got)
    h.spin_for(0.2)
    assert len(got) == len(angles)
    for q, angle in zip(got, angles):
        assert same(xyzw(q), (0.0, 0.0, math.sin(angle / 2), math.cos(angle / 2)))
    total = sum(angles)
    assert h.spin_until(lambda: same(xyzw(topics.last_pose().orientation),
                                     (0.0, 0.0, math.sin(total / 2), math.cos(total / 2)),
                                     1e-9), 5.0)
    h.node.destroy_publisher(burst)
    topics.reset()


def test_euler_parameters_and_euler_angles_topics(topics):
    out = topics.send(topics.euler_parameters, EulerParameters(e0=S, e1=0.0, e2=0.0, e3=S))
    assert same(xyzw(out[0]), (0, 0, S, S))
    # non-unit is normalized (and warned about), still published as unit
    out = topics.send(topics.euler_parameters, EulerParameters(e0=0.0, e1=3.0, e2=0.0, e3=0.0))
    assert same(xyzw(out[0]), (1, 0, 0, 0))
    out = topics.send(topics.euler_angles, EulerAngles(sequence='ZYX', angles=[PI / 2, 0.0, 0.0]))
    assert same(xyzw(out[0]), (0, 0, S, S))
    out = topics.send(topics.euler_angles, EulerAngles(sequence='', angles=[PI / 2, 0.0, 0.0]))
    assert same(xyzw(out[0]), (S, 0, 0, S))
    topics.reset()


@pytest.mark.parametrize('publisher,msg', [
    ('axis_angle', axis_angle(0, 0, 0, 1.0)),
    ('axis_angle', axis_angle(math.nan, 0, 0, 1.0)),
    ('axis_angle', axis_angle(1, 0, 0, -math.inf)),
    ('euler_parameters', EulerParameters(e0=0.0)),
    ('euler_parameters', EulerParameters(e0=math.inf)),
    ('euler_angles', EulerAngles(sequence='xxy', angles=[0.0, 0.0, 0.0])),
    ('euler_angles', EulerAngles(sequence='xyz', angles=[0.0, math.nan, 0.0])),
])
def test_bad_topic_input_is_dropped_and_pose_unchanged(topics, node, publisher, msg):
    topics.send(topics.axis_angle, axis_angle(0, 0, 1, 0.3))
    pose_before = topics.last_pose()
    count = len(topics.poses)
    topics.send(getattr(topics, publisher), msg, expect=0)
    assert len(topics.poses) == count
    assert topics.last_pose() == pose_before
    assert node.alive()
    # and the next valid message is answered
    out = topics.send(topics.axis_angle, axis_angle(0, 0, 1, 0.3))
    assert len(out) == 1
    topics.reset()


def test_bad_input_warning_names_the_field(topics, node):
    topics.h.spin_for(1.2)        # past the 1 s throttle of earlier warnings
    text = 'axis_angle.axis (0.0, -0.0, 0.0) is zero'
    assert text not in node.output()
    topics.send(topics.axis_angle, axis_angle(0, -0.0, 0, 1.0), expect=0)
    assert topics.h.spin_until(lambda: text in node.output(), 5.0)
    # Euler parameters are quoted with their own field names, scalar first
    topics.h.spin_for(1.2)
    text = 'euler_parameters (e0=inf, e1=0.0, e2=0.0, e3=0.0) is not finite'
    topics.send(topics.euler_parameters, EulerParameters(e0=math.inf), expect=0)
    assert topics.h.spin_until(lambda: text in node.output(), 5.0)


def test_composed_pose_fixed_and_moving(topics, params):
    qx = axis_angle(1, 0, 0, PI / 2)
    qz = axis_angle(0, 0, 1, PI / 2)
    topics.reset()
    topics.send(topics.axis_angle, qx)
    topics.send(topics.axis_angle, qz)
    assert same(xyzw(topics.last_pose().orientation), (0.5, 0.5, 0.5, 0.5))
    assert [r.successful for r in params(composition='moving')] == [True]
    topics.reset()
    topics.send(topics.axis_angle, qx)
    topics.send(topics.axis_angle, qz)
    assert same(xyzw(topics.last_pose().orientation), (0.5, -0.5, 0.5, 0.5))
    topics.reset()
    assert xyzw(topics.last_pose().orientation) == (0.0, 0.0, 0.0, 1.0)


def test_follow_mode_replace_sets_the_orientation_on_pose_and_tf(topics, params, harness):
    tf = []
    sub = harness.node.create_subscription(TFMessage, '/tf', tf.append, 100)
    try:
        _follow_mode(topics, params, harness, tf)
    finally:
        harness.node.destroy_subscription(sub)


def _follow_mode(topics, params, harness, tf):
    assert [r.successful for r in params(composition='replace')] == [True]
    topics.reset()
    yaw90 = axis_angle(0, 0, 1, PI / 2)
    topics.send(topics.axis_angle, yaw90)
    topics.send(topics.axis_angle, yaw90)
    # the same 90° input twice: 90°, not 180° as fixed or moving would compose it
    assert same(xyzw(topics.last_pose().orientation), (0, 0, S, S))
    stamp = topics.poses[-1].header.stamp
    assert harness.spin_until(lambda: any(
        t.header.stamp == stamp for m in tf for t in m.transforms), 10.0)
    (sent,) = [t for m in tf for t in m.transforms if t.header.stamp == stamp]
    assert same(xyzw(sent.transform.rotation), (0, 0, S, S))
    topics.send(topics.axis_angle, axis_angle(1, 0, 0, PI / 2))
    assert same(xyzw(topics.last_pose().orientation), (S, 0, 0, S))
    # ~/compose_poses composes only: an empty frame is refused while following
    res = harness.call(ComposePoses, 'compose_poses', ComposePoses.Request(poses=[Pose()]))
    assert (res.success, res.message) == (False, (
        "frame is empty and the composition parameter is 'replace' (follow mode), which does "
        "not compose: give frame 'fixed' or 'moving'"))
    res = harness.call(ComposePoses, 'compose_poses',
                       ComposePoses.Request(poses=[Pose()], frame='fixed'))
    assert res.success


def test_initial_pose_and_fixed_rotation_moves_position(topics, params):
    results = params(initial_pose__position=[1.0, 0.0, 0.0],
                     initial_pose__orientation=[0.0, 0.0, 0.0, 2.0], frame_id='map')
    assert all(r.successful for r in results)
    topics.reset()
    p = topics.poses[-1]
    assert p.header.frame_id == 'map'
    assert (p.pose.position.x, p.pose.orientation.w) == (1.0, 1.0)
    topics.send(topics.axis_angle, axis_angle(0, 0, 1, PI / 2))
    pos = topics.last_pose().position
    assert abs(pos.x) < 1e-12 and abs(pos.y - 1.0) < 1e-12   # fixed: about the world z


@pytest.mark.parametrize('name,value,reason', [
    ('composition', 'diagonal',
     "composition 'diagonal' is not one of 'fixed', 'moving', 'replace'"),
    ('euler_sequence', 'xyx1', "euler_sequence 'xyx1' is not one of"),
    ('normalize_tolerance', -1.0, 'Parameter normalize_tolerance out of range'),
    ('initial_pose__orientation', [0.0, 0.0, 0.0, 0.0], 'is zero: not a rotation'),
    ('initial_pose__position', [0.0, 1.0], 'must have 3 elements'),
    ('frame_id', '', 'frame_id must not be empty'),
    ('qos_depth', 20, 'read-only'),
    ('composition', 5, 'composition must be a string, got 5'),   # not 'Wrong parameter type'
])
def test_invalid_parameter_refused_old_value_stays(node, harness, name, value, reason):
    full = name.replace('__', '.')
    before = get_param(harness, full)
    (result,) = set_params(harness, **{name: value})
    assert not result.successful
    assert reason in result.reason
    assert result.reason
    assert get_param(harness, full) == before


def test_valid_euler_sequence_change_takes_effect(topics, params):
    assert params(euler_sequence='ZYX')[0].successful
    topics.send(topics.axis_angle, axis_angle(0, 0, 1, 0.5))
    assert topics.orientations[-1].euler_angles.sequence == 'ZYX'
    assert abs(topics.orientations[-1].euler_angles.angles[0] - 0.5) < 1e-12


def test_strict_refuses_non_unit(topics, harness, params):
    assert params(strict=True)[0].successful
    count = len(topics.quaternions)
    topics.send(topics.euler_parameters, EulerParameters(e0=2.0), expect=0)
    assert len(topics.quaternions) == count
    from orientation_interfaces.srv import ConvertQuaternion
    res = harness.call(ConvertQuaternion, 'convert_quaternion', ConvertQuaternion.Request(
        quaternion=Quaternion(x=0.0, y=0.0, z=0.0, w=1.1)))
    assert not res.success and 'strict is true' in res.message


def test_parameters_are_described(node, harness):
    names = ['frame_id', 'composition', 'euler_sequence', 'initial_pose.position',
             'initial_pose.orientation', 'normalize_tolerance', 'strict', 'qos_depth']
    res = harness.call(DescribeParameters, 'describe_parameters',
                       DescribeParameters.Request(names=names))
    assert [d.name for d in res.descriptors] == names
    for d in res.descriptors:
        assert len(d.description) > 20, d.name
    assert res.descriptors[7].read_only


def test_markers_show_pose_axes_and_input_axis(topics, harness):
    from visualization_msgs.msg import Marker, MarkerArray
    arrays = harness.collector(MarkerArray, '/markers', LATCHED)
    topics.reset()
    # a late subscriber gets the current markers at once: three axes, no input yet
    assert harness.spin_until(lambda: arrays and len(arrays[-1].markers) == 3, 10.0)
    topics.send(topics.axis_angle, axis_angle(0, 0, 2, PI / 2))
    assert harness.spin_until(lambda: len(arrays[-1].markers) == 4, 10.0)
    ms = arrays[-1].markers
    assert [m.id for m in ms] == [0, 1, 2, 3]
    assert all(m.type == Marker.ARROW and m.header.frame_id == 'world' for m in ms)
    colors = [(m.color.r, m.color.g, m.color.b) for m in ms[:3]]
    assert colors == [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    tips = [(m.points[1].x, m.points[1].y, m.points[1].z) for m in ms]
    # after 90° about z: x axis -> +y, y axis -> -x, z stays; input axis is +z
    expected = [(0, 1, 0), (-1, 0, 0), (0, 0, 1), (0, 0, 1)]
    for tip, e in zip(tips, expected):
        assert all(abs(a - b) < 1e-12 for a, b in zip(tip, e)), tips
    assert all((m.points[0].x, m.points[0].y, m.points[0].z) == (0.0, 0.0, 0.0) for m in ms)
    topics.reset()
