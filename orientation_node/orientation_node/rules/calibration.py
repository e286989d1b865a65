r"""
The mount of an IMU estimated from its own data: gravity while still, the push of driving forward.

The mount is q_ts, the orientation of the sensor frame s in the robot frame t
(``v_t = R_ts v_s``, what a stream's ``N.mount.rotation`` holds; REP-103 robot axes:
x forward, y left, z up). Two facts of a level robot fix it:

- **still**: the accelerometer measures the reaction to gravity, ``f = +g ẑ`` in t,
  so ``R_ts f̂_s = ẑ``: the mount's roll and pitch. (Its yaw, the turn about ẑ, leaves
  gravity unchanged: it cannot be seen while still.) The mean gyro reading is the
  gyro bias.
- **driving forward** (speeding up in a straight line): the accelerometer reading
  minus the still one is the acceleration, ``a x̂`` in t: ``R_ts â_s = x̂``, the yaw.

Both are pairs of :func:`orientation_node.rotation.align_vectors`, weighted by the
inverse variance of each direction, so its covariance is the uncertainty of the mount
about the robot's axes. Without a forward segment the yaw is not observable: it is
reported so, and the mount is given with yaw 0 (the sensor's heading taken as the
robot's) and flagged.

Segments are found in windows of :data:`WINDOW` seconds: still windows have an
accelerometer and gyro spread within :data:`QUIET_FACTOR` of the quietest tenth of
the windows (and below the absolute caps). A steady push is as quiet, with a mean of
its own, so runs of quiet windows are grouped by their mean: the rests are the group
with the most quiet time (standing and cruising read gravity alone), and the still
segment is their longest run. A push that outlasts the rests has the most quiet time:
when the first quiet run is of another group, more than :data:`FORWARD_ACCELERATION`
apart horizontally, either could be the rest, and it is refused (give ``still`` by
time); a recording that starts with such a push is read the wrong way round. The
forward segment is the first run of windows after a rest (the still segment or an
earlier one) whose horizontal acceleration exceeds :data:`FORWARD_ACCELERATION` while
the robot is not turning. It is assumed to be speeding up forward: a robot that first
reverses, or brakes, gives a yaw off by 180°; give ``forward`` by time then.

What this cannot see, stated with each estimate: an accelerometer bias ``b`` tilts the
measured gravity by ``atan(b / g)``, indistinguishable from a tilted mount unless the
robot is turned over (the :data:`ACCEL_BIAS` default bound, 0.05 m/s² or about 5 mg,
is 0.29°); the robot must stand level while still (its own tilt is read as the
mount's); a sideways acceleration while driving forward turns the yaw by
``atan(a_side / a_forward)``. Plain Python with numpy, no ROS.
"""

import dataclasses
import math

import numpy

from orientation_node import rotation as rot

__all__ = ['CalibrationError', 'Segment', 'Estimate', 'estimate', 'sample_times', 'RECEIVED',
           'span_problem',
           'G', 'WINDOW',
           'ACCEL_BIAS', 'FORWARD_ACCELERATION', 'QUIET_FACTOR', 'MIN_STILL', 'MIN_FORWARD',
           'SIGMAS']

#: Standard gravity [m/s²], for the tilt a bias gives and for a plausibility check.
G = 9.80665
#: Window length [s] of the segment search.
WINDOW = 0.25
#: A still window's spreads are within this factor of the quietest windows'.
QUIET_FACTOR = 3.0
#: Absolute caps of a still window: accelerometer spread [m/s²] (per-axis standard
#: deviation), gyro spread [rad/s], mean turn rate [rad/s].
STILL_ACCEL_SPREAD = 0.3
STILL_GYRO_SPREAD = 0.05
STILL_TURN_RATE = 0.1
#: Shortest still segment [s] that gives the mount's roll and pitch.
MIN_STILL = 2.0
#: Least horizontal acceleration [m/s²] of a forward segment, and its shortest duration [s].
FORWARD_ACCELERATION = 0.2
MIN_FORWARD = 0.5
#: A turn rate [rad/s] above which the robot counts as turning (not driving straight).
TURN_RATE = 0.2
#: The default bound [m/s²] of the accelerometer bias assumed (about 5 mg).
ACCEL_BIAS = 0.05
#: The uncertainties stated are this many standard deviations of the noise.
SIGMAS = 3.0


