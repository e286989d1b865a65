"""
Refused starts on a busy machine: each ends with its one line and exit 1, within a bound.

Three kinds of refusal (a bad stream block in a parameters file, a value out of range, an
unknown executor), started one after another with two busy loops beside them, as a
robot's computer is busy with drivers and planners. Each must exit 1 within 10 s of its
start and within 2 s of printing its line, whatever the middleware's tear-down does
(node.REFUSED_EXIT_SEC). ORIENTATION_REFUSED_STARTS sets how many starts (default 15;
the issue's check is 200: ``ORIENTATION_REFUSED_STARTS=200 make test
PYTEST_ARGS='-k refused_starts'``).
"""

import os
import subprocess
import sys
import tempfile
import threading
import time

import pytest

from ros_harness import default_params_file, executable

# brings its own two busy loops and bounds each exit: run with no other test beside it (alone)
pytestmark = pytest.mark.alone

PREFIX = '[orientation_node] cannot start: '
STARTS = int(os.environ.get('ORIENTATION_REFUSED_STARTS', '15'))
BUSY = 'while True: pass'


@pytest.fixture
def bad_stream_file():
    handle, path = tempfile.mkstemp(prefix='refused_', suffix='.yaml')
    with os.fdopen(handle, 'w') as f:
        f.write('/**:\n  ros__parameters:\n    streams: [imu0]\n'
                '    imu0: {type: imu, input: a, output: b, frame_id: f, preset: ned_to_enu, '
                'mount: {rotation: [1.0, 0.0, 0.0, 0.0]}}\n')
    yield path
    os.unlink(path)


@pytest.fixture
def busy_loops():
    loops = [subprocess.Popen([sys.executable, '-c', BUSY]) for _ in range(2)]
    yield
    for loop in loops:
        loop.kill()
        loop.wait(5)


def timed_start(args):
    """Start the node; return (exit code, stderr, s to exit, s from the line to exit)."""
    t0 = time.monotonic()
    proc = subprocess.Popen([executable(), '--ros-args', *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True)
    lines = []
    line_at = []

    def read():
        for line in proc.stderr:
            if line.startswith(PREFIX) and not line_at:
                line_at.append(time.monotonic())
            lines.append(line)
    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        code = proc.wait(10.0)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(5)
        raise AssertionError('no exit in 10 s; printed: ' + ''.join(lines))
    end = time.monotonic()
    reader.join(5.0)
    after_line = end - line_at[0] if line_at else None
    return code, ''.join(lines), end - t0, after_line


def test_refused_starts_under_load_exit_1_within_their_bound(bad_stream_file, busy_loops):
    kinds = [
        (['--params-file', bad_stream_file], 'imu0.preset'),
        (['--params-file', default_params_file(), '-p', 'tf_rate:=-1.0'], 'tf_rate'),
        (['--params-file', default_params_file(), '-p', 'executor:=threads'], 'executor'),
    ]
    worst = 0.0
    for i in range(STARTS):
        args, named = kinds[i % len(kinds)]
        code, err, took, after_line = timed_start(args)
        assert code == 1, (i, err)
        assert err.startswith(PREFIX) and err.count('\n') == 1 and named in err, (i, err)
        assert after_line is not None and after_line < 2.0, (i, after_line, err)
        worst = max(worst, after_line)
    print(f'\n{STARTS} refused starts under two busy loops: the slowest exited '
          f'{worst:.2f} s after its line')


HANGING_TEAR_DOWN = '''
import sys
from orientation_node.ros import node
class Stuck:
    def destroy_node(self):
        while True:     # a tear-down that never returns
            pass
node._HALF_BUILT.append(Stuck())
print("line", file=sys.stderr, flush=True)
node._refused_exit(1)
'''


def test_a_tear_down_that_never_ends_is_cut_off_with_exit_1_and_nothing_printed():
    proc = subprocess.Popen([sys.executable, '-c', HANGING_TEAR_DOWN], text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        assert proc.stderr.readline() == 'line\n'
        line_at = time.monotonic()
        code = proc.wait(30)
        took = time.monotonic() - line_at
        rest, out = proc.stderr.read(), proc.stdout.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
    assert code == 1
    assert rest == '' and out == ''
    assert 1.0 < took < 2.0, took     # the watchdog's REFUSED_EXIT_SEC, not sooner
