r"""
orientation-calibrate: the mount of an IMU from its own data, as a stream block, URDF and tf.

Run it (after ``. ./env.sh`` here, or sourcing a workspace)::

    orientation-calibrate --bag run1                    # the bag's one Imu topic
    orientation-calibrate --bag run1.mcap --topic /imu/data_raw --frame base_link
    orientation-calibrate --bag run1 --still 0 8 --forward 9 11
    orientation-calibrate --live /imu/data_raw --duration 30

Record the robot standing still on level ground for 10 s or more, then driving
straight ahead, speeding up (0.5 m/s² for 2 s is plenty), for example with
``ros2 bag record /imu/data_raw``. The still part gives the mount's roll and pitch
from gravity, and the gyro bias; the forward push gives the yaw; without one the yaw
is reported as not observable (and taken as 0, flagged), never guessed
(:mod:`orientation_node.rules.calibration` has the method and what it assumes).

It prints the mount (the orientation of the sensor frame in ``--frame``) as a
quaternion and roll, pitch, yaw, with the uncertainty in degrees and the assumptions
it rests on, then the same mount three ways: the orientation_node stream block
(``N.mount.rotation``), a URDF ``<origin rpy="..."/>`` joint and a tf2
``static_transform_publisher`` command line. ``--json`` prints the estimate as JSON.

Bags are rosbag2 folders (sqlite3 or MCAP storage) or a single ``.mcap`` file, read by
the ``rosbags`` package (Python, with compiled dependencies: apsw for sqlite3, lz4 and
zstd for compressed bags). ``--live TOPIC`` records a topic instead, for
``--duration`` seconds (or ``--messages`` messages; Ctrl-C ends it early), with
:mod:`orientation_node.cli.calibrate_ros`. Exit codes: 0 estimated; 1 the data cannot give
the mount (one line on stderr naming why: no bag there, an empty bag, no Imu topic or
a topic of another type, never still, two quiet stretches either of which could be the
rest, no motion in ``--forward``); 2 a malformed command line (one line, as
orientation-convert's).
"""

import argparse
import json
import math
import shlex
import sys
from xml.sax.saxutils import escape

import yaml

from orientation_node.cli import args as cli
from orientation_node.rules import calibration as cal
from orientation_node.rules.parameters import file_entries
from orientation_node.rules.policy import check_frame_id
from orientation_node.rules.stream_config import check_names, parse_stream, STREAM_PARAMETERS
from orientation_node.rules.imu_cdr import imu_sample, ImuCdrError
from orientation_node import rotation as rot

PROG = 'orientation-calibrate'
IMU = 'sensor_msgs/msg/Imu'
#: The default robot frame (REP-105's body frame).
DEFAULT_FRAME = 'base_link'
#: The default sensor frame when the messages carry none.
DEFAULT_SENSOR_FRAME = 'imu_link'
#: How to install rosbags, which reads bags (package.xml's rosdep key, or pip).
INSTALL_ROSBAGS = ('install it with rosdep install --from-paths src --ignore-src -y (its key '
                   'python3-rosbags-pip is a pip key: on Ubuntu 24.04 see docs/calibration.md),'
                   ' or pip install rosbags in a virtual environment')


class DataError(Exception):
    """The input cannot give the mount (exit 1); the text is one line."""


def _span(text_pair):
    start, end = text_pair
    if not (math.isfinite(start) and math.isfinite(end) and 0.0 <= start < end):
        raise ValueError
    return start, end


def _checked(check):
    """Return an argparse type that checks a value with a rule of the node (ValueError)."""
    def parse(text):
        try:
            return check(text)
        except ValueError as error:
            raise argparse.ArgumentTypeError(str(error)) from None
    return parse


def _frame(text):
    return check_frame_id('frame id', text)


def _stream(text):
    return check_names([text])[0]


def _output(text):
    if not text:
        raise ValueError('the output topic must not be empty')
    return text


