"""
Every public function of orientation_node.rotation refuses a wrong argument with RotationError.

Each parameter of each function in ``rotation.__all__`` is given, in turn, None, a
string, a tuple of the wrong length and a tuple of strings (the other parameters
valid); each call must raise RotationError (never TypeError, IndexError or
AttributeError) whose field names that parameter. Also what axis_angle_to_quaternion's
inlined fast path (unit3 and finite_number written out) must keep: an iterator axis read
once, the inputs it takes exactly those unit3 divides directly, the same results. No ROS.
"""

import inspect
import math

import pytest

import orientation_node.rotation as rot
from orientation_node.rotation import axis_angle as axis_angle_module

Q = (1.0, 0.0, 0.0, 0.0)
V = (1.0, 0.0, 0.0)
POSE = ((0.0, 0.0, 0.0), Q)
#: A valid value of every parameter name the public functions use.
VALID = {
    'q': Q, 'q1': Q, 'q2': Q, 'axis': V, 'angle': 0.5, 'frame': 'fixed',
    'm': ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), 'tol': 1e-6,
    'sequence': 'xyz', 'poses': [POSE], 'pose1': POSE, 'pose2': POSE, 'pose': POSE,
    'angles': V, 'length': 1.0, 'p': V, 'points': [V], 'a': V, 'b': (0.0, 1.0, 0.0),
    'v': V, 't': 0.5, 'signed': False,
}
#: Parameters whose errors name the argument in the user's words, not its Python name.
FIELD = {'q': 'quaternion', 'm': 'matrix', 'p': 'point', 'v': 'rotation_vector'}
#: Flags, taken by their truth value as Python flags are (nothing to refuse).
FLAGS = {('euler_to_quaternion', 'signed')}
BAD = {'None': None, 'a string': 'bad', 'two numbers': (1.0, 2.0),
       'four strings': ('a', 'b', 'c', 'd')}


def _functions():
    for name in rot.__all__:
        value = getattr(rot, name)
        if inspect.isfunction(value):
            yield name, value


def _cases():
    for name, function in _functions():
        for param in inspect.signature(function).parameters:
            if (name, param) in FLAGS:
                continue
            for label, bad in BAD.items():
                yield pytest.param(function, param, bad, id=f'{name}-{param}-{label}')


def _names(field, param):
    """Return whether an error's ``field`` names the parameter ``param``."""
    expected = FIELD.get(param, param)
    return field == expected or field.startswith((expected + '[', expected + '.'))


def test_every_parameter_has_a_valid_value_here():
    params = {p for _, f in _functions() for p in inspect.signature(f).parameters}
    assert params - set(VALID) == set()
    assert sum(1 for _ in _functions()) >= 30   # the sweep sees the whole library


def test_valid_values_are_accepted():
    for name, function in _functions():
        kwargs = {p: VALID[p] for p in inspect.signature(function).parameters}
        function(**kwargs)   # raises if a value here were not valid


@pytest.mark.parametrize('function, param, bad', list(_cases()))
def test_a_wrong_argument_is_a_rotation_error_naming_it(function, param, bad):
    kwargs = {p: VALID[p] for p in inspect.signature(function).parameters}
    kwargs[param] = bad
    try:
        function(**kwargs)
    except rot.RotationError as error:
        assert _names(error.field, param), str(error)
        assert str(error).startswith(error.field + ' ')
    except Exception as error:  # noqa: B902 - the defect this test looks for
        pytest.fail(f'{function.__name__}({param}={bad!r}) raised {error!r}')
    else:
        pytest.fail(f'{function.__name__}({param}={bad!r}) was accepted')


@pytest.mark.parametrize('points', [[V, (1.0, 'a', 3.0)], [V, (1.0, 2.0)]])
def test_rotate_many_refuses_a_bad_point_of_an_iterator(points):
    with pytest.raises(rot.RotationError) as caught:
        rot.rotate_many(Q, iter(points))
    assert caught.value.field.startswith('points')


def _outcome(call):
    try:
        return call()
    except rot.RotationError as error:
        return type(error).__name__, error.field, str(error)


