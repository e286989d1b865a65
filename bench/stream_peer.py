"""
The lean peers of the CPU and soak sections (bench/cpu_bench.py), each its own process.

``stream_peer.py stream NAMESPACE [--calls SERVICE]``: one node with a publisher on
``NAMESPACE/axis_angle`` (reliable, depth 10, as any client) and a subscription on
``NAMESPACE/quaternion`` (reliable, depth 10 000), and nothing else subscribed; with
``--calls`` also a client of the ``orientation_interfaces/srv/ConvertAxisAngle``
service SERVICE. It prints ``ready`` once ten messages have made the trip (and, with
``--calls``, one call has been answered), so discovery is over before anything is
measured. Then it reads commands from stdin:

- ``send N RATE CALLS``: publish N AxisAngle inputs at RATE/s (a small turn about z,
  paced with sleeps) and call SERVICE CALLS times a second meanwhile; then wait until
  every quaternion and answer is back, or none came for :data:`QUIET_SEC`; print one
  JSON object: ``sent``, ``received``, ``calls``, ``answered``, ``seconds`` (the sending)
  and ``unanswered`` (the numbers of the first 40 calls not answered, from 0).
- ``quit``.

``stream_peer.py storm NAMESPACE SECONDS``: for SECONDS, every :data:`STORM_PERIOD_SEC`
create a subscription to ``NAMESPACE/pose`` and one to ``NAMESPACE/markers`` (both
latched, as RViz subscribes) and destroy the oldest ones beyond :data:`STORM_ALIVE`
each; print how many were made. Both spin rclpy's EventsExecutor (the stream on a
thread of its own while it sends).
"""

import json
import sys
import threading
import time

from geometry_msgs.msg import PoseStamped, Quaternion
from orientation_interfaces.msg import AxisAngle
from orientation_interfaces.srv import ConvertAxisAngle
import rclpy
from rclpy.experimental import EventsExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from visualization_msgs.msg import MarkerArray

#: After the sending: no quaternion or answer came for this long [s], so the rest is lost.
QUIET_SEC = 10.0
#: The storm: one subscription to each of pose and markers made this often [s] ...
STORM_PERIOD_SEC = 0.05
#: ... and this many of each kept alive at once (the oldest destroyed).
STORM_ALIVE = 10
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)


def spin_for(executor, seconds):
    deadline = time.monotonic() + seconds
    while (left := deadline - time.monotonic()) > 0:
        executor.spin_once(timeout_sec=left)


def spin_until(executor, predicate, timeout):
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            return False
        executor.spin_once(timeout_sec=0.01)
    return True


