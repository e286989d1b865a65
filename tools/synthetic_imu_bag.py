#!/usr/bin/env python3
"""
Write a rosbag2 of synthetic sensor_msgs/Imu data from a known mount, to try orientation-calibrate.

    python tools/synthetic_imu_bag.py demo_bag --mount-rpy 180 0 90
    python tools/synthetic_imu_bag.py long.mcap --rate 400 --still 600 --storage mcap
    python tools/synthetic_imu_bag.py --publish          # live, to a running node

The robot (REP-103: x forward, z up) stands still on level ground for ``--still``
seconds, speeds up straight ahead at ``--accel`` m/s² for ``--forward`` seconds,
cruises for 1 s, turns in place at 0.5 rad/s for ``--turn`` seconds and stands again
for 2 s. The IMU, mounted with roll, pitch, yaw ``--mount-rpy`` [deg] (xyz, the
orientation of its frame in the robot's), measures the specific force and turn rate in
its own frame, plus MEMS-like errors: white noise of ``--accel-noise`` µg/√Hz and
``--gyro-noise`` °/s/√Hz (sampled at ``--rate``: σ = density · √(rate / 2)), a
constant accelerometer bias of ``--accel-bias`` m/s² and gyro bias of
``--gyro-bias`` rad/s, each in a seeded random direction. Written with the same
``rosbags`` library orientation-calibrate reads with; the noise comes from Python's
``random`` with ``--seed``, so a bag is the same on every machine.

The bag is written into a hidden folder beside PATH and renamed to PATH when complete:
Ctrl-C (or SIGTERM) while it makes the samples or writes them leaves nothing, and ends
with exit code 130 and no output. A PATH that exists already is refused (exit 1), as
are numbers that give no data or more than :data:`MAX_MESSAGES` messages (1 000 000,
held in memory: 42 min at 400 Hz) (exit 2, one line each).

``--publish`` makes the same messages (the same options, the same seed) and publishes
them on ``--topic`` instead (rclpy, reliable), at their own times (``--rate``), stamped
from the wall clock at the start, once something subscribes (within ``--wait``
seconds), then waits for them to be acknowledged (:data:`ACKNOWLEDGED` seconds, else
exit 1): what ``ros2 bag play`` of the bag it would write does on a real Jazzy install,
here where there is no ``ros2``. It reads no bag.
"""

import math
import os
from pathlib import Path
import random
import shutil
import sys
import tempfile
import time

from orientation_node.cli import args as cli
from orientation_node import rotation as rot
from orientation_node.ros import stop

PROG = 'synthetic_imu_bag.py'
#: The exit code of a run ended by Ctrl-C or SIGTERM (a shell's for SIGINT).
STOPPED = 130

G = 9.80665
MICRO_G = 1e-6 * G
#: How long --publish waits [s] for its subscribers to acknowledge the messages sent.
ACKNOWLEDGED = 10.0
#: The most messages it makes: they are held in memory before they are written (about
#: 0.42 KB each: 460 MB for these, and a bag of 375 MB; 42 min at 400 Hz).
MAX_MESSAGES = 1_000_000


def _phases(still, forward, accel, turn):
    """Return the ``(length [s], forward acceleration, turn rate)`` of each phase."""
    return [(still, 0.0, 0.0), (forward, accel, 0.0), (1.0, 0.0, 0.0), (turn, 0.0, 0.5),
            (2.0, 0.0, 0.0)]


def message_count(rate, still, forward, turn):
    """Return how many messages :func:`motion` gives (``math.inf`` beyond any float)."""
    counts = [length * rate for length, _, _ in _phases(still, forward, 0.0, turn)]
    if not all(math.isfinite(c) for c in counts):
        return math.inf
    return sum(int(round(c)) for c in counts)


def motion(rate, still, forward, accel, turn):
    """Yield ``(t, specific force, angular velocity)`` in the robot frame."""
    dt = 1.0 / rate
    t = 0.0
    i = 0
    for length, a, w in _phases(still, forward, accel, turn):
        for _ in range(int(round(length * rate))):
            yield t, (a, 0.0, G), (0.0, 0.0, w)
            i += 1
            t = i * dt


