"""
Helpers shared by the test modules.

The canonical-form checks of the README's rules, the sign-aware comparison of
rotations (q and -q are the same rotation), and builders of the messages the node
tests send. Importing this module loads no ROS: the message builders import their
classes when called, so the math tests use it without rclpy.
"""

import math
from pathlib import Path
import subprocess
import sys

from orientation_node.rotation import IDENTITY_AXIS

PI = math.pi
#: The package directory (orientation_node/), for a Python that has nothing installed.
PKG = Path(__file__).resolve().parents[1]
#: |norm - 1| allowed for a unit output: two units in the last place.
UNIT_SLACK = 4e-16


def _has_negative_zero(values):
    return any(c == 0.0 and math.copysign(1.0, c) < 0.0 for c in values)


def check_quaternion_rules(q):
    """Assert the canonical quaternion rules: unit, w >= 0, the tie at w == 0, no -0.0."""
    assert abs(math.hypot(*q) - 1.0) <= UNIT_SLACK, q
    assert q[0] >= 0.0, q
    if q[0] == 0.0:
        assert next(c for c in q[1:] if c != 0.0) > 0.0, q
    assert not _has_negative_zero(q), q


def check_axis_angle_rules(axis, angle):
    """Assert the axis-angle rules: unit axis, angle in [0, π], the tie at π, identity axis."""
    assert 0.0 <= angle <= PI, angle
    assert abs(math.hypot(*axis) - 1.0) <= UNIT_SLACK, axis
    if angle == PI:
        assert next(c for c in axis if c != 0.0) > 0.0, axis
    if angle == 0.0:
        assert axis == IDENTITY_AXIS, axis
    assert not _has_negative_zero(axis), axis


def same_rotation(a, b, tol=1e-12):
    """Return True if two quaternions (any order of components) agree up to sign."""
    return (all(abs(x - y) <= tol for x, y in zip(a, b))
            or all(abs(x + y) <= tol for x, y in zip(a, b))) and len(a) == len(b)


def xyzw(msg):
    """Return ``(x, y, z, w)`` of a geometry_msgs/Quaternion."""
    return (msg.x, msg.y, msg.z, msg.w)


def quaternion_msg(x, y, z, w):
    """Return a geometry_msgs/Quaternion (floats)."""
    from geometry_msgs.msg import Quaternion
    return Quaternion(x=float(x), y=float(y), z=float(z), w=float(w))


def axis_angle_msg(x, y, z, angle):
    """Return an orientation_interfaces/AxisAngle (floats)."""
    from orientation_interfaces.msg import AxisAngle
    msg = AxisAngle()
    msg.axis.x, msg.axis.y, msg.axis.z = float(x), float(y), float(z)
    msg.angle = float(angle)
    return msg


def run_bare_python(code):
    """
    Run ``code`` in the base interpreter, outside any venv, with only the package source.

    No ROS, no numpy: what a user without ROS has. Returns the CompletedProcess.
    """
    base = getattr(sys, '_base_executable', sys.executable)
    return subprocess.run([base, '-I', '-c', f'import sys; sys.path.insert(0, {str(PKG)!r}); '
                           + code], capture_output=True, text=True, timeout=60,
                          env={'PATH': '/usr/bin:/bin', '_ROS_WHEELS_BOOTSTRAP_COMPLETE': '1'})


# ---------------------------------------------------------------- orientation-echo samples

def stamped(msg, sec=12, nanosec=500_000_000, frame='map'):
    """Give a message with a header this stamp and frame; return it."""
    msg.header.stamp.sec = sec
    msg.header.stamp.nanosec = nanosec
    msg.header.frame_id = frame
    return msg


def transform(child, q, frame='odom'):
    """Return a TransformStamped frame -> child rotated by the Quaternion q."""
    from geometry_msgs.msg import TransformStamped
    t = stamped(TransformStamped(), frame=frame)
    t.child_frame_id = child
    t.transform.rotation = q
    return t


def every_type(q):
    """Return ``{type name: a message carrying q}`` for every type orientation-echo reads."""
    from geometry_msgs.msg import (Pose, PoseStamped, PoseWithCovarianceStamped,
                                   QuaternionStamped)
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import Imu
    from tf2_msgs.msg import TFMessage
    imu = stamped(Imu(), frame='imu_link')
    imu.orientation = q
    odom = stamped(Odometry(), frame='odom')
    odom.child_frame_id = 'base_link'
    odom.pose.pose.orientation = q
    pose = stamped(PoseStamped())
    pose.pose.orientation = q
    pwc = stamped(PoseWithCovarianceStamped())
    pwc.pose.pose.orientation = q
    qs = stamped(QuaternionStamped())
    qs.quaternion = q
    return {
        'sensor_msgs/msg/Imu': imu,
        'nav_msgs/msg/Odometry': odom,
        'geometry_msgs/msg/PoseStamped': pose,
        'geometry_msgs/msg/PoseWithCovarianceStamped': pwc,
        'geometry_msgs/msg/Pose': Pose(orientation=q),
        'geometry_msgs/msg/Quaternion': q,
        'geometry_msgs/msg/QuaternionStamped': qs,
        'geometry_msgs/msg/TransformStamped': transform('base_link', q),
        'tf2_msgs/msg/TFMessage': TFMessage(transforms=[transform('base_link', q)]),
    }


#: what orientation-echo prints before the angles, for every_type's messages
WHERE = {
    'sensor_msgs/msg/Imu': 'stamp 12.500000000  frame imu_link',
    'nav_msgs/msg/Odometry': 'stamp 12.500000000  frame odom -> base_link',
    'geometry_msgs/msg/PoseStamped': 'stamp 12.500000000  frame map',
    'geometry_msgs/msg/PoseWithCovarianceStamped': 'stamp 12.500000000  frame map',
    'geometry_msgs/msg/Pose': 'stamp -  frame -',
    'geometry_msgs/msg/Quaternion': 'stamp -  frame -',
    'geometry_msgs/msg/QuaternionStamped': 'stamp 12.500000000  frame map',
    'geometry_msgs/msg/TransformStamped': 'stamp 12.500000000  frame odom -> base_link',
    'tf2_msgs/msg/TFMessage': 'stamp 12.500000000  frame odom -> base_link',
}
#: the field of every_type's messages that holds the orientation
FIELD = {
    'sensor_msgs/msg/Imu': 'orientation',
    'nav_msgs/msg/Odometry': 'pose.pose.orientation',
    'geometry_msgs/msg/PoseStamped': 'pose.orientation',
    'geometry_msgs/msg/PoseWithCovarianceStamped': 'pose.pose.orientation',
    'geometry_msgs/msg/Pose': 'orientation',
    'geometry_msgs/msg/Quaternion': 'quaternion',
    'geometry_msgs/msg/QuaternionStamped': 'quaternion',
    'geometry_msgs/msg/TransformStamped': 'transform.rotation',
    'tf2_msgs/msg/TFMessage': 'transforms[0].transform.rotation',
}
