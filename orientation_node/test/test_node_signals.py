"""
Signals to the real node process.

Ctrl-C under ``ros2 launch`` delivers two SIGINTs a few ms apart; any number of
SIGINT/SIGTERM at any moment (loading, start-up, running, tear-down) must end the
node with exit code 0 and no traceback. (Start-ups that cannot go on, DDS security
among them: test_node_startup.py.)
"""

import random
import signal
import subprocess
import time

from ros_harness import catches_sigterm, default_params_file, executable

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