def samples(mount, rate=100.0, still=10.0, forward=2.0, accel=0.5, turn=3.0,
            accel_noise=200.0, gyro_noise=0.005, accel_bias=0.02, gyro_bias=0.002, seed=1):
    """
    Return ``[(t, gyro, accel), ...]`` measured by an IMU mounted as ``mount`` (w, x, y, z).

    A stop requested meanwhile (:mod:`orientation_node.ros.stop`: Ctrl-C once installed)
    ends it at the next sample, with the samples made so far.
    """
    rng = random.Random(seed)
    sigma_a = accel_noise * MICRO_G * math.sqrt(rate / 2.0)
    sigma_w = math.radians(gyro_noise) * math.sqrt(rate / 2.0)

    def direction():
        return rot.unit3([rng.gauss(0.0, 1.0) for _ in range(3)])
    b_a = [accel_bias * c for c in direction()]
    b_w = [gyro_bias * c for c in direction()]
    inverse = rot.conjugate(mount)   # v_s = R_tsᵀ v_t
    (a0, a1, a2), (a3, a4, a5), (a6, a7, a8) = rot.quaternion_to_matrix(inverse)
    out = []
    gauss = rng.gauss
    for t, (fx, fy, fz), (wx, wy, wz) in motion(rate, still, forward, accel, turn):
        if stop.requested:
            break
        f = (a0 * fx + a1 * fy + a2 * fz + b_a[0] + gauss(0.0, sigma_a),
             a3 * fx + a4 * fy + a5 * fz + b_a[1] + gauss(0.0, sigma_a),
             a6 * fx + a7 * fy + a8 * fz + b_a[2] + gauss(0.0, sigma_a))
        w = (a0 * wx + a1 * wy + a2 * wz + b_w[0] + gauss(0.0, sigma_w),
             a3 * wx + a4 * wy + a5 * wz + b_w[1] + gauss(0.0, sigma_w),
             a6 * wx + a7 * wy + a8 * wz + b_w[2] + gauss(0.0, sigma_w))
        out.append((t, w, f))
    return out


def _imu_message(types, stamp_ns, w, a, frame_id):
    """Return one sensor_msgs/Imu of ``types`` (rosbags' or rclpy's: the same fields)."""
    imu, header, stamp, quaternion, vector = types
    unknown = [-1.0] + [0.0] * 8   # orientation not provided (an IMU without AHRS)
    sec, nanosec = divmod(stamp_ns, 1_000_000_000)
    return imu(header=header(stamp=stamp(sec=sec, nanosec=nanosec), frame_id=frame_id),
               orientation=quaternion(x=0.0, y=0.0, z=0.0, w=0.0),
               orientation_covariance=unknown,
               angular_velocity=vector(x=w[0], y=w[1], z=w[2]),
               angular_velocity_covariance=[0.0] * 9,
               linear_acceleration=vector(x=a[0], y=a[1], z=a[2]),
               linear_acceleration_covariance=[0.0] * 9)


