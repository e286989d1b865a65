"""
The peers the sensor streams are measured against, as their own rclpy processes.

``bare``: what the (de)serialization floor costs: an Imu relay ``imu_in`` -> ``imu_out``
and a PointCloud2 relay ``cloud_in`` -> ``cloud_out`` that republish each message as
it came (reliable; the cloud keep last 10, the Imu input keep all like the node's;
``rclpy.spin``: the single-threaded executor).

``tf2``: the same cloud relay doing what tf2_sensor_msgs' Python ``do_transform_cloud``
does (ros2/geometry2, written here from its description, not copied): read the cloud as
a numpy structured array over its buffer, take x, y, z out as an N×3 array
(``structured_to_unstructured``), turn and move them with one ``einsum``, put them back
into a copy of the structured array, and build a new PointCloud2 from its bytes.
"""

import array
import sys

import numpy
from numpy.lib import recfunctions
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Imu, PointCloud2
from std_msgs.msg import Header

#: The lidar mount both the node and the tf2-style relay apply: yaw 90°, 1 m up.
MATRIX = numpy.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
TRANSLATION = numpy.array([0.0, 0.0, 1.0])
_TYPES = {1: 'i1', 2: 'u1', 3: 'i2', 4: 'u2', 5: 'i4', 6: 'u4', 7: 'f4', 8: 'f8'}


def tf2_style_transform(cloud, frame_id='base_link'):
    """Return ``cloud`` re-framed the way tf2_sensor_msgs' do_transform_cloud works."""
    order = '>' if cloud.is_bigendian else '<'
    dtype = numpy.dtype({'names': [f.name for f in cloud.fields],
                         'formats': [order + _TYPES[f.datatype] for f in cloud.fields],
                         'offsets': [f.offset for f in cloud.fields],
                         'itemsize': cloud.point_step})
    points = numpy.ndarray(shape=(cloud.width * cloud.height,), dtype=dtype,
                           buffer=cloud.data)
    xyz = recfunctions.structured_to_unstructured(points[['x', 'y', 'z']])
    moved = numpy.einsum('ij, pj -> pi', MATRIX, xyz) + TRANSLATION
    points = points.copy()
    points[['x', 'y', 'z']] = recfunctions.unstructured_to_structured(moved)
    out = PointCloud2(header=Header(stamp=cloud.header.stamp, frame_id=frame_id),
                      height=cloud.height, width=cloud.width, fields=cloud.fields,
                      is_bigendian=cloud.is_bigendian, point_step=cloud.point_step,
                      row_step=cloud.row_step, is_dense=cloud.is_dense)
    out.data = array.array('B', points.tobytes())
    return out


class SensorRelay(Node):
    """The Imu and PointCloud2 relays of one kind (``bare`` or ``tf2``)."""

    def __init__(self, kind):
        super().__init__(f'{kind}_sensor_relay')
        self.cloud_pub = self.create_publisher(PointCloud2, 'cloud_out', 10)
        self.imu_pub = self.create_publisher(Imu, 'imu_out', 10)
        relay = self.cloud_pub.publish if kind == 'bare' else self.tf2_cloud
        self.cloud_sub = self.create_subscription(PointCloud2, 'cloud_in', relay, 10)
        # the Imu input keeps every message, as the node's stream input does by default
        # (input_history keep_all), so the two are compared losing nothing
        self.imu_sub = self.create_subscription(Imu, 'imu_in', self.imu_pub.publish, QoSProfile(
            depth=10, history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE))

    def tf2_cloud(self, msg):
        self.cloud_pub.publish(tf2_style_transform(msg))


def main():
    rclpy.init()
    node = SensorRelay(sys.argv[1])
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
