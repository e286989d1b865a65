"""
Talk to a running node without the ``ros2`` CLI: the pages' ``ros2`` examples, over DDS.

``ros2`` (ros2cli) cannot be installed from PyPI, so this performs the topic and service
examples of README.md's tour and docs/node.md with rclpy against a running node
(``make run`` in another shell, same ROS_DOMAIN_ID) and prints the output in the form
ros2cli uses: ``ros2 service call`` prints ``waiting for service to become
available...`` while discovery is not complete, ``requester: making request:
<repr(request)>``, then ``response:`` and ``<repr(response)>``; ``ros2 topic pub
--once`` prints ``publisher: beginning loop`` and ``publishing #1: <repr(msg)>``;
``ros2 topic echo`` prints each message
as YAML followed by ``---``. Run: ``. ./env.sh && python tools/cli_examples.py``.

Every wait is bounded (``--timeout``, default 10 s): when no node answers, it prints
one line saying so, with the ROS_DOMAIN_ID it looked in, and exits with code 1. Ctrl-C
(or SIGTERM) at any moment, also while rclpy loads, ends it with code 130 and no output.
"""

import argparse
import sys
import time

from orientation_node.ros import stop

# before rclpy loads: from here a Ctrl-C only sets a flag, never a KeyboardInterrupt traceback
stop.install()

from geometry_msgs.msg import Point, Pose, Quaternion, Vector3  # noqa: E402, I100
from orientation_interfaces.msg import AxisAngle, EulerAngles, EulerParameters  # noqa: E402
from orientation_interfaces.srv import (ComposePoses, ConvertAxisAngle,  # noqa: E402
                                        ConvertEulerAngles, ConvertRotationMatrix,
                                        Interpolate, RotatePoints)
from orientation_node.ros import tool_node  # noqa: E402
from orientation_node.ros.startup import StartupError  # noqa: E402
import rclpy  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402


def _yaml(msg):
    return '\n'.join(f'{name}: {getattr(msg, name)}' for name in msg.get_fields_and_field_types())


class NoAnswer(Exception):
    """Nothing answered within the timeout; the argument says what was awaited."""


class Stopped(Exception):
    """Ctrl-C or SIGTERM arrived (:data:`orientation_node.ros.stop.requested`)."""


def no_answer_line(what, timeout):
    """Return the one line printed when the node does not answer."""
    return (f'cli_examples: {what} within {timeout:g} s on {tool_node.where()}: start the node '
            'with `make run` in another shell with the same ROS_DOMAIN_ID')


