"""
Messages <-> plain tuples: the only module that knows the ROS field orders.

geometry_msgs orders a quaternion ``x, y, z, w``; :mod:`orientation_node.rotation`
uses ``(w, x, y, z)``. Every reordering happens here, once, at the boundary:
functions named ``*_from_msg`` read a message into tuples and never change it,
functions named ``*_to_msg`` or ``fill_*`` build or fill a message from tuples,
and ``*_xyzw`` convert plain sequences in message order (parameters, the offline
converter's command line). No arithmetic beyond the reordering lives here.

The message classes are imported on first use, so the offline converter, which
reads and prints x, y, z, w through this module too, needs no ROS installed.

The node's outputs per input (``quaternion``, ``pose``, ``/tf``) are built as their
serialized bytes by ``*_to_cdr`` (rclpy publishes ``bytes`` as they are): little-endian
plain CDR (XCDR1, the encapsulation the ROS 2 middlewares write), each 8-byte value
aligned to 8 counting from after the 4-byte encapsulation header, a string as its
uint32 length with the NUL, its UTF-8 bytes and the NUL. Filling a message and letting
rclpy convert it costs more than the publish itself (docs/benchmarks.md, "CPU per
input").
"""

import functools
import importlib
import struct

from orientation_node import rotation as rot


@functools.lru_cache(maxsize=None)
def _geometry(name):
    """Return the geometry_msgs message class ``name`` (imported on first use)."""
    return getattr(importlib.import_module('geometry_msgs.msg'), name)


__all__ = [
    'quaternion_from_msg', 'quaternion_to_msg',
    'euler_parameters_from_msg',
    'vector3_from_msg', 'vector3_to_msg',
    'pose_from_msg', 'pose_to_msg', 'fill_orientation',
    'quaternion_to_cdr', 'pose_stamped_to_cdr', 'tf_message_to_cdr',
    'imu_from_msg', 'fill_imu',
    'magnetic_field_from_msg', 'fill_magnetic_field', 'transform_from_msg',
    'cloud_layout_from_msg', 'vector3_stamped_to_msg',
]


def quaternion_from_msg(msg):
    """Return ``(w, x, y, z)`` of a geometry_msgs/Quaternion."""
    return (msg.w, msg.x, msg.y, msg.z)


def quaternion_to_msg(q, msg=None):
    """Return (or fill) a geometry_msgs/Quaternion from ``(w, x, y, z)``."""
    if msg is None:
        msg = _geometry('Quaternion')()
    msg.w = float(q[0])
    msg.x = float(q[1])
    msg.y = float(q[2])
    msg.z = float(q[3])
    return msg


def euler_parameters_from_msg(msg):
    """Return ``(e0, e1, e2, e3)`` = ``(w, x, y, z)`` of an EulerParameters message."""
    return (msg.e0, msg.e1, msg.e2, msg.e3)


def vector3_from_msg(msg):
    """Return ``(x, y, z)`` of a Vector3 or Point."""
    return (msg.x, msg.y, msg.z)


def vector3_to_msg(v, msg=None):
    """Return (or fill) a geometry_msgs/Vector3 (or the Point given as msg) from ``(x, y, z)``."""
    if msg is None:
        msg = _geometry('Vector3')()
    msg.x = float(v[0])
    msg.y = float(v[1])
    msg.z = float(v[2])
    return msg


def vector3_stamped_to_msg(header, v):
    """
    Return a geometry_msgs/Vector3Stamped with ``header`` and ``vector`` = ``(x, y, z)``.

    The node's Euler streams put the three angles of a sequence here in sequence
    order: the first in ``x``, the second in ``y``, the third in ``z``.
    """
    msg = _geometry('Vector3Stamped')(header=header)
    vector3_to_msg(v, msg.vector)
    return msg


# ---------------------------------------------------------------- poses, orientation

def pose_from_msg(msg):
    """Return ``((px, py, pz), (w, x, y, z))`` of a geometry_msgs/Pose."""
    p = msg.position
    o = msg.orientation
    return (p.x, p.y, p.z), (o.w, o.x, o.y, o.z)


def pose_to_msg(pose, msg=None):
    """Return (or fill) a geometry_msgs/Pose from ``((px, py, pz), (w, x, y, z))``."""
    if msg is None:
        msg = _geometry('Pose')()
    position, q = pose
    vector3_to_msg(position, msg.position)
    quaternion_to_msg(q, msg.orientation)
    return msg


def transform_from_msg(msg):
    """Return ``((x, y, z), (w, x, y, z))`` of a geometry_msgs/Transform."""
    t = msg.translation
    r = msg.rotation
    return (t.x, t.y, t.z), (r.w, r.x, r.y, r.z)


# ---------------------------------------------------------------- serialized outputs

#: The encapsulation header of little-endian plain CDR.
_CDR_LE = b'\x00\x01\x00\x00'
_QUATERNION = struct.Struct('<4s4d')


def quaternion_to_cdr(q):
    """Return the serialized geometry_msgs/Quaternion of ``(w, x, y, z)``."""
    return _QUATERNION.pack(_CDR_LE, q[1], q[2], q[3], q[0])


def _cdr_string(text, at, align):
    """Return ``(bytes, padded length)`` of string ``text`` at ``at``, padded to ``align``."""
    data = text.encode() + b'\x00'
    return data, len(data) + -(at + len(data)) % align


