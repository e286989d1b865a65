"""
Node benchmarks: round trips, throughput, batch and start-up, against the bare relay.

Both the node and the bare relay run as their own processes, started the same way
(``--ros-args -r __ns:=...`` so they can live side by side), and are measured by
the same client in the same run.
"""

import json
import math
import os
import statistics
import subprocess
import sys
import threading
import time

from geometry_msgs.msg import Point, Quaternion
from orientation_interfaces.msg import AxisAngle
from orientation_interfaces.srv import ConvertAxisAngle, RotatePoints
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from std_srvs.srv import Trigger

HERE = os.path.dirname(os.path.abspath(__file__))
PEERS = os.path.join(os.path.dirname(HERE), 'orientation_node', 'test', 'load_peers.py')


#: The opt-in Fast DDS profile for large data (orientation_node/config), as in the tree.
PROFILE = os.path.join(os.path.dirname(HERE), 'orientation_node', 'config',
                       'large_data_fastdds.xml')


def profile_env():
    """Return this process's environment with the large-data profile enabled."""
    return dict(os.environ, FASTRTPS_DEFAULT_PROFILES_FILE=PROFILE)


def start(kind, namespace, extra=(), env=None):
    """
    Start a process in namespace ``namespace``; return it.

    ``kind`` is ``node`` (the installed orientation_node), ``bare`` (bench/bare_relay.py),
    ``keep_all`` (``bare_relay.py keep_all``: its input keeps all, as the node's) or
    ``services`` (``bare_relay.py services``, the start-up floor); ``env`` replaces
    the environment (e.g. :func:`profile_env`).
    """
    if kind == 'node':
        from ament_index_python.packages import get_package_prefix, get_package_share_directory
        exe = os.path.join(get_package_prefix('orientation_node'), 'lib', 'orientation_node',
                           'orientation_node')
        params = os.path.join(get_package_share_directory('orientation_node'), 'config',
                              'orientation_node.yaml')
        args = [exe, '--ros-args', '--params-file', params, '-r', f'__ns:={namespace}',
                *extra]
    else:
        args = [sys.executable, os.path.join(HERE, 'bare_relay.py'),
                *([kind] if kind in ('services', 'keep_all') else []), '--ros-args', '-r',
                f'__ns:={namespace}', *extra]
    return subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=env)


def stop(proc):
    proc.send_signal(2)
    proc.wait(15)


def shm_segments(pid):
    """Return the sizes [B] of the Fast DDS shared-memory segments process ``pid`` maps."""
    paths = set()
    with open(f'/proc/{pid}/maps') as handle:
        for line in handle:
            path = line.split(maxsplit=5)[-1].strip()
            if path.startswith('/dev/shm/fastrtps_') and '_port' not in path \
                    and not path.endswith('_el'):
                paths.add(path)
    sizes = []
    for path in paths:
        try:
            sizes.append(os.stat(path).st_size)
        except OSError:     # gone meanwhile
            pass
    return sorted(sizes)


