"""
orientation-calibrate: a known mount recovered from synthetic IMU data, within what it states.

The data come from tools/synthetic_imu_bag.py (a robot standing, speeding up straight
ahead, turning in place; MEMS-like white noise and constant biases, seeded), as arrays
for the estimate itself and as bags (sqlite3 and MCAP, written with rosbags) read back
through the tool's main function, run in this process with a command line (a bag that
tests only read is written once for the module). The recovered mount, put into a stream's
parameters, must make the robot level and heading forward through the node's own
re-framing rules. The refusals are one line each with exit code 1 (the data) or 2 (the
command line). A few run the installed console script itself: that it starts, ends with
the codes a shell sees and prints what main prints, and ends quietly when its reader has
gone. No DDS.
"""

import contextlib
import functools
import importlib.util
import io
import json
import math
import os
from pathlib import Path
import shutil
import signal
import subprocess
import sys

import numpy
import pytest
import yaml

from orientation_node.cli import calibrate as cli
from orientation_node.cli.args import BROKEN_PIPE
from orientation_node.rules import calibration as cal
from orientation_node.rules import reframe
from orientation_node.rules.imu_cdr import imu_sample, ImuCdrError
from orientation_node.rules.parameters import Settings
from orientation_node.rules.stream_config import parse_stream, STREAM_PARAMETERS
from orientation_node.ros.stop import SIGNALS
from orientation_node import rotation as rot

REPO = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location('synthetic_imu_bag',
                                               REPO / 'tools' / 'synthetic_imu_bag.py')
syn = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(syn)

#: The mounts of issue 29: upside down, 90° yaw and three arbitrary ones (roll, pitch, yaw °).
MOUNTS = {
    'upside-down': (180.0, 0.0, 0.0),
    'yaw-90': (0.0, 0.0, 90.0),
    'arbitrary-1': (12.5, -7.0, 135.0),
    'arbitrary-2': (-40.0, 25.0, -60.0),
    'arbitrary-3': (170.0, -15.0, -160.0),
}


def _mount(rpy):
    return rot.euler_to_quaternion([math.radians(a) for a in rpy], 'xyz')


def _arrays(data):
    t, w, a = zip(*data)
    return numpy.array(t), numpy.array(w), numpy.array(a)


def _error(estimated, true):
    """Return the error rotation vector [rad] about the robot's axes: q_est = exp(θ) q_true."""
    return rot.quaternion_to_rotation_vector(rot.multiply(estimated, rot.inverse(true)))


def _within(est, true):
    ex, ey, ez = _error(est.quaternion, true)
    u = est.uncertainty
    assert abs(ex) <= u[0] and abs(ey) <= u[1], (math.degrees(ex), math.degrees(ey), u)
    if est.yaw_observable:
        assert abs(ez) <= u[2], (math.degrees(ez), math.degrees(u[2]))
    return ex, ey, ez


@pytest.mark.parametrize('name', MOUNTS)
@pytest.mark.parametrize('rate', [100.0, 400.0])
def test_each_mount_is_recovered_within_the_stated_uncertainty(name, rate):
    true = _mount(MOUNTS[name])
    est = cal.estimate(*_arrays(syn.samples(true, rate=rate, seed=3)))
    assert est.yaw_observable
    ex, ey, ez = _within(est, true)
    # the targets of issue 29: roll and pitch within 0.1° plus bias/g (bias 0.02 m/s²
    # here), yaw within 1° from 2 s of 0.5 m/s²
    assert math.hypot(ex, ey) <= math.radians(0.1) + math.atan2(0.02, cal.G)
    assert abs(ez) <= math.radians(1.0)
    assert est.still.count == pytest.approx(10.0 * rate, rel=0.05)
    assert est.forward.start == pytest.approx(10.0, abs=0.3)
    assert est.forward_acceleration == pytest.approx(0.5, abs=0.02)
    assert est.turn_axis_error < math.radians(1.0)


def test_the_stated_noise_is_honest_both_ways():
    """
    Over many seeded runs, the errors are within the stated noise part, and not all far within.

    No accelerometer bias, and none allowed for: the stated uncertainty is its noise part
    alone. With :data:`SIGMAS` standard deviations an error beyond it is rare; and a
    statement too wide (hardly an error beyond a third of it) is as wrong as one too
    narrow. Under issue 29's conditions (10 s still at 100 Hz, 200 µg/√Hz; 2 s of
    0.5 m/s² forward) the noise part is within 0.1° of tilt and 1° of yaw.
    """
    true = _mount(MOUNTS['arbitrary-1'])
    ratios, beyond = [], 0
    runs = 40
    for seed in range(100, 100 + runs):
        est = cal.estimate(*_arrays(syn.samples(true, accel_bias=0.0, seed=seed)),
                           accel_bias=0.0)
        assert est.uncertainty == est.noise
        assert max(est.noise[:2]) < math.radians(0.1), est.noise
        assert est.noise[2] < math.radians(1.0), est.noise
        for e, u in zip(_error(est.quaternion, true), est.noise):
            ratios.append(abs(e) / u)
            beyond += abs(e) > u
    assert beyond <= 0.05 * len(ratios), sorted(ratios)[-10:]
    # a third of it is one standard deviation: about a third of the errors exceed it
    assert sum(r > 1 / 3 for r in ratios) >= 0.15 * len(ratios), sorted(ratios)[-10:]


def test_the_gyro_bias_is_the_still_mean():
    true = _mount(MOUNTS['arbitrary-1'])
    data = syn.samples(true, gyro_bias=0.01, seed=4)
    est = cal.estimate(*_arrays(data))
    _, w, _ = _arrays(data[:900])
    assert numpy.allclose(est.gyro_bias, w.mean(axis=0), atol=2e-4)
    assert numpy.linalg.norm(est.gyro_bias) == pytest.approx(0.01, abs=1e-3)


def test_without_forward_motion_the_yaw_is_not_observable_and_not_invented():
    true = _mount((20.0, -10.0, 75.0))
    est = cal.estimate(*_arrays(syn.samples(true, forward=0.0, seed=5)))
    assert not est.yaw_observable and est.forward is None
    assert est.euler[2] == 0.0 and est.uncertainty[2] is None
    # roll and pitch are those of the mount: the yaw does not change gravity's direction
    level = _mount((20.0, -10.0, 0.0))
    ex, ey, _ = _error(est.quaternion, level)
    assert abs(ex) <= est.uncertainty[0] and abs(ey) <= est.uncertainty[1]


def test_a_push_before_the_longest_rest_is_found_after_the_first_rest():
    # stand 3 s, push, cruise, turn, then stand 20 s: the still segment is the last rest,
    # the push follows the first one
    true = _mount(MOUNTS['arbitrary-1'])
    data = syn.samples(true, still=3.0, seed=18)
    t_end = data[-1][0]
    standing = data[:300] * 7   # the first 3 s again and again: 21 s of standing
    rest = [(t_end + (i + 1) / 100.0, w, a) for i, (_, w, a) in enumerate(standing)]
    est = cal.estimate(*_arrays(data + rest))
    assert est.still.start > 5.0
    assert est.forward is not None and est.forward.start == pytest.approx(3.0, abs=0.3)
    _within(est, true)