def write_bag(path, data, topic='/imu/data_raw', frame_id='imu_link', storage='sqlite3',
              start=1_700_000_000.0):
    """
    Write ``data`` (:func:`samples`) as sensor_msgs/msg/Imu messages on ``topic``.

    Into a hidden folder beside ``path``, renamed to ``path`` when complete. Return
    True, or False when a stop was requested (:mod:`orientation_node.ros.stop`)
    meanwhile: then nothing is left.
    """
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import get_typestore, Stores
    import numpy
    store = get_typestore(Stores.ROS2_JAZZY)
    types = store.types
    names = ('sensor_msgs/msg/Imu', 'std_msgs/msg/Header', 'builtin_interfaces/msg/Time',
             'geometry_msgs/msg/Quaternion', 'geometry_msgs/msg/Vector3')
    classes = tuple(types[name] for name in names)

    def imu(**fields):   # rosbags wants the covariances as numpy arrays
        for name in ('orientation_covariance', 'angular_velocity_covariance',
                     'linear_acceleration_covariance'):
            fields[name] = numpy.array(fields[name])
        return classes[0](**fields)
    plugin = StoragePlugin.MCAP if storage == 'mcap' else StoragePlugin.SQLITE3
    path = Path(path)
    hidden = Path(tempfile.mkdtemp(prefix=f'.{path.name}.', suffix='.partial', dir=path.parent))
    try:
        with Writer(hidden / path.name, version=9, storage_plugin=plugin) as writer:
            connection = writer.add_connection(topic, 'sensor_msgs/msg/Imu', typestore=store)
            for t, w, a in data:
                if stop.requested:
                    return False
                ns = int(round((start + t) * 1e9))
                msg = _imu_message((imu,) + classes[1:], ns, w, a, frame_id)
                writer.write(connection, ns, store.serialize_cdr(msg, 'sensor_msgs/msg/Imu'))
        os.rename(hidden / path.name, path)
        return True
    finally:
        shutil.rmtree(hidden, ignore_errors=True)


def publish(data, topic, wait, frame_id='imu_link'):
    """
    Publish ``data`` as sensor_msgs/Imu on ``topic`` at its times, once a subscriber is there.

    Return the exit code: 0 published and acknowledged, 1 nothing subscribed within
    ``wait`` seconds, the subscribers did not acknowledge every message within
    :data:`ACKNOWLEDGED` seconds of the last, or rclpy could not start; :data:`STOPPED`
    on Ctrl-C.
    """
    import rclpy
    from rclpy.duration import Duration
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import Quaternion, Vector3
    from sensor_msgs.msg import Imu
    from std_msgs.msg import Header
    from orientation_node.ros import startup, tool_node
    node = None
    try:
        try:
            node = tool_node.start(PROG, f'_synthetic_imu_{os.getpid()}')
        except startup.StartupError as error:
            print(f'{PROG}: error: {error}', file=sys.stderr)
            return 1
        if node is None:
            return STOPPED
        pub = node.create_publisher(Imu, topic, QoSProfile(
            depth=100, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE))
        deadline = time.monotonic() + wait
        while pub.get_subscription_count() == 0:
            if stop.requested:
                return STOPPED
            if time.monotonic() >= deadline:
                print(f'{PROG}: error: nothing subscribed to {topic} within {wait:g} s on '
                      f'{tool_node.where()}: start the node first, with the same '
                      'ROS_DOMAIN_ID', file=sys.stderr)
                return 1
            time.sleep(0.05)
        seconds = data[-1][0] - data[0][0]
        print(f'publishing {len(data)} messages on {topic} for {seconds:.2f} s', flush=True)
        types = (Imu, Header, Time, Quaternion, Vector3)
        begin, stamp = time.monotonic(), time.time_ns()
        for t, w, a in data:
            delay = begin + t - time.monotonic()
            if delay > 0.0:
                time.sleep(delay)
            if stop.requested:
                return STOPPED
            pub.publish(_imu_message(types, stamp + int(round(t * 1e9)), w, a, frame_id))
        if not pub.wait_for_all_acked(Duration(seconds=ACKNOWLEDGED)):
            print(f'{PROG}: error: {len(data)} messages published on {topic}, but its '
                  f'subscribers did not acknowledge them all within {ACKNOWLEDGED:g} s',
                  file=sys.stderr)
            return 1
        print(f'published {len(data)} messages on {topic}')
        return 0
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