class Client:
    """The measuring client: one rclpy node, spun by hand in this thread."""

    def __init__(self):
        rclpy.init()
        self.node = Node('bench_client')
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.clients = {}
        self.round_trip_pairs = {}
        self.kept_pairs = {}     # the sensor bench's endpoints, kept for the run

    def spin_until(self, predicate, timeout):
        deadline = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > deadline:
                return False
            self.executor.spin_once(timeout_sec=0.01)
        return True

    def wait_service(self, srv_type, name, timeout=30.0):
        """
        Return this node's one client of ``name``, once the service is there.

        Made once per name: each extra client of a service receives its responses too.
        """
        client = self.clients.get(name)
        if client is None:
            client = self.clients[name] = self.node.create_client(srv_type, name)
        assert client.wait_for_service(timeout_sec=timeout), f'{name}: not there in {timeout:g} s'
        return client

    def wait_on_graph(self, name, timeout=30.0):
        """
        Wait until the service ``name`` is on the graph, without a client of it.

        A client would receive every response of the service, whoever called it (a
        response goes to each client's reader, which drops the ones for others): a
        1 000 000-point response is 24 MB this process would read for nothing.
        """
        assert self.spin_until(lambda: any(
            n == name for n, _ in self.node.get_service_names_and_types()), timeout), name

    def topic_pair(self, namespace, depth=10):
        got = []
        sub = self.node.create_subscription(Quaternion, f'{namespace}/quaternion',
                                            got.append, depth)
        pub = self.node.create_publisher(AxisAngle, f'{namespace}/axis_angle', 10)
        assert self.spin_until(lambda: pub.get_subscription_count() > 0
                               and self.node.count_publishers(f'{namespace}/quaternion') > 0,
                               30.0), f'{namespace}: the node\'s topics did not match in 30 s'
        self.spin_until(lambda: False, 0.5)   # let discovery settle
        return pub, sub, got

    def topic_round_trips(self, namespace, count):
        """
        Time ``count`` round trips (after 20 unmeasured) through ``namespace``.

        One publisher and subscription per namespace, made on the first call and kept,
        so the interleaved rounds do not add and remove endpoints on the measured node.
        """
        pair = self.round_trip_pairs.get(namespace)
        if pair is None:
            pair = self.round_trip_pairs[namespace] = self.topic_pair(namespace)
        pub, _, got = pair
        msg = AxisAngle()
        msg.axis.x = msg.axis.y = msg.axis.z = 1.0
        msg.angle = 2.0943951
        times = []
        for i in range(count + 20):
            n = len(got)
            t0 = time.perf_counter()
            pub.publish(msg)
            assert self.spin_until(lambda: len(got) > n, 5.0), 'lost a message'
            if i >= 20:
                times.append(time.perf_counter() - t0)
        return times

    def service_round_trips(self, srv_type, name, request, count, warmup=20):
        client = self.wait_service(srv_type, name)
        times = []
        for i in range(count + warmup):
            t0 = time.perf_counter()
            future = client.call_async(request)
            assert self.spin_until(future.done, 60.0), name
            if i >= warmup:
                times.append(time.perf_counter() - t0)
        return times, future.result()

    def throughput(self, namespace, rate, seconds):
        """
        Send at ``rate`` msg/s for ``seconds``; return (sent, received).

        Sender and counter are their own lean processes (test/load_peers.py), so
        the measuring side is not what limits the rate: the sender has the default
        depth (10, reliable) like any client, the counter keeps every message.
        """
        total = int(rate * seconds)
        env = dict(os.environ, LOAD_NS=namespace, LOAD_POSE='0')
        counter = subprocess.Popen([sys.executable, PEERS, 'count', str(seconds + 6.0)],
                                   stdout=subprocess.PIPE, text=True, env=env)
        try:
            assert counter.stdout.readline().strip() == 'ready', 'the counter did not start'
            subprocess.run([sys.executable, PEERS, 'send', str(total), str(rate)],
                           capture_output=True, text=True, timeout=120, env=env, check=True)
            received = int(counter.stdout.readline().split()[0])
            counter.wait(30)
        finally:
            if counter.poll() is None:
                counter.kill()
        return total, received

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown()


def summary(times):
    """Return (median, p90) in microseconds."""
    s = sorted(times)
    return statistics.median(s) * 1e6, s[int(0.9 * (len(s) - 1))] * 1e6