@pytest.mark.parametrize('still, forward, accel', [(3.0, 4.0, 0.25), (2.0, 3.0, 0.3)])
def test_a_steady_push_longer_than_the_rest_is_not_taken_for_it(still, forward, accel):
    # a velocity ramp is a constant acceleration: as quiet as standing, with a mean of its
    # own, here longer than the rest before it (taken for the rest, it gave a yaw 180° off
    # and a tilt of atan(a / g)); the rests are the mean that standing and cruising share
    true = _mount(MOUNTS['arbitrary-1'])
    est = cal.estimate(*_arrays(syn.samples(true, still=still, forward=forward, accel=accel,
                                            turn=0.0, seed=22)))
    # (the rest before the push, or the cruise and the stop after it: both read gravity
    # alone)
    assert est.still.end <= still + 0.3 or est.still.start >= still + forward - 0.3
    assert est.forward.start == pytest.approx(still, abs=0.3)
    assert est.forward_acceleration == pytest.approx(accel, abs=0.02)
    _within(est, true)


def test_a_push_before_any_rest_leaves_the_yaw_unobservable():
    # the recording starts while speeding up, for less than a still segment takes: the
    # still segment is the rest at the end, and no push follows a rest
    true = _mount(MOUNTS['arbitrary-1'])
    est = cal.estimate(*_arrays(syn.samples(true, still=0.0, forward=1.5, seed=23)))
    assert est.still.start > 5.0 and not est.yaw_observable
    # (taken for the rest, the push gave a tilt of 2.9° and a yaw 180° off)
    ex, ey, _ = _error(est.quaternion, _mount((12.5, -7.0, 0.0)))
    assert abs(ex) <= est.uncertainty[0] and abs(ey) <= est.uncertainty[1]


@pytest.mark.parametrize('still, forward, accel, turn, given', [
    # the push outlasts the rests before and after it together
    (2.5, 10.0, 0.25, 0.0, (0.0, 2.49)),
    (2.5, 8.0, 0.3, 0.0, (0.0, 2.49)),
    # standing for less than a still segment takes, then a long push
    (1.5, 10.0, 0.25, 0.0, (11.5, 14.49)),
    # and no rest as long as a still segment after it either (cruise 1 s, turn, stand 2 s)
    (1.9, 10.0, 0.25, 3.0, None),
    # the recording starts with a push as long as a still segment
    (0.0, 2.0, 0.5, 0.0, (2.0, 4.99)),
])
def test_a_steady_push_that_could_be_the_rest_is_refused_unless_still_is_given(
        still, forward, accel, turn, given):
    # a steady push is as quiet as standing: when the quiet stretch with the most time and
    # the first one are two means apart horizontally, either could be the rest (taken for
    # the rest, the push of the first case gave a mount 179.8° off, the yaw "observable"
    # within ±0.63°, exit 0), so it is refused in one line naming the way out
    true = _mount(MOUNTS['arbitrary-1'])
    arrays = _arrays(syn.samples(true, still=still, forward=forward, accel=accel, turn=turn,
                                 seed=22))
    with pytest.raises(cal.CalibrationError) as caught:
        cal.estimate(*arrays)
    text = str(caught.value)
    assert text.startswith('which quiet stretch is the robot standing is ambiguous: '), text
    assert text.endswith(': give the still segment with --still START END'), text
    assert '\n' not in text
    # the push is one of the two stretches it names (by time, to a window)
    pushed = text.split(': ')[1].split(' are both')[0].split(' and ')
    assert any(abs(float(p.split(' s to ')[0]) - still) <= cal.WINDOW for p in pushed), text
    if given is None:   # (no stretch of 2 s standing in these data)
        return
    # given by time, the rest is taken: the first one (the push follows it), or with none
    # as long as a still segment before the push, the stand after it (cruise, then stop;
    # no push follows it)
    est = cal.estimate(*arrays, still=given)
    if given[0] < still:
        assert est.forward.start == pytest.approx(still, abs=0.3)
        _within(est, true)
    else:
        assert not est.yaw_observable
        ex, ey, _ = _error(est.quaternion, _mount((12.5, -7.0, 0.0)))
        assert abs(ex) <= est.uncertainty[0] and abs(ey) <= est.uncertainty[1]


@pytest.mark.parametrize('forward', [2.0, 0.0])
def test_a_vertical_imu_is_within_its_uncertainty_about_the_robot_axes(forward):
    # pitch 90°: roll and yaw are one Euler angle, the tilt about x and y is still known
    true = _mount((0.0, 90.0, 30.0))
    est = cal.estimate(*_arrays(syn.samples(true, forward=forward, seed=19)))
    assert abs(math.degrees(est.euler[1]) - 90.0) < 1.0
    if forward:
        _within(est, true)
    else:   # the yaw taken as 0: the robot's up axis, seen from the sensor, is still right
        up_est = rot.rotate(rot.conjugate(est.quaternion), (0.0, 0.0, 1.0))
        up_true = rot.rotate(rot.conjugate(true), (0.0, 0.0, 1.0))
        tilt = math.acos(min(1.0, sum(a * b for a, b in zip(up_est, up_true))))
        assert tilt <= math.hypot(est.uncertainty[0], est.uncertainty[1])
    text = cli.report(est, '/imu', 'bag', 'base_link', 'imu_link', 'imu0', 'imu/data')
    assert 'about base_link x, y, z' in text


def test_the_segments_can_be_given_by_time():
    true = _mount(MOUNTS['arbitrary-2'])
    arrays = _arrays(syn.samples(true, seed=6))
    est = cal.estimate(*arrays, still=(1.0, 9.0), forward=(10.0, 12.0))
    assert est.still.start == pytest.approx(1.0, abs=0.01)
    assert est.forward.end == pytest.approx(12.0, abs=0.01)
    _within(est, true)
    # the shortest taken: as long as the search takes them
    least = cal.estimate(*arrays, still=(3.0, 3.0 + cal.MIN_STILL),
                         forward=(10.0, 10.0 + cal.MIN_FORWARD))
    assert least.still.count == 201 and least.forward.count == 51
    _within(least, true)


@pytest.mark.parametrize('kwargs, text', [
    (dict(forward=(1.0, 3.0)), 'no motion in forward 1 3: the horizontal acceleration there'),
    (dict(still=(100.0, 200.0)), 'still 100 200 holds 0 samples (the data run from 0 to'),
    (dict(still=(13.0, 16.0)), 'still 13 16 is not still: turning at '),
    (dict(still=(0.0, 5.0), accel_noise=1e5), 'still 0 5 is not still: accelerometer spread'),
    (dict(still=(0.0, 1.99)), 'still 0 1.99 is 1.99 s long: a still segment is at least 2 s'),
    (dict(forward=(10.0, 10.49)), 'forward 10 10.49 is 0.49 s long: a forward segment is at '
     'least 0.5 s'),
])
def test_given_segments_that_cannot_serve_are_refused(kwargs, text):
    noise = kwargs.pop('accel_noise', 200.0)
    arrays = _arrays(syn.samples(_mount((0.0, 0.0, 0.0)), seed=7, accel_noise=noise))
    with pytest.raises(cal.CalibrationError) as caught:
        cal.estimate(*arrays, **kwargs)
    assert str(caught.value).startswith(text)


@pytest.mark.parametrize('name, span, short', [
    # END - START in floating point is a little under the least: 0.49999999999999994
    ('forward', (0.2, 0.7), False), ('still', (0.3, 2.3), False),
    ('still', (2.1, 4.1), False),
    # and just too short, by 0.1 ms
    ('forward', (0.2, 0.6999), True), ('still', (0.3, 2.2999), True),
])
def test_a_segment_as_long_as_the_least_is_taken_whatever_the_rounding(name, span, short):
    least = {'still': cal.MIN_STILL, 'forward': cal.MIN_FORWARD}[name]
    assert span[1] - span[0] < least
    problem = cal.span_problem(name, span)
    if short:
        assert problem == (f'{span[0]:g} {span[1]:g} is {span[1] - span[0]:g} s long: a '
                           f'{name} segment is at least {least:g} s (as the search takes one)')
    else:
        assert problem == ''