def parser():
    """Return the argument parser of orientation-calibrate."""
    p = cli.Parser(
        prog=PROG, description='Estimate the mount of an IMU (its orientation in the robot '
        'frame) from a bag: roll and pitch from gravity while still, yaw from driving '
        'forward. Exit 0 estimated, 1 the data cannot give it, 2 malformed command line.')
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument('--bag', metavar='PATH',
                        help='rosbag2 folder (sqlite3 or MCAP) or .mcap file')
    source.add_argument('--live', metavar='TOPIC',
                        help='record this sensor_msgs/Imu topic instead (--duration seconds)')
    p.add_argument('--duration', type=cli.at_least_zero('seconds', 'until Ctrl-C'),
                   metavar='SECONDS',
                   help='--live: how long to record (default 30; 0 = until Ctrl-C or '
                   '--messages)')
    p.add_argument('--messages', type=int, metavar='N',
                   help='--live: stop after N messages (default 0: no limit)')
    p.add_argument('--wait', type=cli.at_least_zero('seconds', 'no wait'),
                   metavar='SECONDS', help='--live: how long to wait for a publisher '
                   '(default 10)')
    p.add_argument('--topic', help='the Imu topic in the bag (default: its only '
                   'sensor_msgs/msg/Imu topic)')
    p.add_argument('--frame', default=DEFAULT_FRAME, type=_checked(_frame),
                   help=f'the robot frame (default {DEFAULT_FRAME})')
    p.add_argument('--sensor-frame', type=_checked(_frame),
                   help="the IMU's frame (default: the messages' "
                   f'header.frame_id, else {DEFAULT_SENSOR_FRAME})')
    p.add_argument('--still', nargs=2, type=cli.number, metavar=('START', 'END'),
                   help='the still segment [s from the first message, at least '
                   f'{cal.MIN_STILL:g} s] instead of finding it')
    p.add_argument('--forward', nargs=2, type=cli.number, metavar=('START', 'END'),
                   help='the segment of driving forward, speeding up [s from the first '
                   f'message, at least {cal.MIN_FORWARD:g} s] instead of finding it')
    p.add_argument('--accel-bias', type=cli.at_least_zero('m/s²', 'no bias'),
                   default=cal.ACCEL_BIAS, metavar='M_S2',
                   help='bound of the accelerometer bias to allow for [m/s²] (default '
                   f'{cal.ACCEL_BIAS:g}, about 5 mg): it tilts gravity as a mount would')
    p.add_argument('--stream', default='imu0', type=_checked(_stream),
                   help='name of the stream block (default imu0)')
    p.add_argument('--output', default='imu/data', type=_checked(_output),
                   help='output topic of the stream block (default imu/data)')
    p.add_argument('--json', action='store_true', help='print the estimate as JSON')
    return p


#: The options of --live, and their values when not given.
LIVE_DEFAULTS = {'duration': 30.0, 'messages': 0, 'wait': 10.0}


def _parse(argv):
    p = parser()
    args = p.parse_args(argv)
    for name in ('still', 'forward'):
        value = getattr(args, name)
        if value is not None:
            try:
                setattr(args, name, _span(value))
            except ValueError:
                p.error(f'argument --{name}: {value[0]:g} {value[1]:g} is not START END with '
                        '0 <= START < END [s]')
            if cal.span_problem(name, value):
                p.error(f'argument --{name}: {cal.span_problem(name, value)}')
    for name, default in LIVE_DEFAULTS.items():
        if getattr(args, name) is None:
            setattr(args, name, default)
        elif args.bag is not None:
            p.error(f'argument --{name}: only with --live (a bag is read whole)')
    if args.messages < 0:
        p.error(f'argument --messages: {args.messages} is negative')
    if args.topic is not None and args.live is not None:
        p.error('argument --topic: --live names the topic itself')
    return args


# ------------------------------------------------------------------------------- reading

