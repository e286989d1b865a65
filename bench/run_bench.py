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

import math_bench  # noqa: E402
import node_bench  # noqa: E402
import sensor_bench  # noqa: E402
import report  # noqa: E402
from targets import Targets  # noqa: E402

QUICK = os.environ.get('BENCH_QUICK') == '1'
#: Interleaved rounds of the round-trip measurements (each path gets n / ROUNDS per round).
ROUNDS = 16
#: Interleaved rounds of the Imu stream (node, bare relay, node, ...), each seconds / IMU_ROUNDS.
IMU_ROUNDS = 4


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
    results = math_bench.run(rounds=5 if QUICK else 21)
    table = math_bench.table(results)
    worst = max(r['ours'] / r['floor'] for r in results.values())
    t3d = min(r['transforms3d'] / r['ours'] for r in results.values() if 'transforms3d' in r)
    sections.append('### Math, per call\n\nFloor: a minimal plain-Python implementation '
                    'with the same input checks (bench/floor.py). Ratios above 1 in the '
                    'peer columns mean the peer is slower.\n\n' + table +
                    f'\n\nWorst ours/floor: {worst:.2f} (target <= 1.5). Smallest '
                    f'transforms3d/ours: {t3d:.1f}x (target > 1).')
    targets.check('math_floor', 'the slowest library op against a minimal plain-Python floor',
                  worst, '<=', 1.5, unit='x')
    targets.check('math_transforms3d', 'the smallest transforms3d / library time ratio', t3d,
                  '>', 1.0, unit='x')
    print('tf_transformations-style calls ...', flush=True)
    sections.append(
        '### tf_transformations-style calls\n\n`orientation_node.transformations` '
        '(x, y, z, w in, numpy arrays out) against what tf_transformations runs for the '
        'same call: transforms3d plus the reordering to x, y, z, w.\n\n'
        + math_bench.tf_table(math_bench.run_tf(rounds=5 if QUICK else 21)))


def bench_node(sections, targets, client):
    """Round trips, throughput and batch calls of the node against the bare relay."""
    print('node ...', flush=True)
    node = node_bench.start('node', '/bench_node')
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
    for count, calls in ((10_000, 6 if QUICK else 20), (100_000, 2 if QUICK else 12)):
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
        'Target: the node within 1.10x of the bare echo at 10 000 and 100 000 points.')


def bench_stall(sections, targets, client):
    """Serve a 1 000 000-point call; watch the /tf re-stamp, the inputs and the memory."""
    print('large request ...', flush=True)
    points = 100_000 if QUICK else 1_000_000
    child = 'bench_stall'
    proc = node_bench.start('node', '/bench_stall', ('-p', f'child_frame_id:={child}'))
    try:
        client.wait_on_graph('/bench_stall/orientation_node/rotate_points')
        r = node_bench.big_call_stall(client, '/bench_stall', proc.pid, points, child)
    finally:
        node_bench.stop(proc)
    tf_rate = 20.0
    per_point = (r['rss_peak'] - r['rss_before']) * 1024 / points
    sections.append(
        f'### A large request\n\nOne `~/rotate_points` call of {spaced(points)} points (a lean '
        'client process of its own; the window opens when it calls), while this process '
        f'receives the node\'s /tf (`tf_rate` {tf_rate:g} Hz) and sends `axis_angle` at 50 '
        'Hz, each timed until its quaternion returns; the node\'s resident memory is sampled '
        'all along.\n\n'
        '| what | measured |\n|---|---:|\n'
        f'| the call, client to result | {r["call"]:.2f} s |\n'
        f'| largest gap between two /tf messages meanwhile ({r["tf_count"]} received in '
        f'{r["seconds"]:.1f} s) | {r["tf_gap"] * 1e3:.0f} ms |\n'
        f'| inputs sent / answered meanwhile | {r["sent"]} / {r["received"]} |\n'
        f'| slowest input round trip meanwhile | {r["input_max"] * 1e3:.0f} ms |\n'
        f'| node RSS before / peak / 2 s after [MB] | {r["rss_before"] / 1024:.0f} / '
        f'{r["rss_peak"] / 1024:.0f} / {r["rss_after"] / 1024:.0f} |\n'
        f'| peak growth per point | {per_point:.0f} B |\n\n'
        'Targets: the largest /tf gap within 2 / tf_rate, every input answered, the slowest '
        'within 2 / tf_rate too.')
    targets.check('stall_tf', f'the largest /tf gap while a {spaced(points)}-point call is '
                  'served', r['tf_gap'] * 1e3, '<=', 2000 / tf_rate, unit='ms')
    targets.check('stall_inputs', 'inputs not answered while it is served',
                  r['sent'] - r['received'], '<=', 0)
    targets.check('stall_latency', 'the slowest input round trip while it is served',
                  r['input_max'] * 1e3, '<=', 2000 / tf_rate, unit='ms')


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
            f'orientation_node.cloud {ours * 1e3:.2f} ms, the tf2_sensor_msgs-style numpy path '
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
    """Import time of the library and start-up time of the node."""
    print('start-up ...', flush=True)
    imp = math_bench.import_time(sys.executable)
    starts = node_bench.startup_time(runs=12)

    def spread(times):
        times = sorted(times)
        picked = (times[0], statistics.median(times), times[-1])
        return ' / '.join(f'{t * 1e3:.0f}' for t in picked)
    n = len(starts['own'])
    sections.append(
        '### Start-up\n\n| what | time [ms] |\n|---|---:|\n'
        f'| `import orientation_node.rotation` (fresh interpreter, best of 7) | '
        f'{imp * 1e3:.2f} |\n'
        f'| process start → the node\'s own services on a running client\'s graph '
        f'(best / median / worst of {n}) | {spread(p[0] for p in starts["own"])} |\n'
        f'| process start → all services, those of its hidden node too | '
        f'{spread(p[1] for p in starts["own"])} |\n'
        f'| the same with `arrays_participant:=node` (one participant; {n} starts '
        f'interleaved with those above) | {spread(p[1] for p in starts["node"])} |\n\n'
        'Targets: import under 20 ms; start-up not worse than with one participant '
        '(`arrays_participant:=node`, which starts as the node did before it had a hidden '
        'node), median against median, within 1.2x for the spread of Fast DDS\'s '
        'discovery. With the default '
        '`arrays_participant:=own` the services with arrays come from a participant of '
        'their own, which Fast DDS now and then discovers seconds later '
        '(bench/where_the_time_goes.md).')
    targets.check('import', '`import orientation_node.rotation`', imp * 1e3, '<', 20,
                  unit='ms')
    for key, what, index in (
            ('startup_own', 'the node\'s own services', 0),
            ('startup_all', 'all services, those of the hidden node too', 1)):
        targets.check(key, f'process start to {what} (median), against the same with one '
                      'participant', statistics.median(p[index] for p in starts['own'])
                      / statistics.median(p[index] for p in starts['node']), '<=', 1.2,
                      unit='x')


def main(argv=None):
    """Run the chosen sections, print every target's verdict, write the report."""
    args = report.parse_args(argv)
    stamp = datetime.datetime.now().strftime('%Y-%m-%d %H:%M')
    sections = [f'Measured {stamp} on {machine()}; load average (1 / 5 / 15 min) at the '
                f'start {load()}; one run of `make bench` ({", ".join(args.only)}).']
    targets = Targets()
    if 'math' in args.only:
        bench_math(sections, targets)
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