#: [s] what times may be off by from rounding alone, allowed for where a segment is given
#: by time: 0.7 - 0.2 is 0.49999999999999994, and a stamp of 1.7e9 s as a double is
#: 2.4e-7 s apart from the next (a sample at 0.3 s may be at 0.29999995 s from the first)
_ROUNDING = 1e-6


def span_problem(name, span):
    """
    Return why a ``name`` segment ('still' or 'forward') given by time cannot serve, or ''.

    A segment given by time is at least as long as the search takes one
    (:data:`MIN_STILL`, :data:`MIN_FORWARD`): shorter, a few samples would give the
    mount and their spread its uncertainty. ``END - START`` may fall short of it by the
    rounding of floating-point numbers (:data:`_ROUNDING`, 1 µs).
    """
    start, end = span
    least = {'still': MIN_STILL, 'forward': MIN_FORWARD}[name]
    if end - start >= least - _ROUNDING:
        return ''
    return (f'{start:g} {end:g} is {end - start:g} s long: a {name} segment is at least '
            f'{least:g} s (as the search takes one)')


class CalibrationError(ValueError):
    """The data cannot determine the mount; the text (one line) says why."""


@dataclasses.dataclass(frozen=True)
class Segment:
    """A span of the data: ``start`` and ``end`` [s] from the first sample, ``count`` samples."""

    start: float
    end: float
    count: int


@dataclasses.dataclass(frozen=True)
class Estimate:
    """
    A mount estimate and what it rests on.

    ``quaternion`` is q_ts ``(w, x, y, z)``; ``euler`` its ``xyz`` angles (roll, pitch,
    yaw) [rad], yaw 0 when ``yaw_observable`` is False; ``uncertainty`` [rad] about the
    robot's x, y, z axes (roll, pitch, yaw for a mount near level; at any mount the
    uncertainty of the rotation itself, where the Euler angles of a vertical IMU are
    ill-defined, ``gimbal_lock``): ``SIGMAS`` standard deviations of the noise, plus
    ``bias_tilt`` for x and y (z: None when not observable); ``noise`` the noise part.
    """

    quaternion: tuple
    euler: tuple
    yaw_observable: bool
    uncertainty: tuple
    noise: tuple
    bias_tilt: float
    accel_bias: float
    gravity: tuple
    gyro_bias: tuple
    accel_noise: float
    still: Segment
    forward: object
    forward_acceleration: float
    vertical_acceleration: float
    turn_axis_error: object
    gimbal_lock: bool
    count: int
    duration: float
    rate: float


def _windows(t, gyro, accel, size):
    """Return (k, start index of each, means and spreads) of consecutive windows of ``size``."""
    k = len(t) // size
    a = accel[:k * size].reshape(k, size, 3)
    w = gyro[:k * size].reshape(k, size, 3)
    return k, a.mean(axis=1), a.std(axis=1).max(axis=1), w.mean(axis=1), \
        w.std(axis=1).max(axis=1)


def _runs(mask):
    """Return the ``(first, last)`` window indices of each run of True in ``mask``."""
    runs = []
    start = None
    for i, value in enumerate(mask):
        if value and start is None:
            start = i
        elif not value and start is not None:
            runs.append((start, i - 1))
            start = None
    if start is not None:
        runs.append((start, len(mask) - 1))
    return runs


def _span(t, first, last):
    """Return the sample indices [first, last] as a Segment of times from t[0]."""
    return Segment(float(t[first] - t[0]), float(t[last] - t[0]), int(last - first + 1))


