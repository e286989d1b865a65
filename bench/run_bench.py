"""
`make bench`: the product against its peers, measured side by side in one run.

Prints the tables, one ``met`` / ``MISSED`` line per stated target (bench/targets.py)
and the number met, and writes the report to bench/results/benchmarks.md (not
tracked). Only ``--write-docs`` (``make bench-docs``) rewrites the tracked
docs/benchmarks.md and the README headline between its ``<!-- bench -->`` markers.
``--only node,startup`` runs some sections (never with ``--write-docs``). Ratios
matter, not absolute times: the machine is shared and noisy, so every comparison is
made in this one run.
"""

import datetime
import gc
import math
import os
import platform
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(REPO, 'orientation_node'))

import cpu_bench  # noqa: E402
import math_bench  # noqa: E402
import node_bench  # noqa: E402
from orientation_node.rules.parameters import MAX_REQUEST_ELEMENTS  # noqa: E402
import sensor_bench  # noqa: E402
import report  # noqa: E402
from call_client import POINT_STEP  # noqa: E402
from targets import Targets  # noqa: E402

QUICK = os.environ.get('BENCH_QUICK') == '1'
#: Interleaved rounds of the round-trip measurements (each path gets n / ROUNDS per round).
ROUNDS = 16
#: Interleaved rounds of the Imu stream (node, bare relay, node, ...), each seconds / IMU_ROUNDS.
IMU_ROUNDS = 4
#: Points of the batch rows of ``~/rotate_points`` against the bare echo.
BATCH_SIZES = (10_000, 100_000)
#: Points of the large requests: ``~/rotate_cloud`` and ``~/rotate_points`` with the limit
#: raised (issue 26's targets are at 1 000 000).
BIG = 100_000 if QUICK else 1_000_000
#: ``~/rotate_points`` sizes whose /tf gap and round trip choose the default limit.
SWEEP = (50_000, 100_000) if QUICK else (50_000, 100_000, 200_000, 400_000, 1_000_000)
#: The node's ``tf_rate`` (its default), which the /tf gap targets are relative to.
TF_RATE = 20.0
#: Every library op within this factor of its floor (issue 31).
MATH_FLOOR = 1.3


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open('/proc/cpuinfo') as handle:
            for line in handle:
                if line.startswith('model name'):
                    cpu = line.split(':', 1)[1].strip()
                    break
    except OSError:
        pass
    return f'{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, ' \
           f'{platform.system()} {platform.release()}'


def fmt_us(pair):
    return f'{pair[0]:.0f} / {pair[1]:.0f}'


def load():
    """Return the 1, 5 and 15 minute load averages as text."""
    return ' / '.join(f'{v:.2f}' for v in os.getloadavg())


def bench_math(sections, targets):
    """Library calls against the floor and the peers, and the tf_transformations calls."""
    print('math ...', flush=True)
    start = load()
    results = math_bench.run(rounds=5 if QUICK else 61)
    table = math_bench.table(results)
    ratios = {name: r['ours/floor'] for name, r in results.items()}
    worst = max(ratios.values())
    over = ', '.join(f'{name} {ratio:.3f}' for name, ratio in
                     sorted(ratios.items(), key=lambda item: -item[1]) if ratio > MATH_FLOOR)
    t3d = min(r['transforms3d'] / r['ours'] for r in results.values() if 'transforms3d' in r)
    sections.append(
        '### Math, per call\n\nFloor: each op\'s own formula written out by hand for tuples '
        'of floats, with no checks (bench/floor.py: the same floats as the library\'s on '
        'ordinary inputs; no argument checks, no rescaling, no branches for singular inputs), '
        'so ours / floor is what the library\'s checks and generality cost per call. Each '
        'call is timed as a user writes it, in this thread\'s CPU time, in '
        f'{5 if QUICK else 61} interleaved rounds; [ns] is the best round, ours / floor the '
        'median of the rounds\' side-by-side ratios. Ratios above 1 in the peer columns '
        f'mean the peer is slower. Load average at the start {start}, at the end {load()}.'
        '\n\n' + table +
        f'\n\nWorst ours/floor: {worst:.2f} (target <= {MATH_FLOOR}; above it: '
        f'{over or "none"}). Smallest transforms3d/ours: {t3d:.1f}x (target > 1).')
    targets.check('math_floor', 'the slowest library op against its formula written out by '
                  'hand without checks', worst, '<=', MATH_FLOOR, unit='x')
    targets.check('math_transforms3d', 'the smallest transforms3d / library time ratio', t3d,
                  '>', 1.0, unit='x')
    print('tf_transformations-style calls ...', flush=True)
    sections.append(
        '### tf_transformations-style calls\n\n`orientation_node.transformations` '
        '(x, y, z, w in, numpy arrays out) against what tf_transformations runs for the '
        'same call: transforms3d plus the reordering to x, y, z, w.\n\n'
        + math_bench.tf_table(math_bench.run_tf(rounds=5 if QUICK else 21)))