def main(argv=None):
    """Run every example; return the exit code (0, or 1 when the node did not answer)."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('--timeout', type=float, default=10.0, metavar='SECONDS',
                        help='longest wait for the node and for each answer (default 10)')
    args = parser.parse_args(argv)
    if not args.timeout > 0:
        parser.error(f'--timeout {args.timeout:g} must be more than 0 seconds')
    if stop.requested:
        return 130
    try:
        node = tool_node.start('cli_examples', 'cli_examples')
    except StartupError as error:
        print(f'cli_examples: {error}', file=sys.stderr)
        rclpy.try_shutdown()
        return 1
    if node is None:   # stopped while starting
        rclpy.try_shutdown()
        return 130
    try:
        run(node, args.timeout)
    except NoAnswer as error:
        print(no_answer_line(error, args.timeout), file=sys.stderr)
        return 1
    except Stopped:
        return 130
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


def run(node, timeout):
    """Perform the examples against /orientation_node; raise NoAnswer if it does not answer."""
    def wait(what, predicate):
        deadline = time.monotonic() + timeout
        while not predicate():
            if stop.requested:
                raise Stopped()
            if time.monotonic() > deadline:
                raise NoAnswer(what)
            rclpy.spin_once(node, timeout_sec=0.05)

    # the node first: one bounded wait for any of its services, then every example
    wait('no orientation_node on the graph',
         lambda: '/orientation_node/convert_axis_angle' in dict(
             node.get_service_names_and_types()))
    got = []
    node.create_subscription(Quaternion, '/quaternion', got.append, 10)
    pub = node.create_publisher(AxisAngle, '/axis_angle', 10)
    wait('nothing subscribes to /axis_angle', lambda: pub.get_subscription_count() > 0)
    msg = AxisAngle()
    msg.axis.x = msg.axis.y = msg.axis.z = 1.0
    msg.angle = 2.0943951
    print('$ ros2 topic pub --once /axis_angle ...')
    print(f'publisher: beginning loop\npublishing #1: {msg!r}\n')
    pub.publish(msg)
    wait('nothing arrived on /quaternion', lambda: bool(got))
    print('$ ros2 topic echo /quaternion')
    print(_yaml(got[0]) + '\n---\n')
    for topic, msg in (
            ('/euler_parameters', EulerParameters(e0=0.7071068, e1=0.0, e2=0.0, e3=0.7071068)),
            ('/euler_angles', EulerAngles(sequence='ZYX', angles=[1.5707963, 0.0, 0.0])),
            # the tf tree and follow mode sections: 90° about z
            ('/axis_angle', AxisAngle(axis=Vector3(x=0.0, y=0.0, z=1.0), angle=1.5707963))):
        other = node.create_publisher(type(msg), topic, 10)
        wait(f'nothing subscribes to {topic}', lambda: other.get_subscription_count() > 0)
        n = len(got)
        other.publish(msg)
        wait('nothing arrived on /quaternion', lambda: len(got) > n)
        print(f'$ ros2 topic pub --once {topic} ...')
        print(f'publisher: beginning loop\npublishing #1: {msg!r}\n')
        print('$ ros2 topic echo /quaternion')
        print(_yaml(got[-1]) + '\n---\n')

    def call(srv_type, name, request):
        client = node.create_client(srv_type, name)
        print(f'$ ros2 service call {name} ...')
        # as ros2cli: the line appears when discovery has not found the service yet
        if not client.wait_for_service(timeout_sec=0.0):
            print('waiting for service to become available...')
            wait(f'{name} is not available', client.service_is_ready)
        future = client.call_async(request)
        wait(f'{name} did not answer', future.done)
        print(f'requester: making request: {request!r}\n\nresponse:\n{future.result()!r}\n')

    req = ConvertAxisAngle.Request()
    req.axis_angle.axis.x = req.axis_angle.axis.y = req.axis_angle.axis.z = 1.0
    req.axis_angle.angle = 0.785398163
    call(ConvertAxisAngle, '/orientation_node/convert_axis_angle', req)
    req = RotatePoints.Request(rotation=Quaternion(x=0.5, y=0.5, z=0.5, w=0.5),
                               points=[Point(x=1.0, y=0.0, z=0.0)])
    call(RotatePoints, '/orientation_node/rotate_points', req)
    call(ConvertRotationMatrix, '/orientation_node/convert_rotation_matrix',
         ConvertRotationMatrix.Request(
             rotation_matrix=[0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
             euler_sequence='ZYX'))
    call(ConvertEulerAngles, '/orientation_node/convert_euler_angles',
         ConvertEulerAngles.Request(euler_angles=EulerAngles(sequence='xyz',
                                                             angles=[0.1, -0.4, 2.5]),
                                    euler_sequence='zxz'))
    p1, p2 = Pose(), Pose()
    p1.position.x = 1.0
    p1.orientation = Quaternion(x=0.7071068, y=0.0, z=0.0, w=0.7071068)
    p2.position.y = 1.0
    p2.orientation = Quaternion(x=0.0, y=0.0, z=0.7071068, w=0.7071068)
    call(ComposePoses, '/orientation_node/compose_poses',
         ComposePoses.Request(poses=[p1, p2], frame='moving'))
    call(Interpolate, '/orientation_node/interpolate', Interpolate.Request(
        start=Quaternion(x=0.0, y=0.0, z=0.0, w=1.0),
        end=Quaternion(x=0.0, y=0.0, z=0.7071068, w=0.7071068), fractions=[0.0, 0.5, 1.0]))
    call(Trigger, '/orientation_node/reset', Trigger.Request())


if __name__ == '__main__':
    sys.exit(main())