def _by_time(t, span, name):
    """Return (first, last) sample indices of the times ``span`` [s from t[0]]."""
    start, end = span
    rel = t - t[0]
    inside = numpy.nonzero((rel >= start - _ROUNDING) & (rel <= end + _ROUNDING))[0]
    if len(inside) < 2:
        raise CalibrationError(f'{name} {start:g} {end:g} holds {len(inside)} samples (the '
                               f'data run from 0 to {rel[-1]:.3f} s)')
    return int(inside[0]), int(inside[-1])


def _mean_error(samples, size):
    """
    Return the standard error [per axis] of the mean of ``samples`` (n × 3).

    The larger of the white-noise value ``σ / √n`` and the scatter of window means
    (which sees vibration and drift that white noise does not).
    """
    n = len(samples)
    white = float(samples.std(axis=0).mean()) / math.sqrt(n)
    k = n // size
    if k >= 3:
        means = samples[:k * size].reshape(k, size, samples.shape[1]).mean(axis=1)
        return max(white, float(means.std(axis=0, ddof=1).mean()) / math.sqrt(k))
    return white


#: The clock of samples whose header.stamp is 0 in every message: when they were received.
RECEIVED = 'receive time'


def sample_times(stamps, received, topic):
    """
    Return ``(times, clock)`` of one topic's samples, all on one clock.

    The clock is the messages' ``header.stamp`` (``clock`` 'header.stamp'), or, when
    every stamp is 0 (a driver that leaves it unset), when each message was received
    (:data:`RECEIVED`). Stamps of 0 in some messages only would mix the two clocks.

    :raises CalibrationError: for a mix, naming the topic and how many are 0
    """
    zero = sum(1 for s in stamps if s == 0.0)
    if not zero:
        return list(stamps), 'header.stamp'
    if zero == len(stamps):
        return list(received), RECEIVED
    raise CalibrationError(f'topic {topic}: {zero} of {len(stamps)} messages have header.stamp '
                           '0 and the others a time: one clock cannot time them all (fix the '
                           "driver's stamps, or record a topic whose stamps are all set)")