def test_a_segment_as_long_as_the_least_is_taken_on_the_command_line(bag):
    # (both were "0.2 0.7 is 0.5 s long: a forward segment is at least 0.5 s", exit 2)
    still = _run('--bag', bag, '--still', '0.3', '2.3')
    assert (still.returncode, still.stderr) == (0, '')
    assert 'still: 0.30 s to 2.30 s (201 samples)' in still.stdout
    forward = _run('--bag', bag, '--forward', '0.2', '0.7')   # taken, and standing there
    assert (forward.returncode, forward.stdout) == (1, '')
    assert forward.stderr.startswith('orientation-calibrate: error: no motion in forward 0.2 '
                                     '0.7: '), forward.stderr
    short = _run('--bag', bag, '--still', '0.3', '2.2999')
    assert short.returncode == 2 and short.stderr.startswith(
        'orientation-calibrate: error: argument --still: 0.3 2.2999 is 1.9999 s long: '), \
        short.stderr


def test_never_still_is_refused():
    rng = numpy.random.default_rng(8)
    t = numpy.arange(2000) / 100.0
    accel = numpy.array([0.0, 0.0, cal.G]) + rng.normal(0.0, 1.0, (2000, 3))
    gyro = rng.normal(0.0, 0.3, (2000, 3))
    with pytest.raises(cal.CalibrationError, match='^never still: no 2 s without motion'):
        cal.estimate(t, gyro, accel)


def test_an_accelerometer_in_g_is_refused():
    t, w, a = _arrays(syn.samples(_mount((0.0, 0.0, 0.0)), seed=9))
    with pytest.raises(cal.CalibrationError, match='reads 1 m/s² while still.*is it in g'):
        cal.estimate(t, w, a / cal.G)


def test_the_bias_tilt_is_the_stated_assumption():
    true = _mount((0.0, 0.0, 0.0))
    data = syn.samples(true, accel_bias=0.0, seed=10)
    for bound in (0.05, 0.2):
        est = cal.estimate(*_arrays(data), accel_bias=bound)
        assert est.bias_tilt == pytest.approx(math.atan2(bound, cal.G), rel=1e-3)
        assert est.uncertainty[0] == pytest.approx(est.noise[0] + est.bias_tilt)


# ------------------------------------------------------------- the mount put into a stream

def _stream_mount(est):
    qw, qx, qy, qz = est.quaternion
    values = {spec.name: spec.default for spec in STREAM_PARAMETERS}
    values.update({'type': 'imu', 'input': 'imu/data_raw', 'output': 'imu/data',
                   'frame_id': 'base_link', 'mount.rotation': [qx, qy, qz, qw]})
    return parse_stream('imu0', values).mount


@pytest.mark.parametrize('name', MOUNTS)
def test_the_recovered_mount_makes_the_robot_level_and_heading_forward(name):
    data = syn.samples(_mount(MOUNTS[name]), seed=11)
    est = cal.estimate(*_arrays(data))
    mount = _stream_mount(est)
    unknown = (-1.0,) + (0.0,) * 8

    def reframed(w, a):
        imu = reframe.ImuData((0.0, 0.0, 0.0, 0.0), unknown, w, (0.0,) * 9, a, (0.0,) * 9)
        out, _ = reframe.reframe_imu(imu, mount, Settings())
        return numpy.array(out.linear_acceleration)

    t, w, a = _arrays(data)
    still = numpy.mean([reframed(wi, ai) for wi, ai in zip(w[:1000], a[:1000])], axis=0)
    push = numpy.mean([reframed(wi, ai) for wi, ai in zip(w[1000:1200], a[1000:1200])],
                      axis=0) - still
    # level: gravity's reaction straight up in base_link, within the stated tilt
    tilt = math.atan2(math.hypot(still[0], still[1]), still[2])
    assert tilt <= math.hypot(est.uncertainty[0], est.uncertainty[1])
    # heading forward: the push along +x, within the stated yaw
    assert push[0] > 0.45
    assert abs(math.atan2(push[1], push[0])) <= est.uncertainty[2]


# ------------------------------------------------------------------- Imu bytes of a bag

@pytest.mark.parametrize('frame_id', ['', 'i', 'imu', 'imu_lin', 'imu_link', 'a_longer_frame'])
@pytest.mark.parametrize('little_endian', [True, False])
def test_the_imu_reader_reads_what_rosbags_writes(frame_id, little_endian):
    from rosbags.typesys import get_typestore, Stores
    store = get_typestore(Stores.ROS2_JAZZY)
    types = store.types
    msg = types['sensor_msgs/msg/Imu'](
        types['std_msgs/msg/Header'](types['builtin_interfaces/msg/Time'](12, 345678901),
                                     frame_id),
        types['geometry_msgs/msg/Quaternion'](0.1, 0.2, 0.3, 0.9), numpy.arange(9.0),
        types['geometry_msgs/msg/Vector3'](1.5, -2.5, 3.5), numpy.arange(9.0) + 10,
        types['geometry_msgs/msg/Vector3'](-0.25, 0.5, 9.75), numpy.arange(9.0) + 20)
    raw = store.serialize_cdr(msg, 'sensor_msgs/msg/Imu', little_endian=little_endian)
    stamp, w, a, frame = imu_sample(raw)
    assert stamp == 12 + 345678901e-9
    assert w == (1.5, -2.5, 3.5) and a == (-0.25, 0.5, 9.75) and frame == frame_id
    with pytest.raises(ImuCdrError, match='too few'):
        imu_sample(raw[:-1])
    with pytest.raises(ImuCdrError, match='not plain CDR'):
        imu_sample(b'\x00\x03\x00\x00' + bytes(raw[4:]))


# ------------------------------------------------------------------ the console script

def _bag(tmp_path, name, rpy, storage='sqlite3', **kwargs):
    path = tmp_path / name
    syn.write_bag(path, syn.samples(_mount(rpy), **kwargs), storage=storage)
    return path


@pytest.fixture(scope='module')
def bag(tmp_path_factory):
    """Return the bag the tests only read: 90° yaw, sqlite3, named bag in a folder of its own."""
    return _bag(tmp_path_factory.mktemp('calibrate'), 'bag', MOUNTS['yaw-90'], seed=15)


def _in_process(main, args, cwd=None):
    """
    Return what ``main(args)`` gives, run in this process, as a finished command's result.

    stdout and stderr are captured, a SystemExit (argparse: 2, --help: 0) is the exit code,
    and ``cwd`` is the working directory meanwhile. The signal handlers and mask are put
    back after (synthetic_imu_bag.py's main installs its Ctrl-C handler first), as are the
    working directory and sys.stdout and sys.stderr.
    """
    args = [str(a) for a in args]
    handlers = {sig: signal.getsignal(sig) for sig in SIGNALS}
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, [])
    out, err = io.StringIO(), io.StringIO()
    try:
        with contextlib.chdir(cwd or os.getcwd()), contextlib.redirect_stdout(out), \
                contextlib.redirect_stderr(err):
            try:
                code = main(args)
            except SystemExit as end:
                code = 0 if end.code is None else end.code
    finally:
        for sig, handler in handlers.items():
            signal.signal(sig, handler)
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
    return subprocess.CompletedProcess(args, code, out.getvalue(), err.getvalue())


def _run(*args, cwd=None):
    """Return what ``orientation-calibrate ARGS`` gives, its main function run in this process."""
    return _in_process(cli.main, args, cwd)


