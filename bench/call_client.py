"""
A lean client process that times ``~/rotate_points`` calls the way a user's client sees them.

``python call_client.py POINTS CALLS WARMUP SERVICE [SERVICE ...]``: one rclpy node with
one client per service, nothing else in its process (no earlier measurements, no
scipy); it builds one request of POINTS points, then calls the services in turn,
WARMUP unmeasured rounds and CALLS measured ones, each timed from ``call_async`` to
the response in hand (so the client's own serializing and deserializing count, as
they do for any caller), and prints one JSON object: service name -> list of seconds.
Just before the first call it writes the line ``calling`` to stderr.
"""

import json
import sys
import time

from geometry_msgs.msg import Point, Quaternion
from orientation_interfaces.srv import RotatePoints
import rclpy
from rclpy.executors import SingleThreadedExecutor


def request(count):
    """Return a RotatePoints request of ``count`` points (a quarter turn about x+y+z)."""
    return RotatePoints.Request(rotation=Quaternion(x=0.5, y=0.5, z=0.5, w=0.5),
                                points=[Point(x=float(i), y=1.0, z=-1.0) for i in range(count)])


def call(executor, client, req):
    """Return (seconds, response) of one call."""
    t0 = time.perf_counter()
    future = client.call_async(req)
    while not future.done():
        executor.spin_once(timeout_sec=0.05)
    return time.perf_counter() - t0, future.result()


def main(argv):
    count, calls, warmup, names = int(argv[0]), int(argv[1]), int(argv[2]), argv[3:]
    rclpy.init()
    node = rclpy.create_node('bench_call_client')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    clients = {name: node.create_client(RotatePoints, name) for name in names}
    for name, client in clients.items():
        if not client.wait_for_service(timeout_sec=30.0):
            raise SystemExit(f'call_client: {name} is not available')
    req = request(count)
    times = {name: [] for name in names}
    # for a caller that watches the services meanwhile (node_bench.big_call_stall): the
    # calls start now, this process's discovery and its request are behind it
    print('calling', file=sys.stderr, flush=True)
    for round_ in range(warmup + calls):
        for name, client in clients.items():
            seconds, res = call(executor, client, req)
            if not res.success or len(res.points) != count:
                raise SystemExit(f'call_client: {name} answered {res.message!r}')
            if round_ >= warmup:
                times[name].append(seconds)
    print(json.dumps(times), flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    main(sys.argv[1:])