class Stream:
    """The stream peer: inputs out, quaternions and answers back, counted."""

    def __init__(self, namespace, service=None):
        self.node = rclpy.create_node('bench_stream_peer')
        self.executor = EventsExecutor()
        self.executor.add_node(self.node)
        self.pub = self.node.create_publisher(AxisAngle, f'{namespace}/axis_angle', 10)
        self.received = 0
        self.node.create_subscription(Quaternion, f'{namespace}/quaternion', self._got, 10000)
        self.client = None
        self.answered = 0
        if service:
            self.client = self.node.create_client(ConvertAxisAngle, service)
        self.msg = AxisAngle()
        self.msg.axis.z = 1.0
        self.msg.angle = 1e-4
        self.request = ConvertAxisAngle.Request()
        self.request.axis_angle.axis.z = 1.0
        self.request.axis_angle.angle = 0.785398163

    def _got(self, _msg):
        self.received += 1

    def _answer(self, future):
        if future.result() is not None and future.result().success:
            self.answered += 1

    def ready(self, timeout=60.0):
        """Return whether ten inputs (and one call) made the round trip."""
        if not spin_until(self.executor, lambda: self.pub.get_subscription_count() > 0
                          and self.node.count_publishers(self.pub.topic_name.rsplit('/', 1)[0]
                                                         + '/quaternion') > 0, timeout):
            return False
        deadline = time.monotonic() + timeout
        while self.received < 10 and time.monotonic() < deadline:
            self.pub.publish(self.msg)
            spin_for(self.executor, 0.1)
        if self.client is not None:
            if not self.client.wait_for_service(timeout_sec=timeout):
                return False
            self.client.call_async(self.request).add_done_callback(self._answer)
            spin_until(self.executor, lambda: self.answered, timeout)
        ok = self.received >= 10 and (self.client is None or self.answered)
        spin_for(self.executor, 0.5)
        return ok

    def send(self, total, rate, calls):
        """
        Send ``total`` inputs at ``rate``/s with ``calls`` calls/s; return the counts.

        The executor spins on a thread of its own meanwhile, so what comes back is taken
        as it comes whatever the pacing does (a reply left waiting in this process's
        queue of 10 would be lost here, not by the node).
        """
        self.received = self.answered = 0
        call_every = rate / calls if calls and self.client is not None else 0
        made = 0
        futures = []
        spinning = threading.Event()
        spinner = threading.Thread(target=self._spin, args=(spinning,))
        spinner.start()
        try:
            start = time.perf_counter()
            for i in range(total):
                if (delay := start + i / rate - time.perf_counter()) > 0:
                    time.sleep(delay)
                self.pub.publish(self.msg)
                if call_every and i >= made * call_every:
                    futures.append(self.client.call_async(self.request))
                    made += 1
            seconds = time.perf_counter() - start
            seen, seen_at = -1, time.monotonic()
            while self.received < total or sum(f.done() for f in futures) < made:
                done = self.received + sum(f.done() for f in futures)
                if done > seen:
                    seen, seen_at = done, time.monotonic()
                elif time.monotonic() - seen_at > QUIET_SEC:
                    break
                time.sleep(0.05)
        finally:
            spinning.set()
            spinner.join()
        self.answered = sum(f.done() and f.result() is not None and f.result().success
                            for f in futures)
        return {'sent': total, 'received': self.received, 'calls': made,
                'answered': self.answered, 'seconds': seconds,
                'unanswered': [i for i, f in enumerate(futures) if not f.done()][:40]}

    def _spin(self, stop):
        while not stop.is_set():
            self.executor.spin_once(timeout_sec=0.05)


def stream(namespace, service=None):
    rclpy.init()
    peer = Stream(namespace, service)
    if not peer.ready():
        raise SystemExit(f'stream_peer: {namespace}: no round trip within 60 s')
    print('ready', flush=True)
    for line in sys.stdin:
        words = line.split()
        if not words or words[0] == 'quit':
            break
        total, rate, calls = int(words[1]), float(words[2]), float(words[3])
        print(json.dumps(peer.send(total, rate, calls)), flush=True)
    peer.node.destroy_node()
    rclpy.try_shutdown()


def storm(namespace, seconds):
    rclpy.init()
    node = rclpy.create_node('bench_storm')
    executor = EventsExecutor()
    executor.add_node(node)
    alive = []
    made = 0
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        alive.append(node.create_subscription(PoseStamped, f'{namespace}/pose',
                                              lambda _m: None, LATCHED))
        alive.append(node.create_subscription(MarkerArray, f'{namespace}/markers',
                                              lambda _m: None, LATCHED))
        made += 2
        while len(alive) > 2 * STORM_ALIVE:
            node.destroy_subscription(alive.pop(0))
        spin_for(executor, STORM_PERIOD_SEC)
    for sub in alive:
        node.destroy_subscription(sub)
    spin_for(executor, 0.5)
    print(made, flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    if sys.argv[1] == 'storm':
        storm(sys.argv[2], float(sys.argv[3]))
    else:
        calls = sys.argv[3:4] == ['--calls']
        stream(sys.argv[2], sys.argv[4] if calls else None)