def _script(*args, cwd=None, **kwargs):
    """Return what the installed ``orientation-calibrate ARGS`` gives, run as a shell runs it."""
    return subprocess.run(['orientation-calibrate', *map(str, args)], text=True, timeout=120,
                          cwd=cwd, **(kwargs or {'capture_output': True}))


@pytest.mark.parametrize('storage', ['sqlite3', 'mcap'])
def test_a_bag_read_back_through_the_tool_gives_the_mount(tmp_path, storage):
    rpy = MOUNTS['arbitrary-3']
    bag = _bag(tmp_path, 'run', rpy, storage, rate=200.0, seed=12)
    out = _run('--bag', bag, '--json')
    assert out.returncode == 0, out.stderr
    assert out.stderr == ''
    result = json.loads(out.stdout)
    x, y, z, w = result['quaternion_xyzw']
    error = _error((w, x, y, z), _mount(rpy))
    u = [math.radians(v) for v in result['uncertainty_deg']]
    assert all(abs(e) <= b for e, b in zip(error, u)), (error, u)
    assert result['topic'] == '/imu/data_raw' and result['sensor_frame'] == 'imu_link'
    assert result['count'] == 18 * 200
    if storage == 'mcap':   # the bare .mcap file, without the folder's metadata.yaml
        bare = tmp_path / 'bare.mcap'
        bare.write_bytes(next(bag.glob('*.mcap')).read_bytes())
        again = _run('--bag', bare, '--json')
        assert again.returncode == 0, again.stderr
        assert json.loads(again.stdout)['quaternion_xyzw'] == result['quaternion_xyzw']


def test_the_printed_stream_block_is_a_valid_stream_configuration(bag):
    out = _run('--bag', bag, '--frame', 'base_footprint', '--stream', 'imu1')
    assert out.returncode == 0, out.stderr
    text = out.stdout
    block = text[text.index('/**:'):text.index('URDF:')]
    params = yaml.safe_load(block)['/**']['ros__parameters']
    assert params['streams'] == ['imu1']
    values = {spec.name: spec.default for spec in STREAM_PARAMETERS}
    for key, value in params['imu1'].items():
        if key == 'mount':
            values.update({f'mount.{k}': v for k, v in value.items()})
        else:
            values[key] = value
    config = parse_stream('imu1', values)
    assert config.frame_id == 'base_footprint' and config.input == '/imu/data_raw'
    assert rot.angular_distance(config.mount.body, _mount(MOUNTS['yaw-90'])) < math.radians(1)
    assert '<origin xyz="0 0 0" rpy="' in text and '--frame-id base_footprint' in text
    # the URDF rpy and the quaternion are one rotation
    rpy = [float(v) for v in text.split('rpy="')[1].split('"')[0].split()]
    assert rot.angular_distance(rot.euler_to_quaternion(rpy, 'xyz'), config.mount.body) < 1e-8


def test_an_ambiguous_rest_is_exit_1_and_still_given_resolves_it(tmp_path):
    # the push outlasts the rests: which quiet stretch is standing, the tool cannot tell
    bag = _bag(tmp_path, 'bag', MOUNTS['arbitrary-1'], still=2.5, forward=10.0, accel=0.25,
               turn=0.0, seed=22)
    out = _run('--bag', bag)
    assert (out.returncode, out.stdout) == (1, ''), out.stderr
    assert out.stderr == ('orientation-calibrate: error: which quiet stretch is the robot '
                          'standing is ambiguous: 0.00 s to 2.49 s and 2.50 s to 12.49 s are '
                          'both quiet, their means 0.25 m/s² apart horizontally (one may be a '
                          'steady push, as quiet as standing): give the still segment with '
                          '--still START END\n')
    given = _run('--bag', bag, '--still', '0', '2.49', '--json')
    assert given.returncode == 0, given.stderr
    result = json.loads(given.stdout)
    x, y, z, w = result['quaternion_xyzw']
    error = _error((w, x, y, z), _mount(MOUNTS['arbitrary-1']))
    assert result['yaw_observable'] and result['forward_s'][0] == pytest.approx(2.5, abs=0.3)
    assert all(abs(e) <= math.radians(u) for e, u in zip(error, result['uncertainty_deg']))


def _three_ways(text):
    """Return the stream block (YAML), the URDF joint (XML) and the tf line's words."""
    import shlex
    import xml.etree.ElementTree as ET
    block = yaml.safe_load(text[text.index('/**:'):text.index('URDF:')])
    joint = ET.fromstring(text[text.index('URDF:\n') + 6:text.index('static transform')])
    return block, joint, shlex.split(text.splitlines()[-1], comments=True)


def test_no_forward_motion_is_said_in_the_output(tmp_path):
    bag = _bag(tmp_path, 'run', (0.0, 90.0 - 30.0, 0.0), forward=0.0, seed=14)
    out = _run('--bag', bag)
    assert out.returncode == 0, out.stderr
    assert 'forward: none found after the still segment: the yaw is not observable' in out.stdout
    assert ', not observable (yaw set to 0)' in out.stdout
    # each of the three ways to give the mount says so itself, for whoever copies only it,
    # and still reads as the same mount
    text = out.stdout
    comment = 'yaw assumed 0, not measured (no forward push in the data)'
    block = text[text.index('/**:'):text.index('URDF:')]
    assert f'      mount:\n        # {comment}\n        representation: quaternion\n' in block
    assert f'    <child link="imu_link"/>\n    <!-- {comment} -->\n    <origin ' in text
    assert text.splitlines()[-1].endswith(f' --child-frame-id imu_link   # {comment}')
    measured = _run('--bag', _bag(tmp_path, 'pushed', (0.0, 90.0 - 30.0, 0.0), seed=14)).stdout
    assert comment not in measured and '#' not in measured.splitlines()[-1]
    (params, joint, words), (params_m, joint_m, words_m) = map(_three_ways, (text, measured))
    mount = params['/**']['ros__parameters']['imu0']['mount']
    assert mount.keys() == params_m['/**']['ros__parameters']['imu0']['mount'].keys()
    assert mount['rotation'] == [float(w) for w in words[5:12:2]] and len(words) == 16
    assert [e.tag for e in joint] == [e.tag for e in joint_m] == ['parent', 'child', 'origin']
    assert [w for w in words if w.startswith('--')] == [w for w in words_m if w.startswith('--')]


def _write_stamped(path, data, stamped):
    """Write ``data`` on /imu, header.stamp 0 where ``stamped(i)`` is False; receive times."""
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import get_typestore, Stores
    store = get_typestore(Stores.ROS2_JAZZY)
    types = store.types
    imu, vector = types['sensor_msgs/msg/Imu'], types['geometry_msgs/msg/Vector3']
    header, stamp = types['std_msgs/msg/Header'], types['builtin_interfaces/msg/Time']
    quaternion = types['geometry_msgs/msg/Quaternion']
    zero9 = numpy.zeros(9)
    with Writer(path, version=9) as writer:
        connection = writer.add_connection('/imu', imu.__msgtype__, typestore=store)
        for i, (t, w, a) in enumerate(data):
            ns = int(1.7e18) + int(round(t * 1e9)) if stamped(i) else 0
            msg = imu(header(stamp(*divmod(ns, 1_000_000_000)), 'imu_link'),
                      quaternion(0.0, 0.0, 0.0, 1.0), zero9, vector(*w), zero9, vector(*a),
                      zero9)
            # received later than stamped, and on a clock of its own
            writer.write(connection, int(5e18) + int(round(t * 1.001e9)),
                         store.serialize_cdr(msg, imu.__msgtype__))