def batch_limit():
    """
    Return the node arguments that let the batch rows' 100 000 points through.

    Empty at a default ``max_request_elements`` of 100 000 or more (the rows measure the
    node as it starts by default); else the limit raised to 100 000 (the table says so).
    """
    if MAX_REQUEST_ELEMENTS >= BATCH_SIZES[-1]:
        return ()
    return ('-p', f'max_request_elements:={BATCH_SIZES[-1]}')


def bench_node(sections, targets, client):
    """Round trips, throughput and batch calls of the node against the bare relay."""
    print('node ...', flush=True)
    node = node_bench.start('node', '/bench_node', batch_limit())
    events = node_bench.start('node', '/bench_events', ('-p', 'executor:=events'))
    bare = node_bench.start('bare', '/bench_bare')
    try:
        client.wait_service(node_bench.ConvertAxisAngle,
                            '/bench_node/orientation_node/convert_axis_angle')
        client.wait_service(node_bench.ConvertAxisAngle,
                            '/bench_events/orientation_node/convert_axis_angle')
        client.wait_service(node_bench.Trigger, '/bench_bare/bare_relay/trigger')
        n = 300 if QUICK else 2000
        lat = {}
        for _ in range(ROUNDS):    # interleave to share the machine's mood
            for key, fn in (
                    ('node topic', lambda: client.topic_round_trips('/bench_node', n // ROUNDS)),
                    ('events topic', lambda: client.topic_round_trips(
                        '/bench_events', n // ROUNDS)),
                    ('bare topic', lambda: client.topic_round_trips('/bench_bare', n // ROUNDS)),
                    ('node service', lambda: client.service_round_trips(
                        node_bench.ConvertAxisAngle,
                        '/bench_node/orientation_node/convert_axis_angle',
                        node_bench.convert_request(), n // ROUNDS)[0]),
                    ('events service', lambda: client.service_round_trips(
                        node_bench.ConvertAxisAngle,
                        '/bench_events/orientation_node/convert_axis_angle',
                        node_bench.convert_request(), n // ROUNDS)[0]),
                    ('bare service', lambda: client.service_round_trips(
                        node_bench.Trigger, '/bench_bare/bare_relay/trigger',
                        node_bench.trigger_request(), n // ROUNDS)[0]),
                    ('bare convert', lambda: client.service_round_trips(
                        node_bench.ConvertAxisAngle,
                        '/bench_bare/bare_relay/convert_axis_angle',
                        node_bench.convert_request(), n // ROUNDS)[0])):
                lat.setdefault(key, []).extend(fn())
        s = {k: node_bench.summary(v) for k, v in lat.items()}
        sections.append(
            '### Node round trips\n\nMedian / p90 [µs], the same client, '
            f'{n // ROUNDS * ROUNDS} round trips each, in {ROUNDS} interleaved rounds.\n\n'
            '| path | node | bare rclpy | node / bare (median) |\n|---|---:|---:|---:|\n'
            f'| publish `axis_angle` → receive `quaternion` | {fmt_us(s["node topic"])} | '
            f'{fmt_us(s["bare topic"])} | {s["node topic"][0] / s["bare topic"][0]:.2f} |\n'
            f'| call `~/convert_axis_angle` vs bare `Trigger` | {fmt_us(s["node service"])} | '
            f'{fmt_us(s["bare service"])} | '
            f'{s["node service"][0] / s["bare service"][0]:.2f} |\n'
            f'| call `~/convert_axis_angle` vs a bare one of the same type and response | '
            f'{fmt_us(s["node service"])} | {fmt_us(s["bare convert"])} | '
            f'{s["node service"][0] / s["bare convert"][0]:.2f} |\n'
            f'| the same topic path, node on `executor:=events` | '
            f'{fmt_us(s["events topic"])} | {fmt_us(s["bare topic"])} | '
            f'{s["events topic"][0] / s["bare topic"][0]:.2f} |\n'
            f'| the same service call, node on `executor:=events` | '
            f'{fmt_us(s["events service"])} | {fmt_us(s["bare convert"])} | '
            f'{s["events service"][0] / s["bare convert"][0]:.2f} |\n\n'
            'Targets: topic node / bare <= 1.10, service node / bare of the same type '
            '<= 1.05. The node runs on its default executor '
            '(`single_threaded`, rclpy\'s SingleThreadedExecutor) unless the row says '
            '`events` (the experimental EventsExecutor); the bare relay on `rclpy.spin`, '
            'the same single-threaded executor.')
        targets.check('topic', 'a node topic round trip (default executor) against a bare '
                      'rclpy relay\'s', s['node topic'][0] / s['bare topic'][0], '<=', 1.10,
                      unit='x')
        targets.check('service', 'a `~/convert_axis_angle` call against a bare server of the '
                      'same type', s['node service'][0] / s['bare convert'][0], '<=', 1.05,
                      unit='x')
        print('throughput ...', flush=True)
        rates = [1000, 2000, 3000, 4000, 6000, 8000, 12000]
        seconds = 1.0 if QUICK else 2.0
        best_node, trace_node = node_bench.max_rate(client, '/bench_node', rates, seconds)
        best_bare, trace_bare = node_bench.max_rate(client, '/bench_bare', rates, seconds)

        def trace(t):
            return ', '.join(f'{r}: {rcv}/{snt}' for r, snt, rcv in t)
        sections.append(
            '### Node throughput\n\nHighest rate [msg/s] of the tried ones '
            f'({", ".join(map(str, rates))}) at which every message sent for {seconds:g} s '
            'came back on `quaternion`; sender (reliable, depth 10) and counter are lean '
            'processes of their own. The node keeps every input (`input_history` '
            'keep_all); the bare relay has depth 10 keep-last.\n\n'
            '| | node | bare rclpy |\n|---|---:|---:|\n'
            f'| zero-loss rate | {best_node} | {best_bare} |\n\n'
            f'Received/sent per rate — node: {trace(trace_node)}; bare: {trace(trace_bare)}.'
            '\n\nTarget: at least 3000 msg/s.')
        targets.check('throughput', 'the node\'s zero-loss input rate', best_node or 0, '>=',
                      3000, unit='msg/s')
        print('a burst, quiet and beside two busy loops ...', flush=True)
        burst = {}
        for busy in (False, True):
            loops = [subprocess.Popen([sys.executable, '-c', 'while True: pass'])
                     for _ in range(2 if busy else 0)]
            try:
                load = os.getloadavg()[0]
                for name, ns in (('node', '/bench_node'), ('bare', '/bench_bare')):
                    burst[busy, name] = client.throughput(ns, 1000, 5.0 if QUICK else 10.0)
                burst[busy, 'load'] = max(load, os.getloadavg()[0])
            finally:
                for loop in loops:
                    loop.kill()
                    loop.wait(5)
        rows = ''.join(
            f'| {"two busy loops" if busy else "quiet"} (load up to {burst[busy, "load"]:.1f}) '
            f'| {burst[busy, "node"][1]} of {burst[busy, "node"][0]} '
            f'| {burst[busy, "bare"][1]} of {burst[busy, "bare"][0]} |\n'
            for busy in (False, True))
        sections.append(
            '### A burst at 1 000 msg/s, quiet and on a busy machine\n\n'
            'The same sender and counter, 1 000 msg/s for '
            f'{5 if QUICK else 10} s, first on the machine as it is, then with two '
            '`python3 -c "while True: pass"` loops beside them (what a robot computer with '
            'drivers and planners gives the node): messages back on `quaternion`. The node '
            'keeps every input (`input_history` keep_all), the bare relay the last 10.\n\n'
            '| machine | node | bare rclpy |\n|---|---:|---:|\n' + rows)
        bench_batch(sections, targets, client)
    finally:
        node_bench.stop(node)
        node_bench.stop(events)
        node_bench.stop(bare)


def spaced(n):
    """Return ``n`` with its thousands apart, as the docs write them: 100 000."""
    return f'{n:,}'.replace(',', ' ')


def p90(values):
    """Return the 90th percentile (nearest rank below) of ``values``."""
    s = sorted(values)
    return s[int(0.9 * (len(s) - 1))]


def bench_batch(sections, targets, client):
    """
    ``~/rotate_points`` as a client sees it, against a bare echo server of the same type.

    A lean client process of its own calls the node and the bare relay's echo in turn
    (bench/call_client.py); the same 10 000-point call is also timed from this process,
    as the bench did before, to show what that measured instead.
    """
    print('batch ...', flush=True)
    node_srv = '/bench_node/orientation_node/rotate_points'
    bare_srv = '/bench_bare/bare_relay/rotate_points'
    rows = []
    for count, calls in zip(BATCH_SIZES, (6, 2) if QUICK else (20, 12)):
        times = node_bench.lean_calls(count, calls, [node_srv, bare_srv])
        ours, bare = times[node_srv], times[bare_srv]
        ratio = statistics.median(ours) / statistics.median(bare)
        rows.append(f'| {spaced(count)} | {statistics.median(ours) * 1e3:.1f} / '
                    f'{p90(ours) * 1e3:.1f} | '
                    f'{statistics.median(bare) * 1e3:.1f} / {p90(bare) * 1e3:.1f} | '
                    f'{ratio:.2f} |')
        targets.check(f'batch_{count // 1000}k', f'`~/rotate_points` with {spaced(count)} '
                      'points against a bare echo server of the same type (median, as a '
                      'client sees it)', ratio, '<=', 1.10, unit='x')
    print('batch: clouds ...', flush=True)
    cloud_node = '/bench_node/orientation_node/rotate_cloud'
    cloud_bare = '/bench_bare/bare_relay/rotate_cloud'
    clouds = node_bench.lean_calls(BIG, 3 if QUICK else 10, [cloud_node, cloud_bare],
                                   clouds=True)
    ours, bare = clouds[cloud_node], clouds[cloud_bare]
    cloud_ratio = statistics.median(ours) / statistics.median(bare)
    targets.check('cloud_rt', f'`~/rotate_cloud` with {spaced(BIG)} points (float32 x, y, '
                  'z) against a bare echo server of the same type (median, as a client '
                  'sees it)', cloud_ratio, '<=', 1.5, unit='x')
    inside = node_bench.rotate_points_times(client, '/bench_node', 10_000, count=5)
    gc.freeze()     # the same with this process's heap out of the collector's scans
    try:
        frozen = node_bench.rotate_points_times(client, '/bench_node', 10_000, count=5)
    finally:
        gc.unfreeze()
    sections.append(
        '### Batch rotation\n\n`~/rotate_points` end to end as a client sees it: a lean '
        'client process (bench/call_client.py) calls the node and a bare server of the same '
        'type that echoes the points (bench/bare_relay.py: the (de)serialization floor) in '
        'turn, each call timed from `call_async` to the response in hand. Median / p90 '
        '[ms].\n\n'
        '| points | node | bare echo | node / bare (median) |\n|---:|---:|---:|---:|\n'
        + '\n'.join(rows) +
        '\n\nThe same 10 000-point call timed from the bench\'s own process (after the '
        'sections before it, as `make bench` measured it up to now): median '
        f'{statistics.median(inside) * 1e3:.1f} ms, best {min(inside) * 1e3:.1f} ms; with '
        'this process\'s heap frozen (`gc.freeze()`, so the collections that the response\'s '
        '10 000 new Point objects trigger do not scan it) median '
        f'{statistics.median(frozen) * 1e3:.1f} ms. Why they differ: "Where the time goes" '
        'below.\n\n'
        'Target: the node within 1.10x of the bare echo at 10 000 and 100 000 points.'
        + ('' if not batch_limit() else
           f' The node of these rows runs with `max_request_elements:={BATCH_SIZES[-1]}` '
           f'(its default, {spaced(MAX_REQUEST_ELEMENTS)}, would refuse the larger row).')
        + '\n\n`~/rotate_cloud` the same way: the lean client sends a '
        f'{spaced(BIG)}-point sensor_msgs/PointCloud2 (float32 x, y, z, point_step '
        f'{POINT_STEP}, {BIG * POINT_STEP / 1e6:.0f} MB) to the node, which re-frames it '
        '(a rotation and a translation), and to a bare server of type RotateCloud that '
        'echoes the cloud (bench/bare_relay.py), in turn, '
        f'{len(ours)} calls each after one unmeasured. Median / p90 [ms].\n\n'
        '| points | node | bare echo | node / bare (median) |\n|---:|---:|---:|---:|\n'
        f'| {spaced(BIG)} | {statistics.median(ours) * 1e3:.1f} / {p90(ours) * 1e3:.1f} | '
        f'{statistics.median(bare) * 1e3:.1f} / {p90(bare) * 1e3:.1f} | '
        f'{cloud_ratio:.2f} |\n\nTarget: the node within 1.5x of the bare echo.')


def stall_row(what, r):
    """Return one table row of a :func:`node_bench.big_call_stall` result ``r``."""
    return (f'| {what} | {r["call"]:.2f} | {r["tf_gap"] * 1e3:.0f} ({r["tf_count"]} in '
            f'{r["seconds"]:.1f} s) | {r["sent"]} / {r["received"]} | '
            f'{r["input_max"] * 1e3:.0f} | {r["rss_before"] / 1024:.0f} / '
            f'{r["rss_peak"] / 1024:.0f} / {r["rss_after"] / 1024:.0f} |')


STALL_HEAD = ('| call | client to result [s] | largest /tf gap [ms] (received in the window) '
              '| inputs sent / answered | slowest input [ms] | node RSS before / peak / 2 s '
              'after [MB] |\n|---|---:|---:|---:|---:|---:|')


def bench_stall(sections, targets, client):
    """
    Large requests: /tf and the inputs while one is served, memory, the profile, the limit.

    Three nodes side by side, each with a child frame of its own: ``default`` (as it
    starts by default), ``profile`` (the same with the large-data Fast DDS profile, its
    callers too) and ``raised`` (``max_request_elements`` raised to :data:`BIG`, for the
    ``~/rotate_points`` sizes beyond the default limit).
    """
    print('large requests ...', flush=True)
    raised = max(BIG, max(SWEEP))
    procs = {
        'default': node_bench.start('node', '/bench_stall',
                                    ('-p', 'child_frame_id:=bench_stall')),
        'profile': node_bench.start('node', '/bench_shm', ('-p', 'child_frame_id:=bench_shm'),
                                    env=node_bench.profile_env()),
        'raised': node_bench.start('node', '/bench_raised', (
            '-p', 'child_frame_id:=bench_raised', '-p', f'max_request_elements:={raised}')),
        'bare': node_bench.start('bare', '/bench_stall_bare'),
    }
    ns = {'default': '/bench_stall', 'profile': '/bench_shm', 'raised': '/bench_raised'}
    env = {'default': None, 'profile': node_bench.profile_env(), 'raised': None}
    try:
        bare_srv = '/bench_stall_bare/bare_relay/rotate_cloud'
        client.wait_on_graph(bare_srv)
        for key in ns:
            client.wait_on_graph(f'{ns[key]}/orientation_node/rotate_cloud')
            client.wait_on_graph(f'{ns[key]}/orientation_node/rotate_points')
        # the profile is loaded: the node writes into a segment of its size (32 MiB), not
        # into Fast DDS's default one (512 KiB); checked before any other process has it
        segments = node_bench.shm_segments(procs['profile'].pid)
        if not segments or segments[-1] < 32 * 2 ** 20:
            raise RuntimeError(f'the node started with {node_bench.PROFILE} maps no 32 MiB '
                               f'shared-memory segment (segments: {segments}): not loaded')

        def stall(key, points, service):
            return node_bench.big_call_stall(client, ns[key], procs[key].pid, points,
                                             ns[key][1:], service, env=env[key])
        rounds = 1 if QUICK else 2
        cloud = {'default': [], 'profile': []}
        points_default = []
        trips = {'default': [], 'profile': []}
        cloud_srv = {key: f'{ns[key]}/orientation_node/rotate_cloud' for key in ns}
        for _ in range(rounds):    # interleaved, so the machine's mood is shared
            for key in ('default', 'profile'):
                print(f'large requests: {spaced(BIG)}-point rotate_cloud, {key} ...',
                      flush=True)
                cloud[key].append(stall(key, BIG, 'rotate_cloud'))
            print(f'large requests: {spaced(MAX_REQUEST_ELEMENTS)}-point rotate_points '
                  '(the default limit) ...', flush=True)
            points_default.append(stall('default', MAX_REQUEST_ELEMENTS, 'rotate_points'))
            for key in ('default', 'profile'):
                trips[key] += node_bench.lean_calls(BIG, 3 if QUICK else 5, [cloud_srv[key]],
                                                    clouds=True, env=env[key])[cloud_srv[key]]
        print(f'large requests: rotate_points beyond the limit ({", ".join(map(spaced, SWEEP))}'
              ') ...', flush=True)
        sweep = [stall('raised', n, 'rotate_points') for n in SWEEP]
        print(f'large requests: {spaced(BIG)} points, rotate_points against rotate_cloud ...',
              flush=True)
        raised_cloud = node_bench.lean_calls(BIG, 3 if QUICK else 5, [cloud_srv['raised']],
                                             clouds=True)[cloud_srv['raised']]
        # the floor of the memory: a bare rclpy echo server of the same type, one call
        node_bench.reset_peak(procs['bare'].pid)
        bare_before = node_bench.rss_kib(procs['bare'].pid)
        node_bench.lean_calls(BIG, 1, [bare_srv], warmup=0, clouds=True)
        bare_growth = (node_bench.rss_kib(procs['bare'].pid, 'VmHWM') - bare_before) * 1024
        points_srv = f'{ns["raised"]}/orientation_node/rotate_points'
        raised_points = node_bench.lean_calls(BIG, 1 if QUICK else 2, [points_srv],
                                              warmup=0)[points_srv]
    finally:
        for proc in procs.values():
            node_bench.stop(proc)
    cloud_bytes = BIG * POINT_STEP
    first = cloud['default'][0]     # the first large call of a fresh node
    growth = (first['rss_peak'] - first['rss_before']) * 1024
    by_cloud = statistics.median(raised_points) / statistics.median(raised_cloud)
    default_calls = cloud['default'] + points_default
    rows = [stall_row(f'`~/rotate_cloud`, {spaced(BIG)} points, default transports', r)
            for r in cloud['default']]
    rows += [stall_row(f'`~/rotate_cloud`, {spaced(BIG)} points, large-data profile', r)
             for r in cloud['profile']]
    rows += [stall_row(f'`~/rotate_points`, {spaced(MAX_REQUEST_ELEMENTS)} points (the '
                       'default limit)', r) for r in points_default]
    sweep_rows = [f'| {spaced(n)} | {r["call"]:.2f} | {r["tf_gap"] * 1e3:.0f} | '
                  f'{r["input_max"] * 1e3:.0f} | {r["sent"]} / {r["received"]} | '
                  f'{(r["rss_peak"] - r["rss_before"]) / 1024:.0f} |'
                  for n, r in zip(SWEEP, sweep)]

    def med(values):
        return statistics.median(values) * 1e3

    def gaps(rs):
        return ', '.join(f'{r["tf_gap"] * 1e3:.0f}' for r in rs)
    sections.append(
        '### Large requests\n\nEach call comes from a lean client process of its own '
        '(bench/call_client.py; the window opens when it calls) while this process '
        f'receives the node\'s /tf (`tf_rate` {TF_RATE:g} Hz, only that node\'s child frame) '
        'and sends `axis_angle` at 50 Hz, each timed until its quaternion returns; the '
        'node\'s resident memory is sampled all along and its peak (`VmHWM`, reset just '
        f'before the call) read after it. Clouds: {spaced(BIG)} points, float32 x, y, z, '
        f'point_step {POINT_STEP} ({cloud_bytes / 1e6:.0f} MB). Three nodes run side by '
        'side: one as it starts by default, one with the large-data profile '
        '(`FASTRTPS_DEFAULT_PROFILES_FILE=orientation_node/config/large_data_fastdds.xml`, '
        'its callers with it too; this observing process without it), and one with '
        f'`max_request_elements:={raised}`; {rounds} interleaved round(s).\n\n'
        + STALL_HEAD + '\n' + '\n'.join(rows) +
        f'\n\nPeak memory of the first {spaced(BIG)}-point `~/rotate_cloud` call of a fresh '
        f'node above the idle node: {growth / 1e6:.0f} MB, {growth / cloud_bytes:.2f}x the '
        'cloud\'s bytes; a bare rclpy server of the same type that echoes the cloud '
        f'(bench/bare_relay.py, its first call too): {bare_growth / 1e6:.0f} MB, '
        f'{bare_growth / cloud_bytes:.2f}x.\n\n'
        '**The large-data profile** (checked: the node started with it maps a '
        f'shared-memory segment of {segments[-1] / 2 ** 20:.0f} MiB; Fast DDS\'s default is '
        f'512 KiB): `~/rotate_cloud` with {spaced(BIG)} points, lean client, '
        f'{len(trips["default"])} calls each in {rounds} interleaved round(s), median / p90 '
        '[ms]:\n\n'
        '| transports | round trip | largest /tf gap per call [ms] |\n|---|---:|---:|\n'
        f'| Fast DDS built-in (default) | {med(trips["default"]):.1f} / '
        f'{p90(trips["default"]) * 1e3:.1f} | {gaps(cloud["default"])} |\n'
        f'| large-data profile | {med(trips["profile"]):.1f} / '
        f'{p90(trips["profile"]) * 1e3:.1f} | {gaps(cloud["profile"])} |\n\n'
        '**`~/rotate_points` beyond the default limit** (the node with '
        f'`max_request_elements:={raised}`; one call per size), to choose the default '
        f'(now {spaced(MAX_REQUEST_ELEMENTS)}): the largest size whose /tf gap stays '
        f'within 2 / tf_rate = {2000 / TF_RATE:.0f} ms with margin.\n\n'
        '| points | client to result [s] | largest /tf gap [ms] | slowest input [ms] | '
        'inputs sent / answered | peak RSS growth [MB] |\n'
        '|---:|---:|---:|---:|---:|---:|\n' + '\n'.join(sweep_rows) +
        f'\n\nThe same {spaced(BIG)} points on that node, lean client: `~/rotate_points` '
        f'median {statistics.median(raised_points):.2f} s of {len(raised_points)} '
        f'({", ".join(f"{t:.2f}" for t in raised_points)} s), `~/rotate_cloud` median '
        f'{med(raised_cloud):.1f} ms of {len(raised_cloud)}: rotate_cloud '
        f'{by_cloud:.0f}x faster.\n\n'
        'Targets: the largest /tf gap within 2 / tf_rate during a '
        f'{spaced(BIG)}-point `~/rotate_cloud` call and during a `~/rotate_points` call '
        'of the default limit (the worst of the rounds, default transports), every input '
        'answered, the slowest within 2 / tf_rate too; peak memory of the cloud call '
        'within 4x its bytes; rotate_cloud at least 30x faster than the same points '
        'through rotate_points.')
    targets.check('stall_tf_cloud', f'the largest /tf gap while a {spaced(BIG)}-point '
                  '`~/rotate_cloud` call is served (worst of the rounds)',
                  max(r['tf_gap'] for r in cloud['default']) * 1e3, '<=', 2000 / TF_RATE,
                  unit='ms')
    targets.check('stall_tf_points', f'the largest /tf gap while a '
                  f'{spaced(MAX_REQUEST_ELEMENTS)}-point `~/rotate_points` call (the default '
                  'limit) is served (worst of the rounds)',
                  max(r['tf_gap'] for r in points_default) * 1e3, '<=', 2000 / TF_RATE,
                  unit='ms')
    targets.check('stall_inputs', 'inputs not answered while those calls are served',
                  sum(r['sent'] - r['received'] for r in default_calls), '<=', 0)
    targets.check('stall_latency', 'the slowest input round trip while those calls are served',
                  max(r['input_max'] for r in default_calls) * 1e3, '<=', 2000 / TF_RATE,
                  unit='ms')
    targets.check('cloud_memory', f'the node\'s peak RSS during a {spaced(BIG)}-point '
                  '`~/rotate_cloud` call above the idle node, against the cloud\'s bytes',
                  growth / cloud_bytes, '<=', 4.0, unit='x')
    targets.check('cloud_vs_points', f'{spaced(BIG)} points through `~/rotate_points` '
                  '(limit raised) against `~/rotate_cloud` (median round trips)', by_cloud,
                  '>=', 30.0, unit='x')


def bench_sensors(sections, targets, client):
    """Measure a 100 000-point cloud and a 1000 Hz Imu stream through the sensor streams."""
    print('sensor streams ...', flush=True)
    procs, path = sensor_bench.start_all()
    try:
        cloud = sensor_bench.make_cloud(100_000)
        sensor_bench.check_cloud_outputs(client, cloud)
        count, rounds = (5, 2) if QUICK else (3, 10)
        times = {}
        for _ in range(rounds):    # interleave to share the machine's mood
            for kind in ('node', 'bare', 'tf2'):
                times.setdefault(kind, []).extend(
                    sensor_bench.cloud_round_trips(client, kind, cloud, count))
        med = {k: statistics.median(v) * 1e3 for k, v in times.items()}
        ours, tf2 = sensor_bench.in_process_times(cloud)
        rate, seconds = 1000, (3.0 if QUICK else 10.0)
        imu = {'node': (0, []), 'bare': (0, [])}
        for _ in range(IMU_ROUNDS):    # interleaved, as the round trips are
            for kind in ('node', 'bare'):
                sent, received = sensor_bench.imu_stream(client, kind, rate,
                                                         seconds / IMU_ROUNDS)
                imu[kind] = (imu[kind][0] + sent, imu[kind][1] + received)
        lat = {k: (statistics.median(r) * 1e6 if r else math.nan) for k, (_, r) in imu.items()}
        p90 = {k: (sorted(r)[int(0.9 * (len(r) - 1))] * 1e6 if r else math.nan)
               for k, (_, r) in imu.items()}
        sections.append(
            '### Sensor streams\n\nA 100 000-point PointCloud2 (float32 x, y, z, intensity; '
            '1.6 MB) re-framed end to end (publish to receive, the same client, '
            f'{rounds * count} clouds each, in {rounds} interleaved rounds; median [ms]), '
            'against a bare rclpy relay of the same cloud (the (de)serialization floor) and '
            'a relay doing what '
            "tf2_sensor_msgs' Python `do_transform_cloud` does (bench/sensor_relays.py); "
            'all on the single-threaded executor.\n\n'
            '| path | median [ms] | / bare relay |\n|---|---:|---:|\n'
            f'| node stream `point_cloud2` | {med["node"]:.1f} | '
            f'{med["node"] / med["bare"]:.2f} |\n'
            f'| bare relay (no re-framing) | {med["bare"]:.1f} | 1.00 |\n'
            f'| tf2_sensor_msgs-style relay | {med["tf2"]:.1f} | '
            f'{med["tf2"] / med["bare"]:.2f} |\n\n'
            'The re-framing alone, in-process on the same cloud (median of 10): '
            f'rules/cloud.py {ours * 1e3:.2f} ms, the tf2_sensor_msgs-style numpy path '
            f'{tf2 * 1e3:.2f} ms.\n\n'
            f'A {rate} Hz Imu stream for {seconds:g} s, in {IMU_ROUNDS} interleaved rounds '
            f'(reliable; the inputs of the node and '
            'of the bare relay keep every message, the node by its default `input_history`, '
            'and so does the measuring subscriber), latency = receive time − the send time '
            'carried in `header.stamp`:\n\n'
            '| path | sent | received | median / p90 latency [µs] |\n|---|---:|---:|---:|\n'
            + '\n'.join(f'| {name} | {imu[k][0]} | {len(imu[k][1])} | {lat[k]:.0f} / '
                        f'{p90[k]:.0f} |' for k, name in (('node', 'node stream `imu`'),
                                                          ('bare', 'bare relay')))
            + '\n\nTargets: cloud <= 1.5x the bare relay; Imu nothing lost, median latency '
            '<= 1.2x the bare relay\'s.')
        targets.check('cloud', 'a 100 000-point cloud re-framed end to end against a bare '
                      'relay of it', med['node'] / med['bare'], '<=', 1.5, unit='x')
        targets.check('imu_lost', f'Imu messages lost of {imu["node"][0]} at {rate} Hz',
                      imu['node'][0] - len(imu['node'][1]), '<=', 0)
        targets.check('imu_latency', 'the Imu stream\'s median latency against a bare '
                      'relay\'s', lat['node'] / lat['bare'], '<=', 1.2, unit='x')
    finally:
        sensor_bench.stop_all(procs, path)


def bench_startup(sections, targets):
    """Import time of the library and start-up time of the node against a bare one."""
    print('start-up ...', flush=True)
    imp = math_bench.import_time(sys.executable)
    starts = node_bench.startup_time(runs=4 if QUICK else 12)

    def spread(times):
        picked = (min(times), statistics.median(times), max(times))
        return ' / '.join(f'{t * 1e3:.0f}' for t in picked)

    def late(times):
        return sum(t > 1.0 for t in times)
    n = len(starts['node'])
    ratio = statistics.median(starts['node']) / statistics.median(starts['services'])
    sections.append(
        '### Start-up\n\n| what | time [ms] |\n|---|---:|\n'
        f'| `import orientation_node.rotation` (fresh interpreter, best of 7) | '
        f'{imp * 1e3:.2f} |\n'
        f'| process start → all 11 of the node\'s services on a running client\'s graph '
        f'(best / median / worst of {n}; {late(starts["node"])} over 1 s) | '
        f'{spread(starts["node"])} |\n'
        '| the same for a bare rclpy node with the same 11 services '
        f'(`bench/bare_relay.py services`; '
        f'{n} starts interleaved with those above; {late(starts["services"])} over 1 s) | '
        f'{spread(starts["services"])} |\n\n'
        f'Node / bare, median against median: {ratio:.2f}x.\n\n'
        'Targets: import under 20 ms; start-up within 1.2x of the bare node\'s, median '
        'against median. Both are one participant in one context; the client is this '
        'process, up all along, as a user\'s running client would be; the starts are '
        'interleaved at seeded random pauses (0.3-3.3 s), as Fast DDS\'s endpoint '
        'discovery of a new participant now and then waits for the running client\'s '
        'next announcement, up to 3 s (docs/design/where-the-time-goes.md).')
    targets.check('import', '`import orientation_node.rotation`', imp * 1e3, '<', 20,
                  unit='ms')
    targets.check('startup', 'process start to all 11 services (median), against a bare '
                  'rclpy node with the same services', ratio, '<=', 1.2, unit='x')


def main(argv=None):
    """Run the chosen sections, print every target's verdict, write the report."""
    args = report.parse_args(argv)
    stamp = datetime.datetime.now().strftime('%Y-%m-%d %H:%M')
    sections = [f'Measured {stamp} on {machine()}; load average (1 / 5 / 15 min) at the '
                f'start {load()}; one run of `make bench` ({", ".join(args.only)}).']
    targets = Targets()
    if 'math' in args.only:
        bench_math(sections, targets)
    if 'cpu' in args.only:
        print('CPU per input ...', flush=True)
        sections.append(cpu_bench.cpu_section(targets, *((10.0, 2) if QUICK else (60.0, 6))))
    if 'soak' in args.only:
        print('storm, then soak ...', flush=True)
        storm_soak = (10.0, 20.0) if QUICK else (30.0, 120.0)
        sections.append(cpu_bench.soak_section(targets, *storm_soak))
    if {'node', 'stall', 'startup', 'sensors'} & set(args.only):
        client = node_bench.Client()
        try:
            if 'node' in args.only:
                bench_node(sections, targets, client)
            if 'stall' in args.only:
                bench_stall(sections, targets, client)
            if 'sensors' in args.only:
                bench_sensors(sections, targets, client)
            if 'startup' in args.only:
                bench_startup(sections, targets)
        finally:
            client.close()
    sections[0] += f' Load average at the end: {load()}.'
    report.finish(sections, targets, stamp, args.write_docs)


if __name__ == '__main__':
    try:
        main()
    except (AssertionError, RuntimeError, subprocess.SubprocessError, OSError) as error:
        # a measurement that could not be taken (a node that did not come up, a message
        # lost where none may be, a helper process that failed or hung): one line, not a
        # traceback; no report is written
        sys.exit(f'make bench: the run stopped: {str(error) or type(error).__name__}')