def read_bag(path, topic=None):
    """
    Return ``(topic, t, gyro, accel, frame_id)`` of the Imu messages of a bag.

    :raises DataError: for a missing or unreadable bag, an empty one, no Imu topic or
        ``topic`` of another type
    """
    from pathlib import Path
    if not Path(path).exists():
        raise DataError(f'bag {path!r}: no such file or folder')
    if Path(path).is_dir() and not (Path(path) / 'metadata.yaml').is_file():
        raise DataError(f'bag {path!r} cannot be read: ' + _without_metadata(Path(path)))
    try:   # loaded only to read a bag
        from rosbags.highlevel import AnyReader, AnyReaderError
        from rosbags.typesys import get_typestore, Stores
    except ImportError:
        raise DataError('reading a bag needs the rosbags package, which is not installed: '
                        + INSTALL_ROSBAGS) from None
    try:
        reader = AnyReader([Path(path)], default_typestore=get_typestore(Stores.ROS2_JAZZY))
        reader.open()
    except (AnyReaderError, OSError, ValueError, KeyError) as error:
        text = ' '.join(str(error).split()) or type(error).__name__
        raise DataError(f'bag {path!r} cannot be read: {text}') from None
    try:
        return _read_imu(reader, path, topic, AnyReaderError)
    finally:
        reader.close()


def _without_metadata(folder):
    """Return what a folder without metadata.yaml is, and what to do, as words."""
    stored = sorted(p.name for p in folder.iterdir() if p.suffix in ('.db3', '.mcap'))
    if not stored:
        return ('it has no metadata.yaml and no .db3 or .mcap file: it is not a bag (a '
                'folder written by ros2 bag record has metadata.yaml beside its data)')
    mcap = next((name for name in stored if name.endswith('.mcap')), None)
    also = (f'give the file itself (--bag {shlex.quote(str(folder / mcap))}), or '
            if mcap else '')
    return (f'it has no metadata.yaml beside {", ".join(stored)} (a folder written by ros2 '
            f'bag record has one; was the recording interrupted? {also}ros2 bag reindex '
            f'{shlex.quote(str(folder))} writes it again)')


def _read_imu(reader, path, topic, reader_error):
    connections = reader.connections
    if not connections or reader.message_count == 0:
        raise DataError(f'bag {path!r} is empty: it holds no messages')
    types = {}
    for c in connections:
        types.setdefault(c.topic, set()).add(c.msgtype)
    if topic is not None:
        if topic not in types:
            raise DataError(f'bag {path!r} has no topic {topic!r} (it has '
                            + ', '.join(sorted(types)) + ')')
        if types[topic] != {IMU}:
            raise DataError(f'topic {topic!r} is ' + ', '.join(sorted(types[topic]))
                            + f', not {IMU}')
    else:
        imu_topics = sorted(name for name, kinds in types.items() if IMU in kinds)
        if not imu_topics:
            raise DataError(f'bag {path!r} has no {IMU} topic (it has '
                            + ', '.join(f'{name} ({", ".join(sorted(kinds))})'
                                        for name, kinds in sorted(types.items())) + ')')
        if len(imu_topics) > 1:
            raise DataError(f'bag {path!r} has {len(imu_topics)} {IMU} topics ('
                            + ', '.join(imu_topics) + '): choose one with --topic')
        topic = imu_topics[0]
    chosen = [c for c in connections if c.topic == topic]
    stamps, received, gyro, accel = [], [], [], []
    frame_id = ''
    for index, (connection, log_time, data) in enumerate(reader.messages(connections=chosen)):
        try:
            stamp, w, a, frame_id = imu_sample(data)
        except ImuCdrError as cdr:
            try:
                msg = reader.deserialize(data, connection.msgtype)
            except (reader_error, ValueError, IndexError, KeyError) as error:
                text = ' '.join(str(error).split()) or type(error).__name__
                raise DataError(f'message {index} of topic {topic!r} in bag {path!r} is not a '
                                f'{IMU}: {cdr} ({text})') from None
            stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            w = (msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z)
            a = (msg.linear_acceleration.x, msg.linear_acceleration.y,
                 msg.linear_acceleration.z)
            frame_id = msg.header.frame_id
        stamps.append(stamp)
        received.append(log_time * 1e-9)
        gyro.append(w)
        accel.append(a)
    if not stamps:
        raise DataError(f'topic {topic!r} in bag {path!r} has no messages')
    return topic, stamps, received, gyro, accel, frame_id


# ------------------------------------------------------------------------------- printing