def test_messages_without_a_stamp_are_timed_by_the_bag(tmp_path):
    # a driver that leaves header.stamp at 0: the bag's receive times are used, and said
    rpy = MOUNTS['arbitrary-2']
    data = syn.samples(_mount(rpy), seed=20)
    _write_stamped(tmp_path / 'bag', data, lambda i: False)
    text = _run('--bag', tmp_path / 'bag')
    assert text.returncode == 0, text.stderr
    assert text.stdout.splitlines()[0].endswith(
        ', frame imu_link, timed when received (header.stamp is 0 in every message)')
    out = _run('--bag', tmp_path / 'bag', '--json')
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert result['clock'] == 'receive time'
    assert result['duration_s'] == pytest.approx(17.99 * 1.001, abs=1e-6)
    x, y, z, w = result['quaternion_xyzw']
    error = _error((w, x, y, z), _mount(rpy))
    assert all(abs(e) <= math.radians(b) for e, b in zip(error, result['uncertainty_deg']))


def test_stamps_of_0_in_some_messages_only_are_refused(tmp_path):
    # one clock for the topic: a mix of stamps and zeros is not timed message by message
    data = syn.samples(_mount(MOUNTS['arbitrary-2']), seed=20)
    _write_stamped(tmp_path / 'bag', data, lambda i: i % 3 != 0)
    out = _run('--bag', tmp_path / 'bag')
    assert (out.returncode, out.stdout) == (1, '')
    assert out.stderr == ('orientation-calibrate: error: topic /imu: 600 of 1800 messages have '
                          'header.stamp 0 and the others a time: one clock cannot time them '
                          "all (fix the driver's stamps, or record a topic whose stamps are "
                          'all set)\n')
    _write_stamped(tmp_path / 'stamped', data, lambda i: True)
    result = json.loads(_run('--bag', tmp_path / 'stamped', '--json').stdout)
    assert result['clock'] == 'header.stamp' and result['duration_s'] == pytest.approx(17.99)


@pytest.mark.parametrize('duration, messages, words', [
    (30.0, 0, 'for 30 s'), (0.0, 0, 'until Ctrl-C'), (0.0, 500, 'for 500 messages'),
    (2.5, 500, 'for 2.5 s or for 500 messages')])
def test_how_long_live_records_is_said_in_words(duration, messages, words):
    assert cli.recording_span(duration, messages) == words


def test_a_truncated_message_is_named_with_its_index(tmp_path, bag):
    import sqlite3
    bag = Path(shutil.copytree(bag, tmp_path / 'bag'))
    db = next(bag.glob('*.db3'))
    with sqlite3.connect(db) as connection:
        ids = [row[0] for row in connection.execute('SELECT id FROM messages ORDER BY '
                                                    'timestamp')]
        connection.execute('UPDATE messages SET data=substr(data,1,40) WHERE id=?', (ids[7],))
    connection.close()
    out = _run('--bag', 'bag', cwd=tmp_path)
    assert (out.returncode, out.stdout) == (1, ''), out.stderr
    assert out.stderr.startswith("orientation-calibrate: error: message 7 of topic "
                                 "'/imu/data_raw' in bag 'bag' is not a sensor_msgs/msg/Imu: "
                                 '40 bytes are too few'), out.stderr
    assert out.stderr.count('\n') == 1 and 'Traceback' not in out.stderr


def test_without_rosbags_reading_a_bag_says_how_to_install_it(bag, monkeypatch):
    # as if rosbags were not installed: every import of it or of its modules fails
    for name in ['rosbags'] + [n for n in sys.modules if n.startswith('rosbags.')]:
        monkeypatch.setitem(sys.modules, name, None)
    out = _run('--bag', bag)
    assert (out.returncode, out.stdout) == (1, ''), out.stderr
    assert out.stderr == ('orientation-calibrate: error: reading a bag needs the rosbags '
                          'package, which is not installed: ' + cli.INSTALL_ROSBAGS + '\n')
    assert 'python3-rosbags-pip' in out.stderr and 'pip install rosbags' in out.stderr


def test_help_is_exit_0():
    out = _run('--help')
    assert out.returncode == 0 and '--bag PATH' in out.stdout and '--live TOPIC' in out.stdout
    assert out.stderr == ''


@pytest.mark.parametrize('args, code', [
    (['--bag', 'bag', '--json'], 0), (['--bag', 'nowhere'], 1), (['--bag', 'bag', '--bagg'], 2)])
def test_the_installed_script_ends_as_its_main_function_returns(bag, args, code):
    # what the tests here run in this process (the source tree's package) is what a shell
    # gets from the installed script (after a change, once rebuilt: make test builds first)
    shell = _script(*args, cwd=bag.parent)
    assert shell.returncode == code, shell.stderr
    assert 'Traceback' not in shell.stderr and shell.stderr.count('\n') == (code != 0)
    inside = _run(*args, cwd=bag.parent)
    assert (inside.returncode, inside.stdout, inside.stderr) == (
        shell.returncode, shell.stdout, shell.stderr)


def test_a_reader_that_stopped_ends_the_installed_script_quietly(bag):
    # `orientation-calibrate --bag bag | head -1`: the reader's end of the pipe is closed
    # before anything is written, so the write fails every time, not by chance
    read, write = os.pipe()
    os.close(read)
    try:
        out = _script('--bag', bag, stdout=write, stderr=subprocess.PIPE)
    finally:
        os.close(write)
    assert (out.returncode, out.stderr) == (BROKEN_PIPE, '')


def _write_other_bag(path, topics):
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import get_typestore, Stores
    store = get_typestore(Stores.ROS2_JAZZY)
    vector = store.types['geometry_msgs/msg/Vector3']
    with Writer(path, version=9) as writer:
        for topic, msgtype, count in topics:
            connection = writer.add_connection(topic, msgtype, typestore=store)
            for i in range(count):
                writer.write(connection, i, store.serialize_cdr(vector(1.0, 2.0, 3.0),
                                                                msgtype))


