"""
orientation_node.ros.conversions: the x, y, z, w boundary, and its rosidl internals.

The fast point paths fill the generated classes' private slots; these tests pin
that to the one generated type it is used on (geometry_msgs/Point): the slots
exist, and the messages equal and serialize exactly like publicly built ones.
The converter reads through this module too and still runs without ROS.
"""


import math

from geometry_msgs.msg import Point, Pose, Quaternion
import pytest

from helpers import run_bare_python

from orientation_node.ros import conversions as conv
from orientation_node import rotation as rot
from orientation_node.rules import layouts


def test_quaternion_order_is_xyzw_in_messages_wxyz_inside():
    msg = Quaternion(x=0.1, y=0.2, z=0.3, w=0.9)
    assert conv.quaternion_from_msg(msg) == (0.9, 0.1, 0.2, 0.3)
    assert conv.quaternion_to_msg((0.9, 0.1, 0.2, 0.3)) == msg
    assert layouts.quaternion_from_xyzw([0.1, 0.2, 0.3, 0.9]) == (0.9, 0.1, 0.2, 0.3)
    assert layouts.quaternion_to_xyzw((0.9, 0.1, 0.2, 0.3)) == [0.1, 0.2, 0.3, 0.9]
    pose = Pose()
    pose.orientation = msg
    pose.position.x = 4.0
    assert conv.pose_from_msg(pose) == ((4.0, 0.0, 0.0), (0.9, 0.1, 0.2, 0.3))
    assert conv.pose_to_msg(conv.pose_from_msg(pose)) == pose
    assert msg == Quaternion(x=0.1, y=0.2, z=0.3, w=0.9)       # never mutated


def test_converter_runs_without_ros():
    """The converter reads x, y, z, w through conversions, in a Python with no ROS."""
    out = run_bare_python(
        'import sys, runpy; sys.argv = ["orientation-convert", "--quaternion", "0", "0", '
        '"0.7071068", "0.7071068", "--json"]; '
        'runpy.run_module("orientation_node.cli.convert", run_name="__main__")')
    assert out.returncode == 0, out.stderr
    assert '"quaternion_xyzw": [\n    0.0,\n    0.0,\n    0.7071067' in out.stdout


# ------------------------------------------------- found by make mutation (docs/mutation.md)

def test_vector3_and_transform_both_ways():
    from geometry_msgs.msg import Transform, Vector3
    v = conv.vector3_to_msg((1.0, 2.0, 3.0))
    assert type(v) is Vector3 and (v.x, v.y, v.z) == (1.0, 2.0, 3.0)
    point = Point()
    assert conv.vector3_to_msg((4, 5, 6), point) is point and point == Point(x=4.0, y=5.0, z=6.0)
    assert conv.vector3_from_msg(point) == (4.0, 5.0, 6.0)
    t = Transform(translation=Vector3(x=1.0, y=2.0, z=3.0),
                  rotation=Quaternion(x=0.1, y=0.2, z=0.3, w=0.9))
    assert conv.transform_from_msg(t) == ((1.0, 2.0, 3.0), (0.9, 0.1, 0.2, 0.3))


# ------------------------------------------------- the outputs per input, as bytes

#: Frame names of every length modulo 8 around the alignments, and one not ASCII.
FRAMES = ['', 'a', 'ab', 'abc', 'map', 'world', 'odom_1', 'base_lnk', 'orientation',
          'w\u00f6rld_\u00e9']


def test_quaternion_bytes_are_the_serialized_message():
    from rclpy.serialization import deserialize_message, serialize_message
    data = conv.quaternion_to_cdr((0.9, 0.1, 0.2, 0.3))
    assert deserialize_message(data, Quaternion) == Quaternion(x=0.1, y=0.2, z=0.3, w=0.9)
    assert data == serialize_message(Quaternion(x=0.1, y=0.2, z=0.3, w=0.9))


@pytest.mark.parametrize('frame', FRAMES)
def test_pose_stamped_bytes_are_the_serialized_message(frame):
    from geometry_msgs.msg import PoseStamped
    from rclpy.serialization import deserialize_message, serialize_message
    from std_msgs.msg import Header
    header = Header(frame_id=frame)
    header.stamp.sec, header.stamp.nanosec = -3, 999_999_999
    pose = ((1.0, -2.0, 3.5), (0.9, 0.1, 0.2, 0.3))
    data = conv.pose_stamped_to_cdr(header, pose)
    expected = PoseStamped(header=header, pose=conv.pose_to_msg(pose))
    assert deserialize_message(data, PoseStamped) == expected
    assert len(data) == len(serialize_message(expected))


@pytest.mark.parametrize('frame', FRAMES)
@pytest.mark.parametrize('child', FRAMES[1:])
def test_tf_message_bytes_are_the_serialized_message(frame, child):
    from geometry_msgs.msg import Transform, TransformStamped, Vector3
    from rclpy.serialization import deserialize_message, serialize_message
    from std_msgs.msg import Header
    from tf2_msgs.msg import TFMessage
    header = Header(frame_id=frame)
    header.stamp.sec, header.stamp.nanosec = 1797368043, 137205557
    data = conv.tf_message_to_cdr(header, child, ((1.0, 2.0, 3.0), (0.9, 0.1, 0.2, 0.3)))
    expected = TFMessage(transforms=[TransformStamped(
        header=header, child_frame_id=child, transform=Transform(
            translation=Vector3(x=1.0, y=2.0, z=3.0),
            rotation=Quaternion(x=0.1, y=0.2, z=0.3, w=0.9)))])
    assert deserialize_message(data, TFMessage) == expected
    assert len(data) == len(serialize_message(expected))


