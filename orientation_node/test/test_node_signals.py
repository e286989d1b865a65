"""
Signals to the real node process.

Ctrl-C under ``ros2 launch`` delivers two SIGINTs a few ms apart; any number of
SIGINT/SIGTERM at any moment (loading, start-up, running, tear-down) must end the
node with exit code 0 and no traceback. (Start-ups that cannot go on, DDS security
among them: test_node_startup.py.) A signal during a big call on one of the array
services waits for it and says so in one line; at the default max_request_elements a
call always ends within batch.STOP_TIMEOUT_SEC, and its answer reaches its client. (A
call that outlasts it, possible only with a raised limit, is abandoned with one warning:
test_batch.py, with a callback held for as long as the test wants.)
"""

import random
import signal
import subprocess
import time

from geometry_msgs.msg import Point, Pose, Quaternion
from orientation_interfaces.srv import ComposePoses, RotatePoints
import pytest
from orientation_node.ros.batch import STOP_TIMEOUT_SEC
from orientation_node.rules.parameters import MAX_REQUEST_ELEMENTS
from ros_harness import catches_sigterm, default_params_file, executable, NodeProcess

# a call of the default limit must end within the stop's wait: run with no other test
# beside it (alone)
pytestmark = pytest.mark.alone

SEED = 20261214
BAD_OUTPUT = ('Traceback', 'terminate called', 'Fatal Python error', 'KeyboardInterrupt',
              'error_already_set')


def start(env=None, *ros_args):
    return subprocess.Popen([executable(), '--ros-args', '--params-file',
                             default_params_file(), *ros_args],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            stdin=subprocess.DEVNULL, env=env)


def finish(proc, timeout=20.0):
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate(5)
        raise AssertionError('the node did not stop:\n' + out)
    return proc.returncode, out


def _plans():
    """(delay before the first signal [s], gap to the second [s], signals) per run."""
    rng = random.Random(SEED)
    plans = []
    for i in range(20):
        # a third while the modules load and the node starts, the rest while it runs
        # (counted from the moment the start script installed its handler: before that
        # the interpreter itself is starting and no Python code can run)
        delay = rng.uniform(0.0, 0.6) if i % 3 == 0 else rng.uniform(1.5, 3.0)
        gap = rng.uniform(0.0, 0.02)
        second = signal.SIGINT if i % 4 else signal.SIGTERM
        plans.append((delay, gap, (signal.SIGINT, second)))
    return plans


def test_two_signals_0_to_20_ms_apart_at_any_moment_exit_0():
    plans = _plans()
    failures = []
    for batch in range(0, len(plans), 5):        # five processes at a time
        runs = []
        for delay, gap, sigs in plans[batch:batch + 5]:
            runs.append((start(), delay, gap, sigs))
        deadline = time.monotonic() + 20.0
        for proc, *_ in runs:
            while not catches_sigterm(proc.pid):
                assert time.monotonic() < deadline, 'the start script never ran'
                time.sleep(0.001)
        t0 = time.monotonic()
        for proc, delay, gap, sigs in sorted(runs, key=lambda r: r[1]):
            time.sleep(max(0.0, t0 + delay - time.monotonic()))
            proc.send_signal(sigs[0])
            time.sleep(gap)
            if proc.poll() is None:
                proc.send_signal(sigs[1])
        for proc, delay, gap, sigs in runs:
            code, out = finish(proc)
            if code != 0 or any(text in out for text in BAD_OUTPUT):
                failures.append((delay, gap, code, out[-2000:]))
    assert not failures, failures


def test_signals_during_tear_down_exit_0():
    proc = start()
    time.sleep(2.5)
    proc.send_signal(signal.SIGINT)
    # keep signalling through the tear-down until the process is gone
    for _ in range(40):
        if proc.poll() is not None:
            break
        proc.send_signal(signal.SIGINT if _ % 2 else signal.SIGTERM)
        time.sleep(0.005)
    code, out = finish(proc)
    assert code == 0, out
    assert not any(text in out for text in BAD_OUTPUT), out


SERVING = '[orientation_node.ros.batch]: /orientation_node/rotate_points: serving a call'
WAITING = ('[orientation_node]: stopping: waiting up to 7 s for the call in progress on '
           '/orientation_node/rotate_points')
ABANDONED = 'stopping: abandoned the call in progress'


def _up_and_answering(harness, proc):
    """Wait for the node on the graph and one small answer; return its calls served so far."""
    assert harness.wait_for_graph(30.0), 'node did not come up:\n' + proc.output()
    # answered once first: a fresh client's first answer can be lost to discovery
    assert harness.call(RotatePoints, 'rotate_points', RotatePoints.Request(
        rotation=Quaternion(w=1.0), points=[Point()])).success
    # its debug line may reach the log after its answer reached us (the node's log stream
    # is buffered): counted before it shows, it would be taken for the big call's
    assert harness.spin_until(lambda: proc.output().count(SERVING) >= 1, 10.0), \
        proc.output()
    return proc.output().count(SERVING)


def _wait_serving(harness, proc, served):
    """Wait until the node's debug line says it serves one more call than ``served``."""
    assert harness.spin_until(lambda: proc.output().count(SERVING) > served, 60.0), \
        proc.output()


