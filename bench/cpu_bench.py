"""
The node's CPU per input against a bare rclpy relay's, and the storm-then-soak sequence.

CPU per input: the installed node and bench/bare_relay.py run as processes of their own,
each fed by a lean peer of its own (bench/stream_peer.py: ``axis_angle`` out at 1 000/s,
``quaternion`` back, nothing else subscribed); the streams go to one, then the other,
in interleaved rounds, and each process's CPU time (user + system, all its threads, from
``/proc/PID/stat``) over its rounds is divided by the inputs it got. Also measured: each
process's CPU while idle (its timers), over a window before the streams.

Storm then soak: the node alone, its peer connected; for a while subscribers to ``pose``
and ``markers`` are created and destroyed in another process (the storm), then the peer
streams inputs at 1 000/s and calls ``~/convert_axis_angle`` 50 times a second; what did
not come back is lost.

Run alone (after ``. ./env.sh``): ``python bench/cpu_bench.py [SECONDS]`` for the CPU
figures (60 s, in rounds of 10 s), ``python bench/cpu_bench.py --soak [STORM SOAK]`` for
the sequence (30 s, 120 s); in ``make bench`` they are the sections ``cpu`` and ``soak``.
"""

import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import node_bench  # noqa: E402
from stream_peer import STORM_ALIVE, STORM_PERIOD_SEC  # noqa: E402

PEER = os.path.join(HERE, 'stream_peer.py')
#: The input rate of every stream here [1/s].
RATE = 1000
#: Service calls per second during the soak.
CALLS = 50
#: CPU time per tick of /proc/PID/stat [s].
TICK = 1.0 / os.sysconf('SC_CLK_TCK')


def cpu_seconds(pid):
    """Return the CPU time [s] process ``pid`` has used so far: user + system, all threads."""
    with open(f'/proc/{pid}/stat') as handle:
        fields = handle.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) * TICK


class Peer:
    """A bench/stream_peer.py process feeding one namespace."""

    def __init__(self, namespace, service=None):
        args = [sys.executable, PEER, 'stream', namespace]
        if service:
            args += ['--calls', service]
        self.proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     text=True)
        line = self.proc.stdout.readline().strip()
        if line != 'ready':
            self.close()
            raise RuntimeError(f'stream_peer for {namespace} did not start ({line!r})')

    def send(self, total, rate=RATE, calls=0):
        """Stream ``total`` inputs at ``rate``/s (``calls`` calls/s); return the peer's counts."""
        self.proc.stdin.write(f'send {total} {rate} {calls}\n')
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError('stream_peer ended during a stream')
        return json.loads(line)

    def close(self):
        if self.proc.poll() is None:
            try:
                self.proc.stdin.write('quit\n')
                self.proc.stdin.flush()
                self.proc.wait(15)
            except (OSError, subprocess.TimeoutExpired):
                self.proc.kill()
                self.proc.wait(5)


def cpu_per_input(seconds=60.0, rounds=6, idle=5.0):
    """
    Return {kind: figures} for ``node`` and ``bare``: CPU per input over ``seconds`` each.

    Each kind gets ``seconds`` of inputs at :data:`RATE` in ``rounds`` rounds, node and bare
    relay in turn. Figures: ``inputs`` (sent), ``received``, ``cpu`` [s] over the rounds,
    ``per_input`` [s], ``idle`` [CPU s per s] over ``idle`` seconds before the streams.
    """
    kinds = {'node': '/cpu_node', 'bare': '/cpu_bare'}
    procs, peers, out = {}, {}, {}
    try:
        for kind, ns in kinds.items():
            procs[kind] = node_bench.start('keep_all' if kind == 'bare' else kind, ns)
        for kind, ns in kinds.items():
            peers[kind] = Peer(ns)
        before = {kind: cpu_seconds(p.pid) for kind, p in procs.items()}
        time.sleep(idle)
        for kind, p in procs.items():
            out[kind] = {'idle': (cpu_seconds(p.pid) - before[kind]) / idle, 'inputs': 0,
                         'received': 0, 'cpu': 0.0}
        per_round = int(RATE * seconds / rounds)
        for _ in range(rounds):
            for kind, p in procs.items():
                c0 = cpu_seconds(p.pid)
                got = peers[kind].send(per_round)
                out[kind]['cpu'] += cpu_seconds(p.pid) - c0
                out[kind]['inputs'] += got['sent']
                out[kind]['received'] += got['received']
    finally:
        for peer in peers.values():
            peer.close()
        for proc in procs.values():
            node_bench.stop(proc)
    for figures in out.values():
        figures['per_input'] = figures['cpu'] / figures['inputs']
    return out


