"""
The ROS side of ``orientation-calibrate --live TOPIC``: record an Imu topic for a while.

Imported by :func:`orientation_node.cli.calibrate.main` only for ``--live``, so the bag
mode and ``--help`` never load rclpy. The topic's type comes from the graph, as
orientation-echo finds it, and the subscription's QoS follows the publishers'
(reliable if all are), deep enough for a burst. Samples are kept with their
``header.stamp`` (the sensor's time) and when they came: the bag's rule picks one clock
for all (:func:`orientation_node.rules.calibration.sample_times`). Ctrl-C (SIGINT) or
SIGTERM ends the recording early; the estimate then uses what came.
"""

import os
import sys
import time

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from sensor_msgs.msg import Imu

from orientation_node.ros import endpoints
from orientation_node.ros import startup
from orientation_node.ros import stop
from orientation_node.ros import tool_node
from orientation_node.rules.calibration import CalibrationError as DataError

IMU = 'sensor_msgs/msg/Imu'
#: History depth of the subscription: a burst of this many messages is not lost.
DEPTH = 2000
#: Seconds between two looks at the graph while waiting for a publisher.
GRAPH_POLL_SEC = 0.05


class _Recorder:
    """The subscription callback: keep stamp, angular velocity and acceleration."""

    def __init__(self, limit):
        self.t, self.received, self.gyro, self.accel = [], [], [], []
        self.frame_id = ''
        self.limit = limit

    def __call__(self, msg):
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        w, a = msg.angular_velocity, msg.linear_acceleration
        self.t.append(stamp)
        self.received.append(time.time())   # as rosbag2 records a message's receive time
        self.gyro.append((w.x, w.y, w.z))
        self.accel.append((a.x, a.y, a.z))
        self.frame_id = msg.header.frame_id

    @property
    def full(self):
        return self.limit and len(self.t) >= self.limit


def _publishers(node, topic, wait):
    deadline = time.monotonic() + wait
    while not stop.requested:
        infos = node.get_publishers_info_by_topic(topic)
        if infos:
            return infos
        if time.monotonic() >= deadline:
            raise DataError(f'no publisher of topic {topic} found within {wait:g} s on '
                            f'{tool_node.where()}: does it run with the same ROS_DOMAIN_ID? '
                            'discovery can take longer, try a longer --wait')
        time.sleep(GRAPH_POLL_SEC)
    return []


def record(topic, duration, wait, messages=0, prog='orientation-calibrate', span=''):
    """
    Return ``(topic, stamps, received, gyro, accel, frame_id)`` of ``topic``, recorded.

    ``stamps`` are the messages' ``header.stamp``, ``received`` when each came (both
    [s]); ``span`` says how long, in the line that tells the user recording began.

    Recording starts once a publisher is found (within ``wait`` s) and ends after
    ``duration`` seconds, after ``messages`` messages (0: no limit), or at Ctrl-C.

    :raises CalibrationError: no publisher, a topic of another type, or nothing received
    """
    node = None
    try:
        try:
            # a hidden name (leading underscore), as ros2cli's own nodes have
            node = tool_node.start(prog, f'_orientation_calibrate_{os.getpid()}')
        except startup.StartupError as error:
            raise DataError(str(error)) from None
        if node is None:
            raise DataError(f'stopped (Ctrl-C) before a message came on topic {topic}')
        try:
            topic = endpoints.resolve_topic(node, topic)
        except ValueError as error:
            raise DataError(f'{topic!r} {error}') from None
        infos = _publishers(node, topic, wait)
        types = sorted({i.topic_type for i in infos})
        if types and types != [IMU]:
            raise DataError(f'topic {topic!r} is ' + ', '.join(types) + f', not {IMU}')
        recorder = _Recorder(messages)
        if infos:
            node.create_subscription(Imu, topic, recorder, endpoints.adapted(infos, DEPTH))
            print(f'{prog}: recording {topic} {span}: stand still, then drive '
                  'straight ahead, speeding up (Ctrl-C ends it early)', file=sys.stderr,
                  flush=True)
            executor = SingleThreadedExecutor()
            executor.add_node(node)
            end = time.monotonic() + duration
            while not stop.requested and not recorder.full and time.monotonic() < end:
                executor.spin_once(timeout_sec=0.05)
        if not recorder.t:
            if stop.requested:
                raise DataError(f'stopped (Ctrl-C) before a message came on topic {topic}')
            raise DataError(f'no message came on topic {topic} while recording')
        return (topic, recorder.t, recorder.received, recorder.gyro, recorder.accel,
                recorder.frame_id)
    except ExternalShutdownException:
        raise DataError('the recording was shut down') from None
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