def _signal_and_wait_stop(harness, proc, sig):
    """Send ``sig``, wait until the node is gone; return its exit code."""
    proc.proc.send_signal(sig)
    assert harness.spin_until(lambda: not proc.alive(), 60.0), \
        'the node did not stop:\n' + proc.output()
    return proc.stop()


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_a_signal_during_big_calls_waits_for_the_one_in_progress_and_exits_0(harness, sig):
    # Two calls of the default max_request_elements points queued on ~/rotate_points:
    # the node logs (at debug level) when its worker starts on one, and each takes about
    # a second, so one is in progress when the signal comes; the other is either done or
    # not taken yet (and then never answered). At the default limit none is abandoned.
    n = MAX_REQUEST_ELEMENTS
    assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
    proc = NodeProcess('--log-level', 'orientation_node.ros.batch:=debug')
    try:
        served = _up_and_answering(harness, proc)
        client = harness.client(RotatePoints, 'rotate_points')
        request = RotatePoints.Request(rotation=Quaternion(w=1.0),
                                       points=[Point(x=float(i)) for i in range(n)])
        futures = [client.call_async(request) for _ in range(2)]
        _wait_serving(harness, proc, served)
        code = _signal_and_wait_stop(harness, proc, sig)
    finally:
        proc.stop()
    out = proc.output()
    assert code == 0, out
    assert not any(text in out for text in BAD_OUTPUT), out
    lines = out.splitlines()
    assert any(line.endswith(WAITING) for line in lines), out
    assert ABANDONED not in out, out
    expected = ('ready: ', SERVING, WAITING)
    assert all(any(text in line for text in expected) for line in lines), out
    # whatever reached the client is the whole answer (one may be lost in transit)
    for future in futures:
        if future.done():
            res = future.result()
            assert res.success and len(res.points) == n
            assert (res.points[7].x, res.points[7].y) == (7.0, 0.0)
    harness.wait_gone()


def _big_request(service, n):
    """Return (srv type, request, check(response)) of a call of ``n`` elements."""
    if service == 'rotate_points':
        # rotated by pi about z: (x, y) becomes (-x, -1)
        request = RotatePoints.Request(rotation=Quaternion(x=0.0, y=0.0, z=1.0, w=0.0),
                                       points=[Point(x=float(i), y=1.0) for i in range(n)])

        def check(res):
            assert res.success and len(res.points) == n, res.message
            assert [(p.x, p.y) for p in (res.points[0], res.points[7], res.points[-1])] == [
                (0.0, -1.0), (-7.0, -1.0), (-(n - 1.0), -1.0)]
        return RotatePoints, request, check
    poses = [Pose(position=Point(x=1e-3), orientation=Quaternion(w=1.0)) for _ in range(n)]

    def check(res):
        assert res.success, res.message
        assert res.pose.position.x == pytest.approx(n * 1e-3)
    return ComposePoses, ComposePoses.Request(poses=poses, frame='fixed'), check


def _fitting_size(harness, proc, service):
    """
    Return how many elements a call of ``service`` may have to end within the stop's wait.

    The default limit, at most, and at most 0.7 of the wait (batch.STOP_TIMEOUT_SEC) by a
    call of a tenth of it timed first: at the default limit compose_poses takes about 4 s
    on a quiet machine, but longer than the wait on one whose cores are all taken, and the
    stop then abandons it, as it is made to (test_batch.py tests that path).
    """
    probe = MAX_REQUEST_ELEMENTS // 10
    srv_type, request, check = _big_request(service, probe)
    serving = f'/orientation_node/{service}: serving a call'
    before = proc.output().count(serving)
    t0 = time.monotonic()
    check(harness.call(srv_type, service, request, timeout=60.0))
    took = time.monotonic() - t0
    # its debug line, before the big call's is counted (the log stream is buffered)
    assert harness.spin_until(lambda: proc.output().count(serving) > before, 10.0), \
        proc.output()
    n = min(MAX_REQUEST_ELEMENTS, int(probe * 0.7 * STOP_TIMEOUT_SEC / took))
    print(f'{service}: {probe} elements took {took:.2f} s; the call has {n}')
    return n


@pytest.mark.parametrize('service', ['rotate_points', 'compose_poses'])
@pytest.mark.parametrize('executor', ['single_threaded', 'events'])
def test_the_answer_to_the_one_call_in_progress_at_a_signal_reaches_its_client(
        harness, executor, service):
    # One call of the default max_request_elements elements and none behind it, on the
    # fastest and the slowest of the services with arrays, SIGINT while the node serves
    # it (its debug line; with executor:=events the call runs in the spin loop, with no
    # thread, and logs the same line): the call ends, its answer is sent during the
    # stop, and the node stays long enough (batch.ANSWER_GRACE_SEC) for it to reach the
    # client. On a busy machine the call is made smaller, to fit the wait (_fitting_size).
    assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
    proc = NodeProcess('-p', f'executor:={executor}',
                       '--log-level', 'orientation_node.ros.batch:=debug')
    serving = f'/orientation_node/{service}: serving a call'
    try:
        _up_and_answering(harness, proc)
        n = _fitting_size(harness, proc, service)
        served = proc.output().count(serving)
        srv_type, request, check = _big_request(service, n)
        future = harness.client(srv_type, service).call_async(request)
        assert harness.spin_until(lambda: proc.output().count(serving) > served, 60.0), \
            proc.output()
        assert not future.done(), 'answered before the signal: nothing tested'
        code = _signal_and_wait_stop(harness, proc, signal.SIGINT)
        # what the node sent before it went may still be read here
        assert harness.spin_until(future.done, 10.0), 'the answer was lost\n' + proc.output()
    finally:
        proc.stop()
    out = proc.output()
    assert code == 0, out
    assert not any(text in out for text in BAD_OUTPUT), out
    assert ABANDONED not in out, out
    check(future.result())
    harness.wait_gone()