def estimate(t, gyro, accel, still=None, forward=None, accel_bias=ACCEL_BIAS):
    """
    Return the :class:`Estimate` of the mount from Imu samples.

    :param t: sample times [s], increasing (n)
    :param gyro: angular velocities [rad/s] in the sensor frame (n × 3)
    :param accel: linear accelerations [m/s²] in the sensor frame (n × 3)
    :param still: ``(start, end)`` [s from the first sample] of the still segment, or
        None to find it
    :param forward: ``(start, end)`` of the forward segment, or None to find it
    :param accel_bias: the bound [m/s²] of the accelerometer bias to state
    :raises CalibrationError: when the data cannot determine the mount (too few
        samples, never still, no forward acceleration in a given ``forward``, ...)
    """
    t = numpy.asarray(t, dtype=float)
    gyro = numpy.asarray(gyro, dtype=float)
    accel = numpy.asarray(accel, dtype=float)
    n = len(t)
    if n < 10:
        raise CalibrationError(f'{n} samples are too few (at least {MIN_STILL:g} s still '
                               'are needed)')
    if not (numpy.isfinite(gyro).all() and numpy.isfinite(accel).all()
            and numpy.isfinite(t).all()):
        raise CalibrationError('the data hold non-finite angular_velocity or '
                               'linear_acceleration values')
    order = numpy.argsort(t, kind='stable')
    t, gyro, accel = t[order], gyro[order], accel[order]
    duration = float(t[-1] - t[0])
    if duration <= 0.0:
        raise CalibrationError(f'the {n} samples all have the same time stamp')
    rate = (n - 1) / duration
    size = max(5, int(round(WINDOW * rate)))
    if still is None:
        first, last, rests = _find_still(t, gyro, accel, size)
    else:
        if span_problem('still', still):
            raise CalibrationError('still ' + span_problem('still', still))
        first, last = _by_time(t, still, 'still')
        _check_still(gyro[first:last + 1], accel[first:last + 1], still)
        rests = [last]
    still_seg = _span(t, first, last)
    a_still = accel[first:last + 1]
    g_s = a_still.mean(axis=0)
    g_norm = float(numpy.linalg.norm(g_s))
    if not 0.5 * G < g_norm < 1.5 * G:
        raise CalibrationError(f'the accelerometer reads {g_norm:.3g} m/s² while still, not '
                               f'about {G} (sensor_msgs/Imu linear_acceleration is in m/s², '
                               'with gravity: is it in g, or gravity removed?)')
    bias = gyro[first:last + 1].mean(axis=0)
    noise = float(a_still.std(axis=0).mean())
    g_dir_sigma = _mean_error(a_still, size) / g_norm   # [rad] per tilt axis
    g_hat = g_s / g_norm
    if forward is None:
        # the first push after a rest: the still segment, or an earlier rest (a robot
        # that stood, drove, and then stood longer at the end)
        span = None
        for rest in rests:
            span = _find_forward(t, gyro, accel, size, rest, g_s, g_hat, bias)
            if span is not None:
                break
    else:
        if span_problem('forward', forward):
            raise CalibrationError('forward ' + span_problem('forward', forward))
        span = _by_time(t, forward, 'forward')
    fwd_seg = None
    a_h_norm = a_v = 0.0
    if span is not None:
        f0, f1 = span
        a_fwd = accel[f0:f1 + 1] - g_s
        a_mean = a_fwd.mean(axis=0)
        a_v = float(a_mean @ g_hat)
        a_h = a_mean - a_v * g_hat
        a_h_norm = float(numpy.linalg.norm(a_h))
        if a_h_norm < FORWARD_ACCELERATION:
            if forward is not None:
                raise CalibrationError(
                    f'no motion in forward {forward[0]:g} {forward[1]:g}: the horizontal '
                    f'acceleration there is {a_h_norm:.3g} m/s², below '
                    f'{FORWARD_ACCELERATION:g} m/s²')
            span = None
        else:
            fwd_seg = _span(t, f0, f1)
            # the sideways scatter of the forward push sets the yaw's noise; the still
            # mean's error is in every sample's difference too
            side = numpy.cross(g_hat, a_h / a_h_norm)
            lateral = (a_fwd @ side)[:, None]
            lat_sigma = math.hypot(_mean_error(lateral, size), _mean_error(a_still, size))
            f_dir_sigma = lat_sigma / a_h_norm
    bias_tilt = math.atan2(accel_bias, g_norm)
    if fwd_seg is not None:
        q, _, cov = rot.align_vectors(
            [(0.0, 0.0, 1.0), (1.0, 0.0, 0.0)], [tuple(g_hat), tuple(a_h / a_h_norm)],
            [1.0 / g_dir_sigma ** 2, 1.0 / f_dir_sigma ** 2])
        noise3 = tuple(SIGMAS * math.sqrt(cov[i][i]) for i in range(3))
        angles, lock = rot.quaternion_to_euler(q, 'xyz')
        uncertainty = (noise3[0] + bias_tilt, noise3[1] + bias_tilt, noise3[2])
    else:
        gx, gy, gz = (float(c) for c in g_hat)
        angles = (math.atan2(gy, gz), math.atan2(-gx, math.hypot(gy, gz)), 0.0)
        q = rot.euler_to_quaternion(angles, 'xyz')
        lock = abs(abs(angles[1]) - math.pi / 2) <= rot.GIMBAL_LOCK_TOLERANCE
        noise3 = (SIGMAS * g_dir_sigma, SIGMAS * g_dir_sigma, None)
        uncertainty = (noise3[0] + bias_tilt, noise3[1] + bias_tilt, None)
    return Estimate(
        quaternion=rot.canonical(q), euler=tuple(angles), yaw_observable=fwd_seg is not None,
        uncertainty=uncertainty, noise=noise3, bias_tilt=bias_tilt, accel_bias=accel_bias,
        gravity=tuple(float(c) for c in g_s), gyro_bias=tuple(float(c) for c in bias),
        accel_noise=noise, still=still_seg, forward=fwd_seg, forward_acceleration=a_h_norm,
        vertical_acceleration=a_v, turn_axis_error=_turn_check(gyro, bias, g_hat, last),
        gimbal_lock=bool(lock),
        count=n, duration=duration, rate=rate)