@pytest.mark.parametrize('make, args, text', [
    (None, ['--bag', 'nowhere'], "bag 'nowhere': no such file or folder"),
    ('empty', ['--bag', 'bag'], "bag 'bag' is empty: it holds no messages"),
    ('vector', ['--bag', 'bag'], "bag 'bag' has no sensor_msgs/msg/Imu topic (it has /v "
     '(geometry_msgs/msg/Vector3))'),
    ('vector', ['--bag', 'bag', '--topic', '/v'],
     "topic '/v' is geometry_msgs/msg/Vector3, not sensor_msgs/msg/Imu"),
    ('imu', ['--bag', 'bag', '--topic', '/imu'],
     "bag 'bag' has no topic '/imu' (it has /imu/data_raw)"),
    ('never-still', ['--bag', 'bag'], 'never still: no 2 s without motion'),
    ('imu', ['--bag', 'bag', '--forward', '1', '3'], 'no motion in forward 1 3'),
    ('not-a-bag', ['--bag', 'bag'], "bag 'bag' cannot be read: "),
    # a folder without metadata.yaml: what is missing, in the user's terms (rosbags said
    # "Expected metadata file 'bag' does not exist.")
    ('folder', ['--bag', 'bag'], "bag 'bag' cannot be read: it has no metadata.yaml and no "
     '.db3 or .mcap file: it is not a bag (a folder written by ros2 bag record has '
     'metadata.yaml beside its data)\n'),
    ('no-metadata', ['--bag', 'bag'], "bag 'bag' cannot be read: it has no metadata.yaml "
     'beside bag.db3 (a folder written by ros2 bag record has one; was the recording '
     'interrupted? ros2 bag reindex bag writes it again)\n'),
    ('no-metadata-mcap', ['--bag', 'bag'], "bag 'bag' cannot be read: it has no metadata.yaml "
     'beside bag.mcap (a folder written by ros2 bag record has one; was the recording '
     'interrupted? give the file itself (--bag bag/bag.mcap), or ros2 bag reindex bag writes '
     'it again)\n'),
])
def test_data_that_cannot_give_the_mount_is_one_line_and_exit_1(request, tmp_path, make, args,
                                                                text):
    cwd = tmp_path
    bag = tmp_path / 'bag'
    if make == 'empty':
        _write_other_bag(bag, [('/imu/data_raw', 'sensor_msgs/msg/Imu', 0)])
    elif make == 'vector':
        _write_other_bag(bag, [('/v', 'geometry_msgs/msg/Vector3', 3)])
    elif make == 'imu':   # read only: the module's bag
        cwd = request.getfixturevalue('bag').parent
    elif make == 'never-still':
        _bag(tmp_path, 'bag', (0.0, 0.0, 0.0), seed=16, accel_noise=100000.0)
    elif make == 'not-a-bag':
        bag.mkdir()
        (bag / 'metadata.yaml').write_text('not: a bag\n')
    elif make == 'folder':
        bag.mkdir()
        (bag / 'notes.txt').write_text('not a bag\n')
    elif make == 'no-metadata':
        shutil.copytree(request.getfixturevalue('bag'), bag)
        (bag / 'metadata.yaml').unlink()
    elif make == 'no-metadata-mcap':
        _bag(tmp_path, 'bag', (0.0, 0.0, 0.0), 'mcap', seed=15)
        (bag / 'metadata.yaml').unlink()
    out = _run(*args, cwd=cwd)
    assert out.returncode == 1, (out.stdout, out.stderr)
    assert out.stdout == ''
    assert out.stderr.startswith(f'orientation-calibrate: error: {text}'), out.stderr
    assert out.stderr.count('\n') == 1 and 'Traceback' not in out.stderr
    if make in ('folder', 'no-metadata-mcap'):   # the file it names is the one to give
        again = _run('--bag', 'bag/bag.mcap', cwd=tmp_path)
        assert again.returncode == (0 if make == 'no-metadata-mcap' else 1), again.stderr


@pytest.mark.parametrize('args, text', [
    ([], 'one of the arguments --bag --live is required'),
    (['--live', '/imu', '--topic', '/imu'], 'argument --topic: --live names the topic itself'),
    (['--live', '/imu', '--messages', '-3'], 'argument --messages: -3 is negative'),
    (['--bag', 'x', '--duration', '5'],
     'argument --duration: only with --live (a bag is read whole)'),
    (['--bag', 'x', '--messages', '0'],
     'argument --messages: only with --live (a bag is read whole)'),
    (['--bag', 'x', '--wait', '10'],
     'argument --wait: only with --live (a bag is read whole)'),
    (['--bag', 'x', '--still', '5', '3'],
     'argument --still: 5 3 is not START END with 0 <= START < END [s]'),
    (['--bag', 'x', '--forward', '1', 'soon'], "argument --forward: 'soon' is not a number"),
    # shorter than the search takes one: a few samples would give the mount (it took 2)
    (['--bag', 'x', '--still', '0', '0.01'], 'argument --still: 0 0.01 is 0.01 s long: a '
     'still segment is at least 2 s (as the search takes one) (see --help)\n'),
    (['--bag', 'x', '--forward', '10', '10.25'], 'argument --forward: 10 10.25 is 0.25 s '
     'long: a forward segment is at least 0.5 s (as the search takes one)'),
    (['--bag', 'x', '--frame', '/base_link'],
     "argument --frame: frame id '/base_link' must not start with '/'"),
    (['--bag', 'x', '--frame', 'base_link '],
     "argument --frame: frame id 'base_link ' must not start or end with whitespace"),
    (['--bag', 'x', '--sensor-frame', '/imu'],
     "argument --sensor-frame: frame id '/imu' must not start with '/'"),
    (['--bag', 'x', '--sensor-frame', ''], 'argument --sensor-frame: frame id must not be empty'),
    (['--bag', 'x', '--stream', 'imu-0'], "argument --stream: streams entry 'imu-0' is not a "
     'name (a letter, then letters, digits or _)'),
    (['--bag', 'x', '--stream', 'streams'],
     "argument --stream: streams entry 'streams' is the name of a node parameter"),
    (['--bag', 'x', '--output', ''], 'argument --output: the output topic must not be empty'),
    (['--bag', 'x', '--accel-bias', '-1'], "argument --accel-bias: '-1' is not a finite"),
    (['--bag', 'x', '--bagg'], "unrecognized option '--bagg' (did you mean '--bag'?)"),
])
def test_a_malformed_command_line_is_one_line_and_exit_2(args, text):
    out = _run(*args)
    assert out.returncode == 2, (out.stdout, out.stderr)
    assert out.stderr.startswith(f'orientation-calibrate: error: {text}'), out.stderr
    assert out.stderr.count('\n') == 1


@pytest.mark.parametrize('frame_id, args, text', [
    ('/imu_link', [], "topic /imu/data_raw: the messages' header.frame_id '/imu_link' must not "
     "start with '/' (tf2 refuses such frame ids; "),
    (' imu_link', [], "topic /imu/data_raw: the messages' header.frame_id ' imu_link' must not "
     'start or end with whitespace'),
    ('imu_link', ['--output', '/imu/data_raw'], 'the stream block would be refused by the '
     "node: imu0.output '/imu/data_raw' must differ from imu0.input"),
    ('imu_link', ['--sensor-frame', 'base_link'], "the sensor frame 'base_link' is the robot "
     'frame: give the IMU its own frame with --sensor-frame'),
])
def test_frames_and_the_stream_block_follow_the_node_rules(request, tmp_path, frame_id, args,
                                                           text):
    if frame_id == 'imu_link':   # the frame id bags are written with: the module's bag
        bag = request.getfixturevalue('bag')
    else:
        bag = tmp_path / 'bag'
        syn.write_bag(bag, syn.samples(_mount(MOUNTS['yaw-90']), seed=15), frame_id=frame_id)
    out = _run('--bag', bag, *args)
    assert (out.returncode, out.stdout) == (1, ''), out.stderr
    assert out.stderr.startswith(f'orientation-calibrate: error: {text}'), out.stderr
    assert out.stderr.count('\n') == 1


def test_the_static_transform_line_quotes_the_frames(bag):
    import shlex
    out = _run('--bag', bag, '--sensor-frame', "imu link's", '--frame', 'base;rm')
    assert out.returncode == 0, out.stderr
    line = out.stdout.splitlines()[-1]
    words = shlex.split(line)
    assert words[words.index('--frame-id') + 1] == 'base;rm'
    assert words[words.index('--child-frame-id') + 1] == "imu link's"
    assert words[-1] == "imu link's" and len(words) == 16, words


@pytest.mark.parametrize('frame, sensor_frame', [
    ('base & "body" <1>', "imu: #2 'a'"),   # XML's & " <, YAML's ': ' and ' #'
    ('yes', 'null'),                          # plain YAML would read a bool and a null
    ('base_link', 'imu\tlink'),              # a tab, which an XML attribute reads as a space
])
def test_the_urdf_and_the_stream_block_name_the_frames_exactly(bag, frame, sensor_frame):
    # frame ids tf2 takes may hold what XML and YAML give a meaning to: both still read back
    # as the frames given (and the static_transform_publisher line quotes them, above)
    import xml.etree.ElementTree as ET
    out = _run('--bag', bag, '--frame', frame, '--sensor-frame', sensor_frame)
    assert out.returncode == 0, out.stderr
    text = out.stdout
    joint = ET.fromstring(text[text.index('URDF:\n') + 6:text.index('static transform')])
    assert joint.get('name') == f'{sensor_frame}_joint'
    assert joint.find('parent').get('link') == frame
    assert joint.find('child').get('link') == sensor_frame
    block = yaml.safe_load(text[text.index('/**:'):text.index('URDF:')])
    assert block['/**']['ros__parameters']['imu0']['frame_id'] == frame
    # names that need nothing are printed as they are
    plain = _run('--bag', bag).stdout
    assert '      frame_id: base_link\n' in plain and '<child link="imu_link"/>' in plain