def parser():
    """Return the argument parser: one-line usage errors, exit code 2."""
    p = cli.Parser(prog=PROG, description=__doc__.split('\n\n')[0].strip())
    p.add_argument('path', nargs='?',
                   help='the bag to write (a folder that does not exist yet); or --publish')
    p.add_argument('--publish', action='store_true',
                   help='publish the messages on --topic at their times instead of writing a bag')
    p.add_argument('--wait', type=cli.at_least_zero('seconds', 'no wait'),
                   help='--publish: how long to wait for a subscriber (default 10)')
    p.add_argument('--mount-rpy', nargs=3, type=cli.finite('degrees'), default=(180.0, 0.0, 90.0),
                   metavar=('ROLL', 'PITCH', 'YAW'), help='the mount [deg] (default 180 0 90)')
    p.add_argument('--rate', type=cli.more_than_zero('Hz'), default=100.0,
                   help='Hz (default 100)')
    for name, default, text in (('still', 10.0, 's still'), ('forward', 2.0, 's speeding up'),
                                ('turn', 3.0, 's turning in place')):
        p.add_argument(f'--{name}', type=cli.at_least_zero('s', 'none'), default=default,
                       help=f'{text} (default {default:g})')
    p.add_argument('--accel', type=cli.finite('m/s²'), default=0.5,
                   help='m/s² forward (default 0.5)')
    for name, default, unit in (('accel-noise', 200.0, 'µg/√Hz'), ('gyro-noise', 0.005, '°/s/√Hz'),
                                ('accel-bias', 0.02, 'm/s²'), ('gyro-bias', 0.002, 'rad/s')):
        p.add_argument(f'--{name}', type=cli.at_least_zero(unit, 'none'), default=default,
                       help=f'{unit} (default {default:g})')
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--storage', choices=('sqlite3', 'mcap'),
                   help='the bag\'s storage (default sqlite3)')
    p.add_argument('--topic', default='/imu/data_raw')
    return p


def main(argv=None):
    """Write the bag (or publish the messages) the command line asks for; return the exit code."""
    stop.install()   # Ctrl-C: a flag, checked while writing; never a traceback
    p = parser()
    args = p.parse_args(argv)
    if (args.path is None) == (not args.publish):
        p.error('give the bag\'s PATH or --publish, one of them')
    if args.publish and args.storage:
        p.error('argument --storage: only for a bag (--publish writes none)')
    if not args.publish and args.wait is not None:
        p.error('argument --wait: only with --publish')
    mount = rot.euler_to_quaternion([math.radians(a) for a in args.mount_rpy], 'xyz')
    if args.path is not None:
        path = Path(args.path)
        if path.exists() or path.is_symlink():
            return _error(f'{args.path} exists already: remove it, or choose another name')
        if not path.parent.is_dir():
            return _error(f'{args.path}: folder {str(path.parent)!r} does not exist')
    count = message_count(args.rate, args.still, args.forward, args.turn)
    seconds = f'{args.still:g} + {args.forward:g} + 1 + {args.turn:g} + 2 s'
    if not count:
        p.error(f'--rate {args.rate:g} Hz gives no message in these {seconds}')
    if count > MAX_MESSAGES:
        shown = (str(count) if count < 10 ** 9 else f'{count:.3g}' if math.isfinite(count)
                 else f'more than {sys.float_info.max:.2g}')
        p.error(f'--rate {args.rate:g} Hz for {seconds} is {shown} messages: at most '
                f'{MAX_MESSAGES} (they are held in memory before they are written)')
    data = samples(mount, args.rate, args.still, args.forward, args.accel, args.turn,
                   args.accel_noise, args.gyro_noise, args.accel_bias, args.gyro_bias,
                   args.seed)
    if stop.requested:
        return STOPPED
    if args.publish:
        return publish(data, args.topic, 10.0 if args.wait is None else args.wait)
    try:
        written = write_bag(path, data, args.topic, storage=args.storage or 'sqlite3')
    except ImportError:
        from orientation_node.cli.calibrate import INSTALL_ROSBAGS
        return _error('writing a bag needs the rosbags package, which is not installed: '
                      + INSTALL_ROSBAGS)
    except OSError as error:
        return _error(f'{args.path}: {error.strerror or error}')
    if not written:
        return STOPPED
    print(f'wrote {len(data)} messages on {args.topic} to {args.path}')
    return 0


def _error(text):
    print(f'{PROG}: error: {text}', file=sys.stderr)
    return 1


if __name__ == '__main__':
    sys.exit(main())
