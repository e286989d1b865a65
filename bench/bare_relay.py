"""
The bare rclpy relay the node is measured against: AxisAngle in, Quaternion out.

What a user would write with no validation or other outputs: subscribe to
``axis_angle``, publish the half-angle quaternion on ``quaternion`` (same QoS as
the node: reliable, keep last 10), a bare ``std_srvs/Trigger`` service
``~/trigger``, a bare ``~/convert_axis_angle`` of the node's service type that fills
the same response as the node (every representation, by the same library, with no
checks), a bare ``~/rotate_points`` that echoes the points it gets (what
(de)serializing them costs, the floor of any server of that type) and a bare
``~/rotate_cloud`` that echoes the cloud it gets (the same floor for a
sensor_msgs/PointCloud2 of ``orientation_interfaces/srv/RotateCloud``); spun with
``rclpy.spin``, the default executor. ``bare_relay.py keep_all --ros-args ...`` is the
same relay with the node's default input QoS (reliable, keep all: ``input_history``),
as the CPU-per-input section compares them (bench/cpu_bench.py).

``bare_relay.py services --ros-args ...`` starts the start-up floor instead: one node
``orientation_node`` (so its services have the node's names under the namespace it is
started in) with the node's 11 services, of the node's own types, each answering an
empty success, and nothing else of its own (no topics, no parameters, no checks): plain
rclpy, one context. Process start to these services on an already running client's
graph is the floor of any rclpy process that offers them.
"""

import math
import sys

from geometry_msgs.msg import Quaternion
from orientation_interfaces.msg import AxisAngle
from orientation_interfaces.srv import (ComposePoses, ConvertAxisAngle, ConvertEulerAngles,
                                        ConvertEulerParameters, ConvertQuaternion,
                                        ConvertRotationMatrix, ConvertRotationVector,
                                        Interpolate, RotateCloud, RotatePoints)
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile
from std_srvs.srv import Trigger

from orientation_node.ros import conversions as conv

#: The node's services with their types (orientation_node.ros.node), in its order.
SERVICES = (
    ('convert_axis_angle', ConvertAxisAngle),
    ('convert_euler_parameters', ConvertEulerParameters),
    ('convert_quaternion', ConvertQuaternion),
    ('convert_rotation_matrix', ConvertRotationMatrix),
    ('convert_rotation_vector', ConvertRotationVector),
    ('convert_euler_angles', ConvertEulerAngles),
    ('reset', Trigger),
    ('compose_poses', ComposePoses),
    ('rotate_points', RotatePoints),
    ('interpolate', Interpolate),
    ('rotate_cloud', RotateCloud),
)


class BareRelay(Node):
    """Relay and trigger service."""

    def __init__(self, keep_all=False):
        super().__init__('bare_relay')
        self.pub = self.create_publisher(Quaternion, 'quaternion', 10)
        qos = QoSProfile(depth=10, history=HistoryPolicy.KEEP_ALL) if keep_all else 10
        self.sub = self.create_subscription(AxisAngle, 'axis_angle', self.relay, qos)
        self.srv = self.create_service(Trigger, '~/trigger', self.trigger)
        self.convert = self.create_service(ConvertAxisAngle, '~/convert_axis_angle',
                                           self.convert_axis_angle)
        self.echo = self.create_service(RotatePoints, '~/rotate_points', self.echo_points)
        self.cloud = self.create_service(RotateCloud, '~/rotate_cloud', self.echo_cloud)

    def relay(self, msg):
        a = msg.axis
        n = math.hypot(a.x, a.y, a.z)
        s = math.sin(msg.angle / 2) / n
        self.pub.publish(Quaternion(x=a.x * s, y=a.y * s, z=a.z * s, w=math.cos(msg.angle / 2)))

    def convert_axis_angle(self, request, response):
        """Answer the same service type with the same response, unchecked."""
        a = request.axis_angle.axis
        angle = request.axis_angle.angle
        n = math.hypot(a.x, a.y, a.z)
        s = math.sin(angle / 2) / n
        q = (math.cos(angle / 2), a.x * s, a.y * s, a.z * s)
        conv.fill_orientation(response.orientation, q, request.euler_sequence or 'xyz')
        response.success = True
        return response

    def echo_points(self, request, response):
        """Answer the points as they came: the (de)serialization floor."""
        response.points = request.points
        response.success = True
        return response

    def echo_cloud(self, request, response):
        """Answer the cloud as it came: the (de)serialization floor of a PointCloud2."""
        response.cloud = request.cloud
        response.success = True
        return response

    def trigger(self, request, response):
        response.success = True
        return response


class BareServices(Node):
    """The node's 11 services of the same types, each answering an empty success."""

    def __init__(self):
        super().__init__('orientation_node')
        self.services_made = [self.create_service(srv_type, f'~/{name}', self.answer)
                              for name, srv_type in SERVICES]

    def answer(self, request, response):
        response.success = True
        return response


def main():
    rclpy.init()
    mode = sys.argv[1:2]
    node = BareServices() if mode == ['services'] else BareRelay(mode == ['keep_all'])
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