def _find_still(t, gyro, accel, size):
    k, a_mean, a_spread, w_mean, w_spread = _windows(t, gyro, accel, size)
    if k == 0:
        raise CalibrationError(f'never still: {len(t)} samples are shorter than one '
                               f'{WINDOW:g} s window')
    quiet_a = float(numpy.percentile(a_spread, 10))
    quiet_w = float(numpy.percentile(w_spread, 10))
    thr_a = min(STILL_ACCEL_SPREAD, QUIET_FACTOR * quiet_a)
    thr_w = min(STILL_GYRO_SPREAD, QUIET_FACTOR * quiet_w)
    rate = numpy.linalg.norm(w_mean, axis=1)
    quiet = (a_spread <= thr_a) & (w_spread <= thr_w) & (rate <= STILL_TURN_RATE)
    # a steady push (constant acceleration) is quiet too: a run of still windows also
    # keeps its mean, within a few times the noise of a window mean
    jump = max(FORWARD_ACCELERATION / 4.0, 5.0 * quiet_a / math.sqrt(size))
    runs = []
    first = None
    total = numpy.zeros(3)
    for i in range(k):
        if first is not None and quiet[i] and (
                numpy.linalg.norm(a_mean[i] - total / (i - first)) <= jump):
            total += a_mean[i]
            continue
        if first is not None:
            runs.append((first, i - 1))
        first, total = (i, a_mean[i].copy()) if quiet[i] else (None, numpy.zeros(3))
    if first is not None:
        runs.append((first, k - 1))
    span = (t[-1] - t[0]) / (len(t) - 1) * size   # [s] per window

    def seconds(run):
        return (run[1] - run[0] + 1) * span
    # the rests all read gravity alone, and so does cruising; a steady push (a velocity
    # ramp) is as quiet, with a mean of its own, and may be the longest quiet run: quiet
    # runs of one mean are one group, the rests the group with the most quiet time among
    # those holding a run of MIN_STILL, the still segment its longest run
    groups = []
    for run in sorted(runs, key=lambda r: r[0] - r[1]):   # the longest first, ties in order
        mean = a_mean[run[0]:run[1] + 1].mean(axis=0)
        group = next((g for g in groups if numpy.linalg.norm(mean - g[0]) <= jump), None)
        if group is None:
            group = [mean, 0.0, []]
            groups.append(group)
        group[1] += seconds(run)
        group[2].append(run)
    held = [g for g in groups if seconds(g[2][0]) >= MIN_STILL]
    if not held:
        raise CalibrationError(
            f'never still: no {MIN_STILL:g} s without motion (the quietest windows have an '
            f'accelerometer spread of {quiet_a:.3g} m/s² and a gyro spread of '
            f'{quiet_w:.3g} rad/s; still needs at most {STILL_ACCEL_SPREAD:g} and '
            f'{STILL_GYRO_SPREAD:g}, and at most {STILL_TURN_RATE:g} rad/s of turn): '
            'record the robot standing, or give the still segment by time')
    rest = max(held, key=lambda g: g[1])
    _refuse_two_rests(t, size, seconds, groups, rest)
    best = rest[2][0]
    # the ends of the rests (runs of the group of at least MIN_FORWARD), in time order
    rests = sorted((r[1] + 1) * size - 1 for r in rest[2] if seconds(r) >= MIN_FORWARD)
    return best[0] * size, (best[1] + 1) * size - 1, rests