def _n(value, digits=9):
    """Return a number as short text, rounding away the last bits (and -0)."""
    return f'{round(value, 12) + 0.0:.{digits}g}'


def _deg(value):
    return f'{math.degrees(value) + 0.0:.3f}'


#: What a double-quoted XML attribute cannot hold as it is, besides & < > (XML 1.0
#: §3.3.3 reads a literal tab or line break there as a space).
_ATTRIBUTE = {'"': '&quot;', '\t': '&#9;', '\n': '&#10;', '\r': '&#13;'}


def _xml(text):
    """Return ``text`` as the value of a double-quoted XML attribute (a frame id in URDF)."""
    return escape(text, _ATTRIBUTE)


def _yaml(text):
    r"""
    Return ``text`` as a YAML scalar that reads back as this string: plain, or quoted.

    Plain only where it is all printable (no line break, no invisible character) and both
    PyYAML and the node read it so: the node reads a parameters file with rcl's parser,
    which types plain ``y``, ``n``, ``inf``, ``1e3``, ``0x1p3``, ... (as
    :func:`orientation_node.rules.parameters.file_entries` reads). Quoted, a character
    that is not printable is an escape (``\u007f``): DEL and C1 characters are not YAML's
    raw, and ``json.dumps(ensure_ascii=True)`` would write a character beyond U+FFFF as
    two surrogate escapes, which libyaml (rcl's parser) refuses.
    """
    try:
        plain = (text.isprintable() and yaml.safe_load(f'key: {text}') == {'key': text}
                 and file_entries(f'/**:\n  ros__parameters:\n    key: {text}\n')
                 == [('/**', 'key', text)])
    except (yaml.YAMLError, ValueError):
        plain = False
    if plain:
        return text
    return ''.join(c if c.isprintable() else f'\\u{ord(c):04x}' if ord(c) <= 0xFFFF
                   else f'\\U{ord(c):08x}' for c in json.dumps(text, ensure_ascii=False))


#: The comment beside each way of giving a mount whose yaw was not observable: whoever
#: copies only the stream block, the URDF joint or the tf line keeps it.
YAW_ASSUMED = 'yaw assumed 0, not measured (no forward push in the data)'