#: Names rcl's parameter parser would type if they stood plain (it reads y and n as bools,
#: and what C's strtol(text, 0) or strtod read whole as numbers), names plain YAML would
#: type, characters a YAML reader refuses raw (DEL, C1, a BOM), and one beyond U+FFFF.
TYPED_NAMES = ['y', 'n', 'Y', 'N', 'yes', 'on', 'inf', '-inf', 'nan', 'infinity', 'NaN',
               '1e3', '-1E5', '0x1p3', '0x10', '010', '08', '.5', 'null', '~',
               'a\x7fb', 'a\x85b', 'a\x9fb', '\ufeffimu', 'a: 😀', '😀 #1']


@pytest.mark.parametrize('name', TYPED_NAMES)
def test_the_stream_block_reads_back_as_the_node_reads_it(name):
    # the node reads a parameters file with rcl's parser, whose typing of plain scalars is
    # not PyYAML's: rules/parameters.file_entries reads as rcl does (the one home of that
    # rule); both must read the names back as the strings given
    from orientation_node.rules.parameters import file_entries
    est = _estimate()
    text = cli.report(est, name, 'bag', name, 'imu_link', 'imu0', name)
    block = text[text.index('/**:'):text.index('URDF:')]
    read = {key: value for _, key, value in file_entries(block)}
    assert read['imu0.input'] == read['imu0.output'] == read['imu0.frame_id'] == name, block
    # PyYAML, and libyaml (rcl's parser: it refuses a surrogate escape, which PyYAML reads)
    for loader in (yaml.SafeLoader, yaml.CSafeLoader):
        params = yaml.load(block, Loader=loader)['/**']['ros__parameters']['imu0']
        assert params['input'] == params['output'] == params['frame_id'] == name
    # readable: what is not printable is an escape, not the raw character
    assert all(c.isprintable() or c == '\n' for c in block), ascii(block)


@functools.cache
def _estimate():
    return cal.estimate(*_arrays(syn.samples(_mount(MOUNTS['yaw-90']), seed=15)))


def test_a_frame_rcl_would_type_is_quoted_in_the_printed_block(bag):
    # the command line as a user gives it: --frame y was printed plain, and the node
    # refused the block at start (frame_id must be a string, not a bool)
    from orientation_node.rules.parameters import file_entries
    out = _run('--bag', bag, '--frame', 'y', '--output', 'inf')
    assert out.returncode == 0, out.stderr
    block = out.stdout[out.stdout.index('/**:'):out.stdout.index('URDF:')]
    assert '      frame_id: "y"\n' in block and '      output: "inf"\n' in block
    read = {key: value for _, key, value in file_entries(block)}
    assert (read['imu0.frame_id'], read['imu0.output']) == ('y', 'inf')


def test_a_turn_axis_off_the_up_axis_is_warned_of(tmp_path, bag):
    # the robot stood on a slope of 2° (about its x) while still, then turned on level
    # ground: the up axis from gravity is off by more than the stated tilt
    slope = rot.axis_angle_to_quaternion((1.0, 0.0, 0.0), math.radians(2.0))
    data = [(t, w, rot.rotate(slope, a) if t < 9.995 else a)
            for t, w, a in syn.samples(_mount(MOUNTS['yaw-90']), seed=15)]
    syn.write_bag(tmp_path / 'bag', data)
    out = _run('--bag', tmp_path / 'bag')
    assert out.returncode == 0, out.stderr
    assert out.stderr.startswith('orientation-calibrate: warning: the turn axis is '), out.stderr
    assert out.stderr.count('\n') == 1 and 'may not have stood level' in out.stderr
    angle = float(out.stderr.split('the turn axis is ')[1].split('°')[0])
    assert angle == pytest.approx(2.0, abs=0.3)
    level = _run('--bag', bag)   # the same mount, level throughout
    assert (level.returncode, level.stderr) == (0, '')
    assert 'turning: the turn axis is' in level.stdout


def test_one_broken_pipe_helper_and_one_signal_tuple():
    # the converter and the calibrator share cli/args.py's helper, and the tools ros/stop.py's
    # signals: no copies of either
    import ast
    pkg = REPO / 'orientation_node' / 'orientation_node'
    catching, tuples = [], []
    for path in sorted(pkg.rglob('*.py')):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ExceptHandler) and 'BrokenPipeError' in ast.dump(node.type):
                catching.append(path.name)
            if isinstance(node, ast.Tuple) and {ast.unparse(e) for e in node.elts} == {
                    'signal.SIGINT', 'signal.SIGTERM'}:
                tuples.append(path.name)
    # (orientation-echo ends with 0 when its reader goes, a rule of its own)
    assert sorted(catching) == ['args.py', 'echo.py'] and tuples == ['stop.py'], \
        (catching, tuples)


def test_rosbags_is_not_called_pure_python():
    # rosbags needs apsw, lz4 and backports.zstd, which are compiled
    for path in (REPO / 'requirements.txt', REPO / 'docs' / 'calibration.md',
                 REPO / 'orientation_node' / 'orientation_node' / 'cli' / 'calibrate.py'):
        text = ' '.join(path.read_text().replace('#', ' ').split()).lower()
        assert 'pure python' not in text and 'pure-python' not in text, path


def test_the_text_report_and_the_json_agree():
    est = cal.estimate(*_arrays(syn.samples(_mount(MOUNTS['arbitrary-1']), seed=17)))
    text = cli.report(est, '/imu', 'bag', 'base_link', 'imu_link', 'imu0', 'imu/data')
    result = cli.as_json(est, '/imu', 'base_link', 'imu_link')
    line = next(x for x in text.splitlines() if x.startswith('  euler xyz'))
    shown = [float(v) for v in line.split(':')[1].split()]
    assert shown == pytest.approx(result['euler_xyz_deg'], abs=5e-4)


def test_the_script_is_installed_on_path_and_for_ros2_run():
    import shutil
    assert Path(shutil.which('orientation-calibrate')) == (
        REPO / 'install' / 'orientation_node' / 'bin' / 'orientation-calibrate')
    assert (REPO / 'install' / 'orientation_node' / 'lib' / 'orientation_node'
            / 'orientation-calibrate').exists()


# ------------------------------------------------------- tools/synthetic_imu_bag.py itself

def _tool(*args, cwd):
    """Return what ``python tools/synthetic_imu_bag.py ARGS`` gives, run as a shell runs it."""
    return subprocess.run([sys.executable, str(REPO / 'tools' / 'synthetic_imu_bag.py'),
                           *args], capture_output=True, text=True, timeout=120, cwd=cwd)


