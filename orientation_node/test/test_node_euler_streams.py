"""A re-framed Imu stream over DDS: its Euler angles (source stamp, robot angles), its health."""

import math

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Vector3Stamped
import pytest
from sensor_msgs.msg import Imu
import yaml

from orientation_node import rotation as rot
from ros_harness import node_with_params

TIMEOUT = 20.0
#: an IMU mounted upside down (roll π) on the robot, re-framed into base_link
PARAMS = {'/**': {'ros__parameters': {
    'streams': ['imu0', 'mag0'],
    'imu0': {'type': 'imu', 'input': 'euler_test/imu_raw', 'output': 'euler_test/imu',
             'frame_id': 'base_link',
             'mount': {'representation': 'euler_angles', 'rotation': [math.pi, 0.0, 0.0],
                       'euler_sequence': 'xyz'}},
    'mag0': {'type': 'magnetic_field', 'input': 'euler_test/mag_raw',
             'output': 'euler_test/mag', 'frame_id': 'base_link', 'preset': 'ned_to_enu'},
}}}


@pytest.fixture(scope='module')
def streams_node(harness):
    with node_with_params(harness, yaml.safe_dump(PARAMS), 'euler_streams_') as proc:
        yield proc


def sensor_reading(robot):
    """Return what an upside-down IMU reports on a robot at orientation ``robot`` (w, x, y, z)."""
    # world -> sensor = world -> robot, then robot -> sensor (the mount, roll π)
    return rot.multiply(robot, rot.axis_angle_to_quaternion((1, 0, 0), math.pi))


def test_imu_stream_euler_angles_carry_the_source_stamp(streams_node, harness):
    h = harness
    euler = h.collector(Vector3Stamped, '/euler_test/imu/euler')
    reframed = h.collector(Imu, '/euler_test/imu')
    pub = h.node.create_publisher(Imu, '/euler_test/imu_raw', 10)
    try:
        assert h.spin_until(lambda: pub.get_subscription_count() > 0
                            and h.node.count_publishers('/euler_test/imu/euler') > 0,
                            TIMEOUT)
        topics = dict(h.node.get_topic_names_and_types())
        assert '/euler_test/mag/euler' not in topics     # only Imu streams have an orientation
        for i, (roll, pitch, yaw) in enumerate([(0.0, 0.0, math.pi / 2), (0.1, -0.2, 0.3)]):
            robot = rot.euler_to_quaternion((roll, pitch, yaw), 'xyz')
            msg = Imu()
            msg.header.stamp.sec, msg.header.stamp.nanosec = 1000 + i, 123
            msg.header.frame_id = 'imu_link'
            w, x, y, z = sensor_reading(robot)
            msg.orientation.x, msg.orientation.y, msg.orientation.z, msg.orientation.w = (
                x, y, z, w)
            out = h.publish_until(pub, msg, euler, TIMEOUT)
            assert out is not None, 'no euler angles'
            assert (out.header.stamp.sec, out.header.stamp.nanosec) == (1000 + i, 123)
            assert out.header.frame_id == 'base_link'
            got = (out.vector.x, out.vector.y, out.vector.z)
            assert all(abs(a - b) < 1e-9 for a, b in zip(got, (roll, pitch, yaw))), got
        # an Imu without an orientation estimate gives no angles
        msg.orientation_covariance[0] = -1.0
        msg.header.stamp.sec = 2000
        # the re-framed Imu goes out after its angles would have
        assert h.publish_until(pub, msg, reframed, TIMEOUT) is not None
        h.spin_for(0.2)
        assert all(m.header.stamp.sec != 2000 for m in euler)
    finally:
        h.node.destroy_publisher(pub)


def test_diagnostics_count_the_stream(streams_node, harness):
    h = harness
    statuses = []
    sub = h.node.create_subscription(
        DiagnosticArray, '/diagnostics',
        lambda m: statuses.extend(s for s in m.status if s.name == 'orientation_node'), 10)
    pub = h.node.create_publisher(Imu, '/euler_test/imu_raw', 10)
    try:
        assert h.spin_until(lambda: pub.get_subscription_count() > 0 and statuses, TIMEOUT)
        keys = [kv.key for kv in statuses[-1].values]
        for key in ('in euler_test/imu_raw [Hz]', 'in euler_test/mag_raw [Hz]',
                    'out euler_test/imu [Hz]', 'out euler_test/mag [Hz]',
                    'out euler_test/imu/euler [Hz]'):
            assert key in keys, keys
        before = int(dict((kv.key, kv.value) for kv in statuses[-1].values)['dropped inputs'])
        bad = Imu()
        bad.orientation.x = float('nan')
        pub.publish(bad)

        def counted():
            v = {kv.key: kv.value for kv in statuses[-1].values}
            return int(v['dropped inputs']) == before + 1
        assert h.spin_until(counted, TIMEOUT)
        last = {kv.key: kv.value for kv in statuses[-1].values}['last drop']
        assert last.startswith('euler_test/imu_raw: orientation '), last
        assert any(s.level == DiagnosticStatus.WARN for s in statuses)
    finally:
        h.node.destroy_publisher(pub)
        h.node.destroy_subscription(sub)