def report(est, topic, source, frame, sensor_frame, stream, output, clock='header.stamp'):
    """Return the text orientation-calibrate prints for an :class:`Estimate`."""
    qw, qx, qy, qz = est.quaternion
    xyzw = [_n(c) for c in (qx, qy, qz, qw)]
    roll, pitch, yaw = est.euler
    s, f = est.still, est.forward
    lines = [
        f'read: {topic} in {source}: {est.count} messages, {est.rate:.1f} Hz, '
        f'{est.duration:.2f} s, frame {sensor_frame}'
        + (', timed when received (header.stamp is 0 in every message)'
           if clock == cal.RECEIVED else ''),
        f'still: {s.start:.2f} s to {s.end:.2f} s ({s.count} samples): gravity (x y z) '
        + ' '.join(f'{c:.4f}' for c in est.gravity) + ' m/s², gyro bias (x y z) '
        + ' '.join(f'{c:.5f}' for c in est.gyro_bias) + ' rad/s, accelerometer noise '
        f'{est.accel_noise:.4f} m/s²',
    ]
    if f is not None:
        lines.append(f'forward: {f.start:.2f} s to {f.end:.2f} s ({f.count} samples): '
                     f'{est.forward_acceleration:.3f} m/s² forward, '
                     f'{est.vertical_acceleration:.3f} m/s² up')
    else:
        lines.append('forward: none found after the still segment: the yaw is not observable '
                     '(drive straight ahead, speeding up, after standing still, or give '
                     '--forward START END); what follows takes yaw = 0')
    if est.turn_axis_error is not None:
        lines.append(f'turning: the turn axis is {_deg(est.turn_axis_error)}° from the up '
                     'axis that gravity gives (a check: near 0 when turning in place on level '
                     'ground)')
    u = est.uncertainty
    yaw_u = f'±{math.degrees(u[2]):.2f}' if u[2] is not None else 'not observable (yaw set to 0)'
    lock = ('  (gimbal lock: roll and yaw are one angle here; the quaternion is exact)'
            if est.gimbal_lock else '')
    lines += [
        f'mount of {sensor_frame} in {frame} (v_{frame} = R v_{sensor_frame}):',
        '  quaternion (x y z w): ' + ' '.join(xyzw),
        f'  euler xyz (roll pitch yaw) [deg]: {_deg(roll)} {_deg(pitch)} {_deg(yaw)}' + lock,
        f'  uncertainty [deg] about {frame} x, y, z (roll, pitch, yaw when near level): '
        f'±{math.degrees(u[0]):.2f}, ±{math.degrees(u[1]):.2f}, {yaw_u}',
        'assumptions:',
        '  - the robot stood level while still: its own tilt is read as the mount\'s',
        f'  - accelerometer bias at most {est.accel_bias:g} m/s² (--accel-bias): a bias is '
        'indistinguishable from tilt without turning the robot over; '
        f'{est.accel_bias:g} m/s² is {math.degrees(est.bias_tilt):.2f}° of roll and pitch, '
        'included above',
        f'  - the rest is {cal.SIGMAS:g} standard deviations of the measured noise (white, and '
        f'the scatter of {cal.WINDOW:g} s windows)',
    ]
    if f is not None:
        lines.append('  - the forward segment is the robot speeding up straight ahead: a '
                     'sideways acceleration of 1 % of the forward one turns the yaw by 0.57°')
    lines += [
        'stream block (orientation_node parameters):',
        '/**:',
        '  ros__parameters:',
        f'    streams: [{stream}]',
        f'    {stream}:',
        '      type: imu',
        f'      input: {_yaml(topic)}',
        f'      output: {_yaml(output)}',
        f'      frame_id: {_yaml(frame)}',
        '      mount:',
        *([] if est.yaw_observable else [f'        # {YAW_ASSUMED}']),
        '        representation: quaternion',
        f'        rotation: [{", ".join(xyzw)}]   # x y z w',
        'URDF:',
        f'  <joint name="{_xml(sensor_frame)}_joint" type="fixed">',
        f'    <parent link="{_xml(frame)}"/>',
        f'    <child link="{_xml(sensor_frame)}"/>',
        *([] if est.yaw_observable else [f'    <!-- {YAW_ASSUMED} -->']),
        f'    <origin xyz="0 0 0" rpy="{_n(roll)} {_n(pitch)} {_n(yaw)}"/>',
        '  </joint>',
        'static transform (translation 0: measure it and add --x --y --z):',
        f'  ros2 run tf2_ros static_transform_publisher --qx {xyzw[0]} --qy {xyzw[1]} '
        f'--qz {xyzw[2]} --qw {xyzw[3]} --frame-id {shlex.quote(frame)} '
        f'--child-frame-id {shlex.quote(sensor_frame)}'
        + ('' if est.yaw_observable else f'   # {YAW_ASSUMED}'),
    ]
    return '\n'.join(lines)


def as_json(est, topic, frame, sensor_frame, clock='header.stamp'):
    """Return the estimate as a JSON-ready dict (angles in degrees, quaternion x y z w)."""
    qw, qx, qy, qz = est.quaternion

    def deg(v):
        return None if v is None else math.degrees(v)
    return {
        'topic': topic, 'frame_id': frame, 'sensor_frame': sensor_frame, 'clock': clock,
        'quaternion_xyzw': [qx, qy, qz, qw],
        'euler_xyz_deg': [math.degrees(a) for a in est.euler],
        'yaw_observable': est.yaw_observable,
        'uncertainty_deg': [deg(v) for v in est.uncertainty],   # about the robot's x, y, z
        'gimbal_lock': est.gimbal_lock,
        'noise_deg': [deg(v) for v in est.noise],
        'bias_tilt_deg': math.degrees(est.bias_tilt), 'accel_bias': est.accel_bias,
        'gravity': list(est.gravity), 'gyro_bias': list(est.gyro_bias),
        'still_s': [est.still.start, est.still.end],
        'forward_s': None if est.forward is None else [est.forward.start, est.forward.end],
        'forward_acceleration': est.forward_acceleration,
        'turn_axis_error_deg': deg(est.turn_axis_error),
        'count': est.count, 'rate_hz': est.rate, 'duration_s': est.duration,
    }