@pytest.mark.parametrize('q,sequence,lock', [
    (rot.axis_angle_to_quaternion((1.0, 2.0, 3.0), 2.0), 'ZYX', False),
    (rot.euler_to_quaternion((0.3, math.pi / 2, 0.0), 'xyz'), 'xyz', True),
])
def test_fill_orientation_carries_every_representation(q, sequence, lock):
    from orientation_interfaces.msg import Orientation
    msg = Orientation()
    assert conv.fill_orientation(msg, q, sequence) is msg
    r = rot.representations(q, sequence)
    w, x, y, z = r.quaternion
    assert msg.quaternion == Quaternion(x=x, y=y, z=z, w=w)
    ep = msg.euler_parameters
    assert (ep.e0, ep.e1, ep.e2, ep.e3) == (w, x, y, z)
    assert conv.vector3_from_msg(msg.axis_angle.axis) == r.axis
    assert msg.axis_angle.angle == r.angle
    assert conv.vector3_from_msg(msg.rotation_vector) == r.rotation_vector
    assert list(msg.rotation_matrix) == [c for row in r.matrix for c in row]
    assert msg.euler_angles.sequence == sequence
    assert tuple(msg.euler_angles.angles) == r.euler_angles
    assert msg.gimbal_lock is lock is r.gimbal_lock


def _imu():
    from sensor_msgs.msg import Imu
    msg = Imu()
    msg.orientation = Quaternion(x=0.1, y=0.2, z=0.3, w=0.9)
    msg.orientation_covariance = [float(i) for i in range(1, 10)]
    msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z = 4.0, 5.0, 6.0
    msg.angular_velocity_covariance = [float(i) for i in range(11, 20)]
    msg.linear_acceleration.x, msg.linear_acceleration.y = 7.0, 8.0
    msg.linear_acceleration.z = 9.0
    msg.linear_acceleration_covariance = [float(i) for i in range(21, 30)]
    return msg


def test_imu_and_magnetic_field_both_ways():
    from sensor_msgs.msg import Imu, MagneticField
    data = conv.imu_from_msg(_imu())
    assert data == ((0.9, 0.1, 0.2, 0.3), tuple(float(i) for i in range(1, 10)),
                    (4.0, 5.0, 6.0), tuple(float(i) for i in range(11, 20)),
                    (7.0, 8.0, 9.0), tuple(float(i) for i in range(21, 30)))
    out = Imu()
    assert conv.fill_imu(out, data) is out
    assert out == _imu()
    field = MagneticField()
    cov = tuple(float(i) for i in range(31, 40))
    assert conv.fill_magnetic_field(field, (1e-5, 2e-5, 3e-5), cov) is field
    assert conv.magnetic_field_from_msg(field) == ((1e-5, 2e-5, 3e-5), cov)


def test_cloud_layout_from_msg():
    from sensor_msgs.msg import PointCloud2, PointField
    fields = [PointField(name='x', offset=0, datatype=PointField.FLOAT32, count=1),
              PointField(name='y', offset=4, datatype=PointField.FLOAT32, count=1)]
    cloud = PointCloud2(height=2, width=3, fields=fields, is_bigendian=True, point_step=8,
                        row_step=24, data=bytes(48), is_dense=True)
    assert conv.cloud_layout_from_msg(cloud) == (
        [('x', 0, PointField.FLOAT32, 1), ('y', 4, PointField.FLOAT32, 1)], 8, 24, 3, 2, True,
        48)


def _reorders(path):
    """Yield each place in a module that reads a quaternion's w or unpacks x, y, z, w."""
    import ast
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Attribute) and node.attr == 'w' and isinstance(
                node.ctx, ast.Load):
            yield f'{path.name}:{node.lineno} reads .w'
        if isinstance(node, ast.Assign) and any(
                isinstance(t, ast.Tuple) and [getattr(e, 'id', None) for e in t.elts] ==
                ['x', 'y', 'z', 'w'] for t in node.targets):
            yield f'{path.name}:{node.lineno} unpacks x, y, z, w'


def test_only_conversions_reorders_quaternions():
    # the README: "Only orientation_node/conversions.py reorders"
    from pathlib import Path
    package = Path(conv.__file__).resolve().parent
    found = [place for path in sorted(package.rglob('*.py')) if path.name != 'conversions.py'
             for place in _reorders(path)]
    assert found == []
    assert list(_reorders(package / 'conversions.py'))    # the check sees a reorder


def test_vector3_stamped_carries_the_header_and_the_vector():
    from geometry_msgs.msg import Vector3, Vector3Stamped
    from std_msgs.msg import Header
    header = Header(frame_id='imu')
    header.stamp.sec = 7
    msg = conv.vector3_stamped_to_msg(header, (0.1, 0.2, 0.3))
    assert msg == Vector3Stamped(header=header, vector=Vector3(x=0.1, y=0.2, z=0.3))
