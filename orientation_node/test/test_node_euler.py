"""Euler angles of the node's inputs over DDS, on euler (the streams: test_node_euler_streams)."""

import math

from geometry_msgs.msg import PoseStamped, Vector3Stamped
from orientation_interfaces.msg import EulerAngles
import pytest

from helpers import axis_angle_msg as axis_angle
from ros_harness import LATCHED

PI = math.pi
TIMEOUT = 20.0


def close(a, b, tol=1e-9):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def vec(msg):
    return (msg.vector.x, msg.vector.y, msg.vector.z)


class Inputs:
    """Publishers to the node's inputs, collectors of euler and pose."""

    def __init__(self, h):
        from orientation_interfaces.msg import AxisAngle
        self.h = h
        self.axis_angle = h.node.create_publisher(AxisAngle, '/axis_angle', 10)
        self.euler_angles = h.node.create_publisher(EulerAngles, '/euler_angles', 10)
        self.euler = h.collector(Vector3Stamped, '/euler')
        self.poses = h.collector(PoseStamped, '/pose', LATCHED)
        assert h.spin_until(lambda: self.axis_angle.get_subscription_count() > 0
                            and self.euler_angles.get_subscription_count() > 0
                            and h.node.count_publishers('/euler') > 0 and self.poses, TIMEOUT)

    def send(self, publisher, msg):
        """Publish an input; return its Euler angles message."""
        before = len(self.euler)
        publisher.publish(msg)
        assert self.h.spin_until(lambda: len(self.euler) > before, TIMEOUT), 'no euler'
        return self.euler[-1]


@pytest.fixture(scope='module')
def inputs(node, harness):
    return Inputs(harness)


def test_each_input_gives_its_euler_angles(inputs, harness):
    out = inputs.send(inputs.axis_angle, axis_angle(0, 0, 1, PI / 2))
    assert close(vec(out), (0.0, 0.0, PI / 2))       # 90° about z: yaw
    assert out.header.frame_id == 'world' and out.header.stamp.sec > 0
    # intrinsic ZYX (yaw, pitch, roll) = extrinsic xyz (roll, pitch, yaw), the README's rule
    out = inputs.send(inputs.euler_angles, EulerAngles(sequence='ZYX', angles=[0.3, 0.2, 0.1]))
    assert close(vec(out), (0.1, 0.2, 0.3))


def test_the_sequence_parameter_orders_the_angles(inputs, harness):
    try:
        assert [r.successful for r in harness.set_parameters(euler_sequence='ZYX')] == [True]
        out = inputs.send(inputs.euler_angles,
                          EulerAngles(sequence='xyz', angles=[0.1, 0.2, 0.3]))
        assert close(vec(out), (0.3, 0.2, 0.1))
    finally:
        assert [r.successful for r in harness.set_parameters(euler_sequence='xyz')] == [True]


def test_publish_euler_false_publishes_none(inputs, harness):
    try:
        assert [r.successful for r in harness.set_parameters(publish_euler=False)] == [True]
        count, poses = len(inputs.euler), len(inputs.poses)
        inputs.axis_angle.publish(axis_angle(1, 0, 0, 0.2))
        # the pose is published after the euler angles would have been
        assert harness.spin_until(lambda: len(inputs.poses) > poses, TIMEOUT)
        harness.spin_for(0.2)
        assert len(inputs.euler) == count
    finally:
        assert [r.successful for r in harness.set_parameters(publish_euler=True)] == [True]
    out = inputs.send(inputs.axis_angle, axis_angle(1, 0, 0, 0.2))
    assert close(vec(out), (0.2, 0.0, 0.0))