def startup_time(runs=12, kinds=('node', 'services')):
    """
    Return {kind: [seconds, ...]}: process start to all 11 services on a running client's graph.

    ``node`` is the installed node, ``services`` ``bench/bare_relay.py services`` (plain
    rclpy, one context, the node's 11 services of the same types and nothing else); both
    start with one participant. The kinds are started in turn, in a seeded order per run,
    each in a namespace of its own, until all of its 11 services (``~/convert_*``,
    ``~/reset``, ``~/compose_poses``, ``~/rotate_points``, ``~/interpolate``,
    ``~/rotate_cloud``) are on the graph of this process's node, which runs all along
    (as a user's client does); then it is stopped, and the next start follows after a
    pause of 0.3-3.3 s (seeded), so the starts do not keep one phase of the
    participants' 3 s announcements. Each list is sorted.
    """
    import random
    from bare_relay import SERVICES
    pauses = random.Random(20)
    times = {kind: [] for kind in kinds}
    probe = Node('startup_probe')
    try:
        for i in range(runs):
            for kind in pauses.sample(list(kinds), len(kinds)):
                ns = f'/startup_{kind}{i}'
                wanted = {f'{ns}/orientation_node/{name}' for name, _ in SERVICES}
                t0 = time.perf_counter()
                proc = start(kind, ns)
                while True:
                    names = {n for n, _ in probe.get_service_names_and_types()}
                    if wanted <= names:
                        break
                    if proc.poll() is not None:
                        raise RuntimeError(f'start-up: the {kind} process in {ns} exited '
                                           f'with {proc.returncode}')
                    if time.perf_counter() - t0 > 30.0:
                        stop(proc)
                        raise RuntimeError(f'start-up: {sorted(wanted - names)} not on the '
                                           f'graph 30 s after the {kind} process started')
                    time.sleep(0.005)
                times[kind].append(time.perf_counter() - t0)
                stop(proc)
                time.sleep(pauses.uniform(0.3, 3.3))
    finally:
        probe.destroy_node()
    return {kind: sorted(seconds) for kind, seconds in times.items()}


def max_rate(client, namespace, rates, seconds):
    """Return (highest zero-loss rate, [(rate, sent, received)])."""
    best = 0
    trace = []
    for rate in rates:
        sent, received = client.throughput(namespace, rate, seconds)
        trace.append((rate, sent, received))
        if received < sent:
            break
        best = rate
    return best, trace


def rotate_points_times(client, namespace, n, count=5):
    req = RotatePoints.Request(rotation=Quaternion(x=0.5, y=0.5, z=0.5, w=0.5),
                               points=[Point(x=float(i), y=1.0, z=-1.0) for i in range(n)])
    times, res = client.service_round_trips(
        RotatePoints, f'{namespace}/orientation_node/rotate_points', req, count, warmup=1)
    assert res.success and len(res.points) == n, f'rotate_points: {res.message!r}'
    return times


def convert_request():
    req = ConvertAxisAngle.Request()
    req.axis_angle.axis.x = req.axis_angle.axis.y = req.axis_angle.axis.z = 1.0
    req.axis_angle.angle = 0.785398163
    return req


def trigger_request():
    return Trigger.Request()


CALLER = os.path.join(HERE, 'call_client.py')


def lean_calls(points, calls, services, warmup=1, clouds=False, env=None):
    """
    Time ``~/rotate_points`` (or, ``clouds``, ``~/rotate_cloud``) calls from a lean process.

    The services are called in turn (interleaved) by bench/call_client.py, started with
    ``env`` (None: this process's); return service name -> list of seconds, each from
    ``call_async`` to the response in hand.
    """
    out = subprocess.run([sys.executable, CALLER, *(['--cloud'] if clouds else []),
                          str(points), str(calls), str(warmup), *services],
                         capture_output=True, text=True, timeout=900, env=env)
    if out.returncode:
        raise RuntimeError(f'call_client failed: {out.stderr.strip()[-500:]}')
    return json.loads(out.stdout)


def rss_kib(pid, field='VmRSS'):
    """Return the resident set size [KiB] of process ``pid`` (``VmHWM``: its peak)."""
    with open(f'/proc/{pid}/status') as handle:
        for line in handle:
            if line.startswith(field + ':'):
                return int(line.split()[1])
    return 0


def reset_peak(pid):
    """Reset the peak resident set size (``VmHWM``) of process ``pid`` to its current one."""
    with open(f'/proc/{pid}/clear_refs', 'w') as handle:
        handle.write('5')


