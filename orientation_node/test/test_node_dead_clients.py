"""
Clients that die in the middle of a call, and a long-lived client beside them.

A robot's client is not restarted when another process dies: its next call must be
answered within the time of one call at the default limits, wherever the dead client
was in its call (writing its request, being served, being answered). The node runs with
its worker's debug line, which says when a call starts being served.
"""

import subprocess
import sys
import time

from geometry_msgs.msg import Point, Quaternion
from orientation_interfaces.srv import RotatePoints
import pytest

from orientation_node.rules.parameters import MAX_REQUEST_ELEMENTS

# a call timed against one measured at the module's start: run with no other test beside
# it (alone)
pytestmark = pytest.mark.alone


def q(x, y, z, w):
    return Quaternion(x=x, y=y, z=z, w=w)


DYING_CLIENT = '''
import os, sys, rclpy
from geometry_msgs.msg import Point, Quaternion
from orientation_interfaces.srv import RotatePoints
rclpy.init()
node = rclpy.create_node("dying_client")
client = node.create_client(RotatePoints, "/orientation_node/rotate_points")
assert client.wait_for_service(timeout_sec=30)
req = RotatePoints.Request(rotation=Quaternion(w=1.0),
                           points=[Point(x=float(i)) for i in range(int(sys.argv[2]))])
print("built", flush=True)
sys.stdin.readline()
print("calling", flush=True)
client.call_async(req)
print("sent", flush=True)
while True:
    rclpy.spin_once(node, timeout_sec=0.01)
'''
SERVING = 'rotate_points: serving a call'


@pytest.fixture(scope='module')
def debug_node(harness):
    """Start the node with the worker's debug lines (when it starts serving a call)."""
    from ros_harness import NodeProcess
    assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
    proc = NodeProcess('--log-level', 'orientation_node.ros.batch:=debug')
    assert harness.wait_for_graph(30.0), 'node did not come up:\n' + proc.output()
    yield proc
    code = proc.stop()
    assert code == 0, proc.output()


@pytest.fixture(scope='module')
def one_big_call(debug_node, harness):
    """Return how long one call of the default max_request_elements points takes here [s]."""
    points = [Point(x=float(i)) for i in range(MAX_REQUEST_ELEMENTS)]
    request = RotatePoints.Request(rotation=q(0.0, 0.0, 0.0, 1.0), points=points)
    assert harness.call(RotatePoints, 'rotate_points', RotatePoints.Request(
        rotation=q(0.0, 0.0, 0.0, 1.0), points=[Point()])).success
    t0 = time.monotonic()
    assert harness.call(RotatePoints, 'rotate_points', request, timeout=120.0).success
    return time.monotonic() - t0


@pytest.mark.parametrize('phase,delay', [
    ('sending', 0.0), ('sending', 0.003),        # killed while its request is written
    ('served', 0.0), ('served', 0.1),            # killed while it is read and served
    ('served', 0.5), ('served', 0.9),            # ... and while its answer is written
])
def test_a_client_killed_mid_call_holds_up_the_next_one_for_one_call_at_most(
        debug_node, harness, one_big_call, phase, delay):
    """
    A client dies while its request is written, served or answered: the long-lived one waits.

    ... for at most the rest of that one call: the node finishes the dead client's call
    (its answer goes nowhere) and answers the next. The bound is the time one such
    call took from this test's own client, measured at the start of the module; the
    kills after the node began serving come at fractions of it.
    """
    dying = subprocess.Popen([sys.executable, '-c', DYING_CLIENT, phase,
                              str(MAX_REQUEST_ELEMENTS)], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True)
    try:
        assert dying.stdout.readline().strip() == 'built'
        before = debug_node.output().count(SERVING)
        dying.stdin.write('go\n')
        dying.stdin.flush()
        assert dying.stdout.readline().strip() == 'calling'
        if phase == 'sending':
            time.sleep(delay)
        else:
            assert dying.stdout.readline().strip() == 'sent'
            assert harness.spin_until(lambda: debug_node.output().count(SERVING) > before,
                                      60.0), debug_node.output()
            # a fraction of one whole call: the later ones fall in the answer's writing
            time.sleep(delay * one_big_call)
        dying.kill()
        assert dying.wait(30) is not None
    finally:
        if dying.poll() is None:
            dying.kill()
            dying.wait(5)
    t0 = time.monotonic()
    res = harness.call(RotatePoints, 'rotate_points', RotatePoints.Request(
        rotation=q(0.0, 0.0, 0.0, 1.0), points=[Point(x=1.0)]), timeout=60.0)
    waited = time.monotonic() - t0
    assert res.success and res.points[0].x == 1.0
    assert waited < max(one_big_call, 1.0), (waited, one_big_call)
    assert debug_node.alive()