def _refuse_two_rests(t, size, seconds, groups, rest):
    """
    Raise CalibrationError when another group of quiet runs could be the rest as well.

    A push that outlasts the rests has the most quiet time: the group ``rest`` (the most
    quiet time) is taken only if the first quiet run of :data:`MIN_FORWARD` in a group of
    :data:`MIN_STILL` of quiet time is one of its own, or the two means are within
    :data:`FORWARD_ACCELERATION` horizontally. Otherwise either could be the rest, and
    the push read as the rest turns the mount by 180°. (A recording that starts with a
    steady push cannot be told from one that starts standing this way.)
    """
    def early(group):
        return min((r for r in group[2] if seconds(r) >= MIN_FORWARD), default=None,
                   key=lambda r: r[0])
    could = [g for g in groups if g[1] >= MIN_STILL and early(g) is not None]
    first = min(could, key=lambda g: early(g)[0])
    apart = first[0] - rest[0]
    up = rest[0] / numpy.linalg.norm(rest[0])
    horizontal = float(numpy.linalg.norm(apart - (apart @ up) * up))
    if first is rest or horizontal <= FORWARD_ACCELERATION:
        return
    stretches = ' and '.join(
        f'{t[r[0] * size] - t[0]:.2f} s to {t[(r[1] + 1) * size - 1] - t[0]:.2f} s'
        for r in sorted([early(first), rest[2][0]]))
    raise CalibrationError(
        f'which quiet stretch is the robot standing is ambiguous: {stretches} are both quiet, '
        f'their means {horizontal:.3g} m/s² apart horizontally (one may be a steady push, as '
        'quiet as standing): give the still segment with --still START END')


def _check_still(gyro, accel, span):
    a_spread = float(accel.std(axis=0).max())
    w_spread = float(gyro.std(axis=0).max())
    turn = float(numpy.linalg.norm(gyro.mean(axis=0)))
    if turn > STILL_TURN_RATE:
        raise CalibrationError(f'still {span[0]:g} {span[1]:g} is not still: turning at '
                               f'{turn:.3g} rad/s (at most {STILL_TURN_RATE:g})')
    if a_spread > STILL_ACCEL_SPREAD or w_spread > STILL_GYRO_SPREAD:
        raise CalibrationError(
            f'still {span[0]:g} {span[1]:g} is not still: accelerometer spread '
            f'{a_spread:.3g} m/s² (at most {STILL_ACCEL_SPREAD:g}), gyro spread '
            f'{w_spread:.3g} rad/s (at most {STILL_GYRO_SPREAD:g})')


def _find_forward(t, gyro, accel, size, after, g_s, g_hat, bias):
    """Return (first, last) sample indices of the first forward push after ``after``, or None."""
    k, a_mean, _, w_mean, _ = _windows(t, gyro, accel, size)
    start = after // size + 1
    if start >= k:
        return None
    d = a_mean[start:] - g_s
    horizontal = numpy.linalg.norm(d - numpy.outer(d @ g_hat, g_hat), axis=1)
    turning = numpy.linalg.norm(w_mean[start:] - bias, axis=1) > TURN_RATE
    mask = (horizontal > FORWARD_ACCELERATION) & ~turning
    for first, last in _runs(mask):
        if (last - first + 1) * size >= MIN_FORWARD * (len(t) - 1) / (t[-1] - t[0]):
            return (start + first) * size, (start + last + 1) * size - 1
    return None


def _turn_check(gyro, bias, g_hat, after):
    """Return the angle [rad] between the axis of turning in place and gravity's, or None."""
    w = gyro[after + 1:] - bias
    if len(w) == 0:
        return None
    fast = w[numpy.linalg.norm(w, axis=1) > TURN_RATE]
    if len(fast) < 10:
        return None
    signs = numpy.sign(fast @ g_hat)
    axis = (fast * signs[:, None]).sum(axis=0)
    norm = float(numpy.linalg.norm(axis))
    if norm == 0.0:
        return None
    return math.acos(min(1.0, abs(float(axis @ g_hat)) / norm))