def big_call_stall(client, namespace, pid, points, child_frame, service='rotate_points',
                   input_rate=50.0, env=None):
    """
    Serve one ``points``-point call of ``~/<service>`` and watch the rest of the node.

    ``service`` is ``rotate_points`` or ``rotate_cloud`` (a float32 x, y, z cloud of
    ``points`` points, bench/call_client.py); the call comes from a lean process of its
    own, started with ``env`` (None: this process's). Meanwhile this process receives
    /tf (only ``child_frame``'s transforms, the node's) and sends ``axis_angle`` at
    ``input_rate`` Hz, timing each until its quaternion returns; the node's RSS is
    sampled all along, and its peak (``VmHWM``, reset just before the caller starts)
    read when the call is over. Returns a dict: ``call`` [s], ``tf_gap`` (largest gap
    between two /tf messages while the call ran [s]), ``tf_count``, ``sent``,
    ``received``, ``input_max`` (the slowest input round trip [s]), ``rss_before``,
    ``rss_peak``, ``rss_after`` [KiB], ``seconds`` (the window).
    """
    node = client.node
    tf_times = []

    def on_tf(msg):
        if any(t.child_frame_id == child_frame for t in msg.transforms):
            tf_times.append(time.perf_counter())
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
    from tf2_msgs.msg import TFMessage
    tf_sub = node.create_subscription(TFMessage, '/tf', on_tf, QoSProfile(
        depth=100, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE))
    pub, sub, got = client.topic_pair(namespace, depth=100)
    client.spin_until(lambda: len(tf_times) > 3, 10.0)
    msg = AxisAngle()
    msg.axis.z = 1.0
    msg.angle = 0.001
    name = f'{namespace}/orientation_node/{service}'
    reset_peak(pid)
    rss_before = rss_kib(pid)
    rss_peak = rss_before
    sent_at = []
    caller = subprocess.Popen([sys.executable, CALLER,
                               *(['--cloud'] if service == 'rotate_cloud' else []),
                               str(points), '1', '0', name],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              env=env)
    # The window opens when the caller calls (its line on stderr), not when it starts:
    # while a new process's participant is being discovered, this process's own
    # publish can block for about 330 ms here, which says nothing about the node.
    # A thread reads the caller's stderr line by line (select on the pipe would miss a
    # 'calling' already read into the file object's buffer with an earlier line).
    before = []
    calling = threading.Event()

    def read_stderr():
        for line in caller.stderr:
            if line.strip() == 'calling':
                calling.set()
            else:
                before.append(line.strip())
    reader = threading.Thread(target=read_stderr, daemon=True)
    reader.start()
    client.spin_until(lambda: calling.is_set() or caller.poll() is not None, 120.0)
    if not calling.is_set():
        reader.join(5.0)
        raise RuntimeError('call_client failed: ' + '\n'.join(before)[-500:])
    t0 = time.perf_counter()
    del tf_times[:]
    next_send = t0
    received_at = {}
    while caller.poll() is None:
        now = time.perf_counter()
        if now >= next_send:
            sent_at.append(now)
            pub.publish(msg)
            next_send += 1.0 / input_rate
        client.executor.spin_once(timeout_sec=0.002)
        for index in range(len(received_at), min(len(got), len(sent_at))):
            received_at[index] = time.perf_counter()
        rss_peak = max(rss_peak, rss_kib(pid))
    t1 = time.perf_counter()
    rss_peak = max(rss_peak, rss_kib(pid, 'VmHWM'))
    out = caller.stdout.read()
    caller.wait()
    reader.join(5.0)
    if caller.returncode:
        raise RuntimeError('call_client failed: ' + '\n'.join(before)[-500:])
    call = json.loads(out)[name][0]
    if t1 - t0 < call:
        raise RuntimeError(f'the window ({t1 - t0:.3f} s) did not cover the call ({call:.3f} s)')
    client.spin_until(lambda: len(got) >= len(sent_at), 5.0)
    for index in range(len(received_at), min(len(got), len(sent_at))):
        received_at[index] = time.perf_counter()
    marks = [t0] + [t for t in tf_times if t <= t1] + [t1]
    client.spin_until(lambda: False, 2.0)    # what the node keeps after the call
    rss_after = rss_kib(pid)
    node.destroy_subscription(tf_sub)
    node.destroy_subscription(sub)
    node.destroy_publisher(pub)
    return {'call': call, 'tf_gap': max(b - a for a, b in zip(marks, marks[1:])),
            'tf_count': len(marks) - 2, 'sent': len(sent_at), 'received': len(received_at),
            'input_max': max((received_at[i] - sent_at[i] for i in received_at), default=math.nan),
            'rss_before': rss_before, 'rss_peak': rss_peak, 'rss_after': rss_after,
            'seconds': t1 - t0}