def storm_then_soak(storm=30.0, soak=120.0, rate=RATE, calls=CALLS):
    """
    Return the figures of a storm of ``storm`` s, then ``soak`` s of inputs and calls.

    ``made`` (subscriptions the storm created and destroyed), the peer's counts
    (``sent``, ``received``, ``calls``, ``answered``) and ``cpu`` (the node's CPU per
    input during the soak [s]).
    """
    ns = '/soak_node'
    proc = node_bench.start('node', ns)
    peer = None
    try:
        peer = Peer(ns, f'{ns}/orientation_node/convert_axis_angle')
        made = subprocess.run([sys.executable, PEER, 'storm', ns, str(storm)],
                              capture_output=True, text=True, timeout=storm + 60, check=True)
        c0 = cpu_seconds(proc.pid)
        got = peer.send(int(rate * soak), rate, calls)
        got['cpu'] = (cpu_seconds(proc.pid) - c0) / got['sent']
        got['made'] = int(made.stdout.split()[0])
    finally:
        if peer is not None:
            peer.close()
        node_bench.stop(proc)
    return got


def load():
    """Return the 1, 5 and 15 minute load averages as text."""
    return ' / '.join(f'{v:.2f}' for v in os.getloadavg())


def cpu_section(targets, seconds=60.0, rounds=6):
    """Measure :func:`cpu_per_input`; return the report's section, checking its target."""
    before = load()
    out = cpu_per_input(seconds, rounds)
    node, bare = out['node'], out['bare']
    ratio = node['per_input'] / bare['per_input']
    targets.check('cpu', 'the node\'s CPU time per input at 1 000 inputs/s against a bare '
                  'rclpy relay\'s', ratio, '<=', 1.3, unit='x')

    def row(what, fmt):
        return f'| {what} | {fmt(node)} | {fmt(bare)} |\n'
    return (
        '### CPU per input\n\n'
        'The installed node and a bare rclpy relay (`bench/bare_relay.py keep_all`: one take '
        'and one publish of a geometry_msgs/Quaternion from the same AxisAngle, the node\'s '
        'input QoS, `rclpy.spin`), each a process of its own fed by a lean peer of its own '
        '(bench/stream_peer.py: `axis_angle` at 1 000/s, `quaternion` back, nothing else '
        f'subscribed), {seconds:g} s of inputs each in {rounds} interleaved rounds; each '
        'process\'s CPU time (user + system, all its threads, from /proc/PID/stat) over its '
        'rounds divided by its inputs. Idle: its CPU over 5 s before the streams (the '
        f'node\'s timers). Load average {before} at the start, {load()} at the end.\n\n'
        '| | node | bare rclpy relay |\n|---|---:|---:|\n'
        + row('CPU per input [µs]', lambda f: f'{f["per_input"] * 1e6:.0f}')
        + row('inputs/s one core carries (1 s / CPU per input)',
              lambda f: spaced(round(1 / f['per_input'], -1)))
        + row('idle CPU [ms per s]', lambda f: f'{f["idle"] * 1e3:.1f}')
        + row('quaternions back / inputs', lambda f: f'{f["received"]} / {f["inputs"]}')
        + f'\nNode / bare: {ratio:.2f}x (target <= 1.30).')


def soak_section(targets, storm=30.0, soak=120.0):
    """Measure :func:`storm_then_soak`; return the report's section, checking its target."""
    before = load()
    got = storm_then_soak(storm, soak)
    lost = got['sent'] - got['received'] + got['calls'] - got['answered']
    targets.check('soak', f'inputs and calls lost in {soak:g} s at 1 000 inputs/s and '
                  f'{CALLS} calls/s after {storm:g} s of subscribers made and destroyed', lost,
                  '<=', 0)
    return (
        '### Storm, then soak\n\n'
        f'The node alone, its peer (bench/stream_peer.py) connected; for {storm:g} s another '
        'process creates a subscription to `pose` and one to `markers` (latched, as RViz '
        f'does) every {STORM_PERIOD_SEC * 1e3:.0f} ms and destroys the oldest beyond '
        f'{STORM_ALIVE} of each ({got["made"]} made); then {soak:g} s of `axis_angle` at '
        f'1 000/s and `~/convert_axis_angle` {CALLS} times a second from the peer. Load '
        f'average {before} at the start, {load()} at the end.\n\n'
        '| inputs | quaternions back | calls | answered | node CPU per input [µs] |\n'
        '|---:|---:|---:|---:|---:|\n'
        f'| {got["sent"]} | {got["received"]} | {got["calls"]} | {got["answered"]} | '
        f'{got["cpu"] * 1e6:.0f} |\n\nTarget: nothing lost.')


def spaced(n):
    """Return ``n`` with its thousands apart, as the docs write them: 100 000."""
    return f'{int(n):,}'.replace(',', ' ')


def main(argv):
    """Print one of the two sections and its verdict (see the module's docstring)."""
    from targets import Targets
    targets = Targets()
    if argv[:1] == ['--soak']:
        storm, soak = (float(a) for a in (argv[1:3] or (30, 120)))
        print(soak_section(targets, storm, soak))
    else:
        seconds = float(argv[0]) if argv else 60.0
        print(cpu_section(targets, seconds, rounds=max(2, int(seconds // 10))))
    print('\n'.join(targets.report()))


if __name__ == '__main__':
    main(sys.argv[1:])
