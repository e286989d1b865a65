"""
A lean client process that times ``~/rotate_points`` or ``~/rotate_cloud`` calls as users see them.

``python call_client.py [--cloud] POINTS CALLS WARMUP SERVICE [SERVICE ...]``: one rclpy
node with one client per service, nothing else in its process (no earlier
measurements, no scipy); it calls each service once with a one-point request (so that
no measured call waits for the discovery of its response's path), builds one request
of POINTS points, then calls the services in turn, WARMUP unmeasured rounds and CALLS
measured ones, each timed from ``call_async`` to the response in hand (so the client's
own serializing and deserializing count, as they do for any caller), and prints one
JSON object: service name -> list of seconds. Just before the first call of POINTS
points it writes the line ``calling`` to stderr.

Without ``--cloud`` the services are of type RotatePoints (POINTS geometry_msgs/Point);
with it of type RotateCloud: a sensor_msgs/PointCloud2 of POINTS points, float32 x, y, z
(point_step 12, one row, :data:`POINT_STEP`), re-framed by a quarter turn about
x + y + z and a translation.
"""

import array
import json
import sys
import time

from geometry_msgs.msg import Point, Quaternion, Vector3
import numpy
from orientation_interfaces.srv import RotateCloud, RotatePoints
import rclpy
from rclpy.executors import SingleThreadedExecutor
from sensor_msgs.msg import PointCloud2, PointField

#: Bytes per point of the clouds sent with ``--cloud``: x, y, z as float32.
POINT_STEP = 12
ROTATION = Quaternion(x=0.5, y=0.5, z=0.5, w=0.5)


def request(count):
    """Return a RotatePoints request of ``count`` points (a quarter turn about x+y+z)."""
    return RotatePoints.Request(rotation=ROTATION,
                                points=[Point(x=float(i), y=1.0, z=-1.0) for i in range(count)])


def cloud(count, seed=26):
    """Return a PointCloud2 of ``count`` points: float32 x, y, z, point_step 12, dense."""
    rng = numpy.random.default_rng(seed)
    points = rng.uniform(-50.0, 50.0, (count, 3)).astype(numpy.float32)
    fields = [PointField(name=name, offset=4 * i, datatype=PointField.FLOAT32, count=1)
              for i, name in enumerate('xyz')]
    msg = PointCloud2(height=1, width=count, fields=fields, is_bigendian=False,
                      point_step=POINT_STEP, row_step=POINT_STEP * count, is_dense=True)
    msg.header.frame_id = 'lidar'
    msg.data = array.array('B', points.tobytes())
    return msg


def cloud_request(count):
    """Return a RotateCloud request of a ``count``-point cloud (the same rotation, moved)."""
    return RotateCloud.Request(rotation=ROTATION, translation=Vector3(x=0.1, y=0.2, z=1.0),
                               frame_id='base_link', cloud=cloud(count))


def call(executor, client, req):
    """Return (seconds, response) of one call."""
    t0 = time.perf_counter()
    future = client.call_async(req)
    while not future.done():
        executor.spin_once(timeout_sec=0.05)
    return time.perf_counter() - t0, future.result()


def answered(res, count, clouds):
    """Return whether ``res`` is a successful answer of ``count`` points."""
    if clouds:
        return res.success and len(res.cloud.data) == POINT_STEP * count
    return res.success and len(res.points) == count


def main(argv):
    clouds = bool(argv) and argv[0] == '--cloud'
    if clouds:
        argv = argv[1:]
    count, calls, warmup, names = int(argv[0]), int(argv[1]), int(argv[2]), argv[3:]
    rclpy.init()
    node = rclpy.create_node('bench_call_client')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    srv_type = RotateCloud if clouds else RotatePoints
    clients = {name: node.create_client(srv_type, name) for name in names}
    for name, client in clients.items():
        if not client.wait_for_service(timeout_sec=30.0):
            raise SystemExit(f'call_client: {name} is not available')
    make = cloud_request if clouds else request
    for name, client in clients.items():
        _, res = call(executor, client, make(1))
        if not answered(res, 1, clouds):
            raise SystemExit(f'call_client: {name} answered {res.message!r}')
    req = make(count)
    times = {name: [] for name in names}
    # for a caller that watches the services meanwhile (node_bench.big_call_stall): the
    # calls start now, this process's discovery and its request are behind it
    print('calling', file=sys.stderr, flush=True)
    for round_ in range(warmup + calls):
        for name, client in clients.items():
            seconds, res = call(executor, client, req)
            if not answered(res, count, clouds):
                raise SystemExit(f'call_client: {name} answered {res.message!r}')
            if round_ >= warmup:
                times[name].append(seconds)
    print(json.dumps(times), flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    main(sys.argv[1:])