@pytest.mark.parametrize('axis, angle', [
    ((0.3, -1.2, 0.8), 1.1),                  # the fast path
    ((1e-200, 0.0, 0.0), 1.0),                # below the safe norm: the scaled path
    ((1.7e308, 1.7e308, 0.0), 1.0),           # above it (the norm overflows)
    ((0.0, 0.0, 0.0), 1.0),                   # zero
    ((float('inf'), 0.0, 0.0), 1.0),          # not finite
    ((1.0, 0.0, 0.0), float('nan')),          # the angle's errors, the axis read
    ((1.0, 0.0, 0.0), float('-inf')),
    ((1.0, 0.0, 0.0), 'half'),
])
def test_axis_angle_to_quaternion_reads_an_iterator_axis_as_its_tuple(axis, angle):
    # the fast path reads the axis once; what it falls back to must not read it again
    expected = _outcome(lambda: rot.axis_angle_to_quaternion(axis, angle))
    assert _outcome(lambda: rot.axis_angle_to_quaternion(iter(axis), angle)) == expected
    assert _outcome(lambda: rot.axis_angle_to_quaternion((c for c in axis), angle)) == expected
    assert _outcome(lambda: rot.axis_angle_to_quaternion(list(axis), angle)) == expected


LOW = axis_angle_module.SAFE_NORM_MIN     # the norms unit3 divides by directly lie between
HIGH = axis_angle_module.SAFE_NORM_MAX


def _checks_called(monkeypatch, axis, angle):
    """Return axis_angle_to_quaternion's outcome and which checked helpers it called."""
    called = []
    for name in ('unit3', 'finite_number'):
        def spy(*args, _real=getattr(axis_angle_module, name), _name=name):
            called.append(_name)
            return _real(*args)
        monkeypatch.setattr(axis_angle_module, name, spy)
    return _outcome(lambda: rot.axis_angle_to_quaternion(axis, angle)), called


@pytest.mark.parametrize('axis, angle', [
    ((0.3, -1.2, 0.8), 1.1),
    ((1, 2, 2), 3),                                   # ints
    ((math.nextafter(LOW, 1.0), 0.0, 0.0), 1.0),      # norms just inside the bounds
    ((0.0, -math.nextafter(HIGH, 0.0), 0.0), 1.0),
    ((0.0, 0.0, 1.0), 0.0), ((0.0, 0.0, 1.0), -7.0), ((0.0, 0.0, 1.0), 1e300),
])
def test_axis_angle_to_quaternion_takes_its_fast_path_for_a_finite_axis_of_safe_norm(
        monkeypatch, axis, angle):
    expected = _outcome(lambda: rot.axis_angle_to_quaternion(axis, angle))
    assert _checks_called(monkeypatch, axis, angle) == (expected, [])


@pytest.mark.parametrize('axis, angle, called', [
    ((LOW, 0.0, 0.0), 1.0, ['unit3', 'finite_number']),      # at the bounds: unit3 scales
    ((HIGH, 0.0, 0.0), 1.0, ['unit3', 'finite_number']),
    ((math.nextafter(LOW, 0.0), 0.0, 0.0), 1.0, ['unit3', 'finite_number']),   # beyond
    ((0.0, 0.0, -math.nextafter(HIGH, math.inf)), 1.0, ['unit3', 'finite_number']),
    ((0.0, 0.0, 0.0), 1.0, ['unit3']),                       # refused: the axis first
    ((0.0, 0.0, 0.0), float('nan'), ['unit3']),
    ((float('inf'), 0.0, 0.0), 'half', ['unit3']),
    ((1.0, 2.0), 1.0, ['unit3']),
    ((0.0, 0.0, 1.0), float('nan'), ['unit3', 'finite_number']),
    ((0.0, 0.0, 1.0), float('-inf'), ['unit3', 'finite_number']),
    ((0.0, 0.0, 1.0), 'half', ['unit3', 'finite_number']),
    ((0.0, 0.0, 1.0), None, ['unit3', 'finite_number']),
])
def test_axis_angle_to_quaternion_leaves_the_rest_to_unit3_and_finite_number(
        monkeypatch, axis, angle, called):
    expected = _outcome(lambda: rot.axis_angle_to_quaternion(axis, angle))
    assert _checks_called(monkeypatch, axis, angle) == (expected, called)


@pytest.mark.parametrize('norm', [LOW, math.nextafter(LOW, 0.0), math.nextafter(LOW, 1.0),
                                  HIGH, math.nextafter(HIGH, 0.0),
                                  math.nextafter(HIGH, math.inf)])
def test_axis_angle_to_quaternion_at_the_safe_norms_is_that_of_unit3s_axis(norm):
    # 1e-160 / 1e150 is subnormal: dividing by the norm keeps it, unit3's scaled path
    # (above HIGH and at it) rounds it away, so the two paths differ in that component
    for axis in [(norm, 0.0, 1e-160), (-1e-160, norm, 0.0), (5e-324, 0.0, -norm)]:
        for angle in (1.0, -2.5):
            assert rot.axis_angle_to_quaternion(axis, angle) == \
                rot.axis_angle_to_quaternion(rot.unit3(axis), angle), (axis, angle)