def main(argv=None):
    """
    Run orientation-calibrate; return the exit code (0 estimated, 1 data, 2 usage).

    When whoever reads the output stops early (``| head``), it ends quietly with the
    shell's SIGPIPE code, as orientation-convert does.
    """
    return cli.quiet_on_broken_pipe(_calibrate, argv)


def recording_span(duration, messages):
    """Return how long ``--live`` records, as words: 'for 30 s', 'until Ctrl-C', ..."""
    limits = ([f'for {duration:g} s'] if duration > 0 else []) + (
        [f'for {messages} messages'] if messages else [])
    return ' or '.join(limits) if limits else 'until Ctrl-C'


def _stream_problem(args, topic, est):
    """Return why the node would refuse the printed stream block, or ''."""
    values = {spec.name: spec.default for spec in STREAM_PARAMETERS}
    values.update({'type': 'imu', 'input': topic, 'output': args.output,
                   'frame_id': args.frame, 'mount.representation': 'quaternion',
                   'mount.rotation': list(est.quaternion[1:] + est.quaternion[:1])})
    try:
        parse_stream(args.stream, values)
    except ValueError as error:
        return f'the stream block would be refused by the node: {error}'
    return ''


def _calibrate(argv):
    args = _parse(argv)
    try:
        if args.live is not None:
            from orientation_node.ros import stop   # before rclpy loads: Ctrl-C ends the
            stop.install()                          # recording, quietly
            from orientation_node.cli import calibrate_ros
            duration = args.duration if args.duration > 0 else float('inf')
            topic, stamps, received, gyro, accel, frame_id = calibrate_ros.record(
                args.live, duration, args.wait, args.messages, PROG,
                recording_span(args.duration, args.messages))
            source = 'a live recording'
        else:
            if argv is None:   # the process's command: Ctrl-C ends it by the signal, quietly
                cli.end_by_signals()
            topic, stamps, received, gyro, accel, frame_id = read_bag(args.bag, args.topic)
            source = args.bag
        t, clock = cal.sample_times(stamps, received, topic)
        if args.sensor_frame is None and frame_id:
            try:
                check_frame_id(f"topic {topic}: the messages' header.frame_id", frame_id)
            except ValueError as error:
                raise DataError(f'{error}: give the sensor frame with --sensor-frame') from None
        est = cal.estimate(t, gyro, accel, still=args.still, forward=args.forward,
                           accel_bias=args.accel_bias)
    except (DataError, cal.CalibrationError, rot.RotationError) as error:
        print(f'{PROG}: error: {error}', file=sys.stderr)
        return 1
    sensor_frame = args.sensor_frame or frame_id or DEFAULT_SENSOR_FRAME
    problem = _stream_problem(args, topic, est)
    if sensor_frame == args.frame:
        problem = (f'the sensor frame {sensor_frame!r} is the robot frame: give the IMU its '
                   'own frame with --sensor-frame')
    if problem:
        print(f'{PROG}: error: {problem}', file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(as_json(est, topic, args.frame, sensor_frame, clock), indent=2))
    else:
        print(report(est, topic, source, args.frame, sensor_frame, args.stream, args.output,
                     clock))
    for line in warnings(est):
        print(f'{PROG}: warning: {line}', file=sys.stderr)
    return 0


def warnings(est):
    """Return the warnings about an estimate: a turn axis off the up axis of gravity."""
    u = est.uncertainty
    tilt = math.hypot(u[0], u[1])
    if est.turn_axis_error is None or est.turn_axis_error <= tilt:
        return []
    return [f'the turn axis is {_deg(est.turn_axis_error)}° from the up axis that gravity '
            f'gives, more than the ±{math.degrees(tilt):.2f}° of tilt stated: the robot may '
            'not have stood level while still (or turned on a slope); the roll and pitch may '
            'be off by that much']


if __name__ == '__main__':
    sys.exit(main())