@functools.lru_cache(maxsize=8)
def _pose_stamped_layout(frame_id):
    name, room = _cdr_string(frame_id, 12, 8)
    return struct.Struct(f'<4siII{room}s7d'), name


def pose_stamped_to_cdr(header, pose):
    """Return the serialized geometry_msgs/PoseStamped of ``header`` and ``pose``."""
    layout, name = _pose_stamped_layout(header.frame_id)
    (px, py, pz), (w, x, y, z) = pose
    stamp = header.stamp
    return layout.pack(_CDR_LE, stamp.sec, stamp.nanosec, len(name), name,
                       px, py, pz, x, y, z, w)


@functools.lru_cache(maxsize=8)
def _tf_message_layout(frame_id, child_frame_id):
    parent, room = _cdr_string(frame_id, 16, 4)
    child, child_room = _cdr_string(child_frame_id, 16 + room + 4, 8)
    return struct.Struct(f'<4sIiII{room}sI{child_room}s7d'), parent, child


def tf_message_to_cdr(header, child_frame_id, pose):
    """
    Return the serialized tf2_msgs/TFMessage of one transform.

    ``header.frame_id`` -> ``child_frame_id``, stamped ``header.stamp``, translation and
    rotation ``pose`` = ``((x, y, z), (w, x, y, z))``.
    """
    layout, parent, child = _tf_message_layout(header.frame_id, child_frame_id)
    (px, py, pz), (w, x, y, z) = pose
    stamp = header.stamp
    return layout.pack(_CDR_LE, 1, stamp.sec, stamp.nanosec, len(parent), parent, len(child),
                       child, px, py, pz, x, y, z, w)


def fill_orientation(msg, q, sequence):
    """
    Fill an orientation_interfaces/Orientation with every representation of ``q``.

    :param msg: the Orientation message to fill
    :param q: rotation ``(w, x, y, z)``, non-zero (the node passes canonical unit ones)
    :param sequence: the Euler sequence of ``msg.euler_angles`` (validated)
    :returns: ``msg``
    """
    r = rot.representations(q, sequence)
    w, x, y, z = r.quaternion
    quaternion_to_msg(r.quaternion, msg.quaternion)
    ep = msg.euler_parameters
    ep.e0 = w
    ep.e1 = x
    ep.e2 = y
    ep.e3 = z
    vector3_to_msg(r.axis, msg.axis_angle.axis)
    msg.axis_angle.angle = r.angle
    vector3_to_msg(r.rotation_vector, msg.rotation_vector)
    r0, r1, r2 = r.matrix
    msg.rotation_matrix = [*r0, *r1, *r2]
    msg.euler_angles.sequence = r.sequence
    msg.euler_angles.angles = r.euler_angles
    msg.gimbal_lock = r.gimbal_lock
    return msg


# ---------------------------------------------------------------- sensor_msgs

def imu_from_msg(msg):
    """
    Return the readings of a sensor_msgs/Imu as plain tuples.

    ``(orientation (w, x, y, z), orientation_covariance, angular_velocity,
    angular_velocity_covariance, linear_acceleration, linear_acceleration_covariance)``,
    each covariance 9 numbers row-major (the order of :class:`.reframe.ImuData`).
    """
    o = msg.orientation
    a = msg.angular_velocity
    la = msg.linear_acceleration
    return ((o.w, o.x, o.y, o.z), tuple(msg.orientation_covariance.tolist()),
            (a.x, a.y, a.z), tuple(msg.angular_velocity_covariance.tolist()),
            (la.x, la.y, la.z), tuple(msg.linear_acceleration_covariance.tolist()))


def fill_imu(msg, data):
    """Fill the readings of a sensor_msgs/Imu from the tuples :func:`imu_from_msg` returns."""
    (q, q_cov, angular, angular_cov, linear, linear_cov) = data
    quaternion_to_msg(q, msg.orientation)
    msg.orientation_covariance = q_cov
    vector3_to_msg(angular, msg.angular_velocity)
    msg.angular_velocity_covariance = angular_cov
    vector3_to_msg(linear, msg.linear_acceleration)
    msg.linear_acceleration_covariance = linear_cov
    return msg


def magnetic_field_from_msg(msg):
    """Return ``((x, y, z) [T], covariance 9 numbers)`` of a sensor_msgs/MagneticField."""
    b = msg.magnetic_field
    return (b.x, b.y, b.z), tuple(msg.magnetic_field_covariance.tolist())


def fill_magnetic_field(msg, field, cov):
    """Fill a sensor_msgs/MagneticField's field [T] and covariance."""
    vector3_to_msg(field, msg.magnetic_field)
    msg.magnetic_field_covariance = cov
    return msg


def cloud_layout_from_msg(msg):
    """
    Return what locates the points of a sensor_msgs/PointCloud2 in its buffer.

    ``(fields, point_step, row_step, width, height, is_bigendian, len(data))``, the
    fields as ``(name, offset, datatype, count)`` tuples (the arguments of
    :func:`orientation_node.rules.cloud.layout`).
    """
    fields = [(f.name, f.offset, f.datatype, f.count) for f in msg.fields]
    return (fields, msg.point_step, msg.row_step, msg.width, msg.height, msg.is_bigendian,
            len(msg.data))