@pytest.mark.parametrize('args, code, text', [
    (['bag', '--rate', '0'], 2, "argument --rate: '0' is not a finite number of Hz > 0"),
    (['bag', '--rate', 'nan'], 2, "argument --rate: 'nan' is not a finite number of Hz > 0"),
    (['bag', '--still', '-1'], 2, "argument --still: '-1' is not a finite number of s >= 0"),
    (['bag', '--turn', 'inf'], 2, "argument --turn: 'inf' is not a finite number of s >= 0"),
    (['bag', '--accel', 'inf'], 2, "argument --accel: 'inf' is not a finite number of m/s²"),
    (['bag', '--accel-noise', '-5'], 2, "argument --accel-noise: '-5' is not a finite number"),
    (['bag', '--mount-rpy', '0', 'nan', '0'], 2,
     "argument --mount-rpy: 'nan' is not a finite number of degrees"),
    (['bag', '--rate', '1e-9'], 2, '--rate 1e-09 Hz gives no message in these 10 + 2 + 1 + 3 '
     '+ 2 s'),
    ([], 2, "give the bag's PATH or --publish, one of them"),
    (['bag', '--publish'], 2, "give the bag's PATH or --publish, one of them"),
    (['--publish', '--storage', 'mcap'], 2, 'argument --storage: only for a bag'),
    (['bag', '--wait', '3'], 2, 'argument --wait: only with --publish'),
    (['nowhere/bag'], 1, "nowhere/bag: folder 'nowhere' does not exist"),
])
def test_the_tool_refuses_what_gives_no_bag_in_one_line(tmp_path, args, code, text):
    # (--rate 0 was a ZeroDivisionError traceback)
    out = _in_process(syn.main, args, cwd=tmp_path)
    assert (out.returncode, out.stdout) == (code, ''), out.stderr
    assert out.stderr.startswith(f'synthetic_imu_bag.py: error: {text}'), out.stderr
    assert out.stderr.count('\n') == 1
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize('args, text', [
    (['--rate', '1e9'], '--rate 1e+09 Hz for 10 + 2 + 1 + 3 + 2 s is 1.8e+10 messages'),
    (['--still', '1e6'], '--rate 100 Hz for 1e+06 + 2 + 1 + 3 + 2 s is 100000800 messages'),
    # rate × duration beyond any float
    (['--rate', '1e308'], '--rate 1e+308 Hz for 10 + 2 + 1 + 3 + 2 s is more than 1.8e+308 '
     'messages'),
])
def test_the_tool_refuses_more_messages_than_it_holds(tmp_path, args, text):
    # (was a MemoryError, or the machine out of memory, after minutes)
    out = _in_process(syn.main, ['bag', *args], cwd=tmp_path)
    assert (out.returncode, out.stdout) == (2, ''), out.stderr
    assert out.stderr == (f'synthetic_imu_bag.py: error: {text}: at most {syn.MAX_MESSAGES} '
                          '(they are held in memory before they are written) (see --help)\n')
    assert list(tmp_path.iterdir()) == []


def test_the_bound_on_messages_is_inclusive(tmp_path, monkeypatch):
    monkeypatch.setattr(syn, 'MAX_MESSAGES', 1100)   # what --still 3 gives
    assert _in_process(syn.main, ['at', '--still', '3'], cwd=tmp_path).returncode == 0
    over = _in_process(syn.main, ['over', '--still', '3.01'], cwd=tmp_path)
    assert over.returncode == 2 and 'is 1101 messages: at most 1100 (' in over.stderr
    assert [p.name for p in tmp_path.iterdir()] == ['at']


def test_ctrl_c_while_the_tool_makes_its_samples_ends_it_there(tmp_path, monkeypatch):
    # the signal arrives while samples() runs (as a long --still does for seconds): the
    # loop stops at the next sample, and the tool ends with 130, no output, no bag
    monkeypatch.setattr(syn.stop, 'requested', False)   # (put back after)
    drawn = []
    motion = syn.motion

    def signalled(*args):
        for i, item in enumerate(motion(*args)):
            if i == 100:
                os.kill(os.getpid(), signal.SIGINT)
            drawn.append(i)
            yield item
    monkeypatch.setattr(syn, 'motion', signalled)
    out = _in_process(syn.main, ['bag', '--still', '600'], cwd=tmp_path)
    assert (out.returncode, out.stdout, out.stderr) == (syn.STOPPED, '', '')
    assert len(drawn) <= 102, len(drawn)   # not the 61 800 of the whole run
    assert list(tmp_path.iterdir()) == []


def test_the_tool_does_not_overwrite_a_bag(tmp_path):
    first = _in_process(syn.main, ['demo_bag', '--still', '3'], cwd=tmp_path)
    assert (first.returncode, first.stderr) == (0, '')
    assert first.stdout == 'wrote 1100 messages on /imu/data_raw to demo_bag\n'
    # a bag as ros2 bag record names its files, and nothing else beside it
    assert sorted(p.name for p in (tmp_path / 'demo_bag').iterdir()) == [
        'demo_bag.db3', 'metadata.yaml']
    again = _tool('demo_bag', cwd=tmp_path)   # as a shell sees it: exit 1, one line
    # (was rosbags' "WriterError: demo_bag exists already, not overwriting." traceback)
    assert (again.returncode, again.stdout) == (1, '')
    assert again.stderr == ('synthetic_imu_bag.py: error: demo_bag exists already: remove it, '
                            'or choose another name\n')
    assert [p.name for p in tmp_path.iterdir()] == ['demo_bag']


@pytest.mark.parametrize('acknowledged', [True, False])
def test_published_messages_not_acknowledged_are_exit_1(monkeypatch, acknowledged):
    # --publish waits until the subscribers have acknowledged what it sent (reliable); when
    # they have not within 10 s it says so, exit 1 (was: "published", exit 0). A stand-in
    # for the node and its publisher: no DDS here (test_node_calibrate publishes for real)
    from orientation_node.ros import tool_node
    sent, waited = [], []

    class Publisher:
        def get_subscription_count(self):
            return 1

        def publish(self, msg):
            sent.append(msg)

        def wait_for_all_acked(self, timeout):
            waited.append(timeout.nanoseconds)
            return acknowledged

    class Node:
        def create_publisher(self, *args):
            return Publisher()

        def destroy_node(self):
            pass
    monkeypatch.setattr(tool_node, 'start', lambda *args: Node())
    data = [(i / 100.0, (0.0, 0.0, 0.0), (0.0, 0.0, 9.8)) for i in range(3)]
    out = _in_process(lambda args: syn.publish(data, '/imu/t', 1.0), [])
    assert len(sent) == 3 and waited == [10_000_000_000]
    assert out.stdout.startswith('publishing 3 messages on /imu/t for 0.02 s\n')
    if acknowledged:
        assert (out.returncode, out.stderr) == (0, '')
        assert out.stdout.endswith('\npublished 3 messages on /imu/t\n')
    else:
        assert (out.returncode, out.stdout.count('\n')) == (1, 1)
        assert out.stderr == ('synthetic_imu_bag.py: error: 3 messages published on /imu/t, '
                              'but its subscribers did not acknowledge them all within 10 s\n')


@pytest.mark.slow   # seconds: a bag long enough to be stopped while it is written, surely
def test_ctrl_c_while_the_tool_writes_leaves_nothing(tmp_path):
    import time
    proc = subprocess.Popen([sys.executable, str(REPO / 'tools' / 'synthetic_imu_bag.py'),
                             'long', '--rate', '400', '--still', '300'], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # once the bag is open: its folder, hidden beside where it goes (after about a
        # second of making samples; a tool that never opens one fails here, not hangs)
        deadline = time.monotonic() + 120.0
        while proc.poll() is None and not list(tmp_path.glob('.long.*.partial/long')):
            assert time.monotonic() < deadline, 'no bag opened within 120 s'
            time.sleep(0.02)
        assert proc.poll() is None, 'the tool ended before it wrote'
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
    assert (proc.returncode, out, err) == (130, '', '')
    assert list(tmp_path.iterdir()) == []   # no half-written bag, no hidden folder
