"""
The fast paths of orientation_node.rotation answer exactly as their general paths do.

A public function with a fast path (issue 31: a tuple or list of numbers in range goes
straight to the formula) keeps its general path, every input and every check, as a
private function (``_rotate`` for ``rotate``, ..., ``unit4`` for ``normalize``). Here both
get the same arguments: seeded random floats, where the answers must be the same floats
(bit for bit, sign of zero and type included), and the values just outside the fast path
(ints, bools, numpy scalars, Decimals, Fractions, a float subclass, NaN, infinities,
tiny and huge magnitudes, zeros, wrong lengths, other containers, singular inputs, bad
frames, sequences, tolerances and fractions), where they must give the same answer or
the same error, type and message. And the fast path is the one taken for random floats.
No ROS.
"""

import ast
from decimal import Decimal
from fractions import Fraction
import inspect
import math
import random
import textwrap

import numpy
import pytest

import orientation_node.rotation as rot
from orientation_node.rotation import (_base, axis_angle, euler, interpolation, matrix,
                                       quaternion)


class _Float(float):
    """A float subclass: not ``type(x) is float``."""


class _Tuple(tuple):
    """A tuple subclass (a namedtuple is one)."""


#: (public function, the module whose global it calls, the general path's name there).
PAIRS = [
    (rot.normalize, quaternion, 'unit4'),   # quaternion's own name of _base.unit4
    (rot.rotate, quaternion, '_rotate'),
    (rot.compose, quaternion, '_compose'),
    (rot.quaternion_to_matrix, matrix, '_quaternion_to_matrix'),
    (rot.matrix_to_quaternion, matrix, '_matrix_to_quaternion'),
    (rot.axis_angle_to_matrix, axis_angle, '_axis_angle_to_matrix'),
    (rot.axis_angle_to_quaternion, axis_angle, '_axis_angle_to_quaternion'),
    (rot.quaternion_to_axis_angle, axis_angle, '_quaternion_to_axis_angle'),
    (rot.quaternion_to_rotation_vector, axis_angle, '_quaternion_to_rotation_vector'),
    (rot.euler_to_quaternion, euler, '_euler_to_quaternion'),
    (rot.quaternion_to_euler, euler, '_quaternion_to_euler'),
    (rot.slerp, interpolation, '_slerp'),
]
IDS = [public.__name__ for public, _, _ in PAIRS]


def _quaternion(rng):
    q = tuple(rng.uniform(-1.0, 1.0) for _ in range(4))
    scale = rng.choice((1.0, 1.0, 10.0 ** rng.uniform(-6.0, 6.0)))
    return tuple(c * scale for c in q)


def _vector(rng):
    return tuple(rng.uniform(-5.0, 5.0) for _ in range(3))


def _random_args(name, rng):
    """Return the arguments of one random call of ``name``: floats, ordinary values."""
    q, q2 = _quaternion(rng), _quaternion(rng)
    if name in ('normalize', 'quaternion_to_matrix', 'quaternion_to_axis_angle',
                'quaternion_to_rotation_vector'):
        return (q,)
    if name == 'rotate':
        return (q, _vector(rng))
    if name == 'compose':
        return (rot.normalize(q), rot.normalize(q2), rng.choice(rot.FRAMES))
    if name == 'matrix_to_quaternion':
        return (rot.quaternion_to_matrix(q), rot.ORTHONORMAL_TOLERANCE)
    if name in ('axis_angle_to_matrix', 'axis_angle_to_quaternion'):
        return (_vector(rng), rng.uniform(-10.0, 10.0))
    if name == 'euler_to_quaternion':
        return (_vector(rng), rng.choice(rot.SEQUENCES), rng.choice((False, True)))
    if name == 'quaternion_to_euler':
        return (q, rng.choice(rot.SEQUENCES), rot.GIMBAL_LOCK_TOLERANCE)
    assert name == 'slerp'
    return (q, q2, rng.choice((0.0, 1.0, rng.random())))


def _same(a, b):
    """Return True if ``a`` and ``b`` are the same values: types, signs of zero, NaN alike."""
    if type(a) is not type(b):
        return False
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, (float, numpy.floating)):
        if math.isnan(a):
            return math.isnan(b)
        return bool(a == b) and math.copysign(1.0, a) == math.copysign(1.0, b)
    return bool(a == b)


def _outcome(func, args):
    """Return ('answer', value) or ('error', type, message) of ``func(*args)``."""
    try:
        return ('answer', func(*args))
    except Exception as error:   # every kind: the two paths must raise the same
        return ('error', type(error), str(error))


def _agree(first, second):
    if first[0] != second[0]:
        return False
    if first[0] == 'answer':
        return _same(first[1], second[1])
    return first == second


@pytest.mark.parametrize('public,module,general', PAIRS, ids=IDS)
def test_random_floats_give_the_same_floats_on_both_paths(public, module, general):
    rng = random.Random(f'fast-{public.__name__}')
    general_path = getattr(module, general)
    for _ in range(3000):
        args = _random_args(public.__name__, rng)
        for container in (tuple, list):
            given = tuple(container(a) if type(a) is tuple else a for a in args)
            fast, slow = _outcome(public, given), _outcome(general_path, given)
            assert fast[0] == 'answer' and _agree(fast, slow), (given, fast, slow)


@pytest.mark.parametrize('public,module,general', PAIRS, ids=IDS)
def test_random_floats_take_the_fast_path(public, module, general, monkeypatch):
    def refuse(*args):
        raise AssertionError(f'{general} called with {args!r}')
    rng = random.Random(f'taken-{public.__name__}')
    calls = [_random_args(public.__name__, rng) for _ in range(200)]
    # ordinary inputs only: not at a gimbal lock, not a rotation by exactly π
    calls = [args for args in calls if _ordinary(public.__name__, args)]
    assert len(calls) > 150
    expected = [public(*args) for args in calls]
    monkeypatch.setattr(module, general, refuse)
    assert [public(*args) for args in calls] == expected


def _ordinary(name, args):
    if name == 'quaternion_to_euler':
        return not rot.quaternion_to_euler(*args)[1]
    return True


#: The values that go in where one number of an argument belongs.
NUMBERS = [1, 0, -2, True, False, numpy.float64(0.375), numpy.float32(0.375),
           Decimal('0.375'), Fraction(3, 8), _Float(0.375), -0.0, 0.0, math.nan, math.inf,
           -math.inf, 1e-200, 5e-324, 1e200, 1.7e308, 10 ** 400, 0.25j, None, '0.5']


def _replaced(value, index, new):
    items = list(value)
    items[index] = new
    return tuple(items)


def _variants(args):
    """Yield argument tuples just outside the fast path, one change each from ``args``."""
    for position, arg in enumerate(args):
        if type(arg) is tuple:
            flat = isinstance(arg[0], (int, float))
            if flat:
                for index in range(len(arg)):
                    for number in NUMBERS:
                        yield _replaced(args, position, _replaced(arg, index, number))
                for whole in (tuple(0.0 * c for c in arg), arg[:-1], arg + (0.5,),
                              _Tuple(arg), numpy.array(arg), [arg], set(arg)):
                    yield _replaced(args, position, whole)
            else:   # a matrix: each row's entries, and rows of other kinds
                for row in range(3):
                    for index in range(3):
                        for number in NUMBERS:
                            yield _replaced(args, position, _replaced(
                                arg, row, _replaced(arg[row], index, number)))
                    for whole in (arg[row][:-1], _Tuple(arg[row]), numpy.array(arg[row])):
                        yield _replaced(args, position, _replaced(arg, row, whole))
                yield _replaced(args, position, arg[:-1])
                yield _replaced(args, position, tuple(tuple(-c for c in r) for r in arg))
        elif not isinstance(arg, str):
            for number in NUMBERS + [-1e-9, 1.5, -1.0]:
                yield _replaced(args, position, number)


#: Singular and unusual ordinary inputs of every function (the branches the fast paths
#: leave to the general path).
SPECIAL = {
    'normalize': [((0.0, 0.0, 0.0, 0.0),), ((1e-160, 0.0, 0.0, 0.0),), ((1e160, 1.0, 0, 0),)],
    'rotate': [((0.0, 1.0, 0.0, 0.0), (1e308, 1e308, 0.0)), ((1e-150, 0, 0, 0), (1, 2, 3))],
    'compose': [((1.0, 0.0, 0.0, 0.0), (2.0, 0.0, 0.0, 0.0), 'fixed'),
                ((1e200, 0.0, 0.0, 0.0), (1e200, 0.0, 0.0, 0.0), 'moving'),
                ((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), 'sideways'),
                ((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), None)],
    'quaternion_to_matrix': [((1e-160, 0.0, 0.0, 0.0),), ((0.0, 0.0, 0.0, 0.0),)],
    'matrix_to_quaternion': [(((1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0)), 1e-6),
                             (((-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0)), 1e-6),
                             (((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), 2.0),
                             (((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), 'tol')],
    'axis_angle_to_matrix': [((0.0, 0.0, 0.0), 1.0), ((1e-300, 0.0, 0.0), 1.0)],
    'axis_angle_to_quaternion': [((0.0, 0.0, 0.0), 1.0), ((1e300, 1e300, 0.0), 1.0)],
    'quaternion_to_axis_angle': [((0.0, 1.0, 0.0, 0.0),), ((0.0, -1.0, 0.0, 0.0),),
                                 ((1.0, 0.0, 0.0, 0.0),), ((1e-17, 0.0, -1.0, 0.0),)],
    'quaternion_to_rotation_vector': [((0.0, 0.0, -1.0, 0.0),), ((1.0, 0.0, 0.0, 0.0),)],
    'euler_to_quaternion': [((0.0, math.pi, 0.0), 'xyz', False), ((math.pi, 0.0, 0.0),
                                                                  'zxz', False),
                            ((0.1, 0.2, 0.3), 'xyy', False), ((0.1, 0.2, 0.3), None, True),
                            ((0.1, 0.2, 0.3), ['xyz'], False)],
    'quaternion_to_euler': [((math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0), 'xyz', 1e-9),
                            ((1.0, 0.0, 0.0, 0.0), 'zxz', 1e-9),
                            ((0.0, 1.0, 0.0, 0.0), 'ZXZ', 1e-9),
                            ((0.5, 0.5, 0.5, 0.5), 'xYz', 1e-9),
                            ((0.5, 0.5, 0.5, 0.5), 'xyz', Decimal('1e-9'))],
    'slerp': [((1.0, 0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0), 0.5),
              ((1.0, 0.0, 0.0, 0.0), (-1.0, 0.0, 0.0, 1e-20), 0.5),
              ((1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0), Decimal('0.5'))],
}


# numpy warns when a float32 component's square leaves the float32 range, on both paths
@pytest.mark.filterwarnings('ignore:overflow encountered:RuntimeWarning')
@pytest.mark.parametrize('public,module,general', PAIRS, ids=IDS)
def test_inputs_outside_the_fast_path_get_the_general_paths_answer_or_error(
        public, module, general):
    rng = random.Random(f'outside-{public.__name__}')
    general_path = getattr(module, general)
    calls = [_random_args(public.__name__, rng) for _ in range(2)]
    calls = [variant for args in calls for variant in _variants(args)]
    calls += SPECIAL[public.__name__]
    differ = []
    for args in calls:
        fast, slow = _outcome(public, args), _outcome(general_path, args)
        if not _agree(fast, slow):
            differ.append((args, fast, slow))
    assert not differ, differ[:3]
    assert len(calls) > 100


@pytest.mark.parametrize('public,module,general', PAIRS, ids=IDS)
def test_an_iterator_gets_the_general_paths_answer(public, module, general):
    rng = random.Random(f'iterator-{public.__name__}')
    general_path = getattr(module, general)
    for _ in range(20):
        args = _random_args(public.__name__, rng)

        def fresh():   # each call reads iterators of its own
            return tuple(iter(a) if type(a) is tuple else a for a in args)
        assert _agree(_outcome(public, fresh()), _outcome(general_path, fresh())), args


def test_the_literals_of_the_fast_paths_are_the_named_constants():
    # the fast paths write the safe ranges and compose's series range as literals
    assert (_base.SAFE_NORM_MIN, _base.SAFE_NORM_MAX) == (1e-150, 1e150)
    assert (_base.SAFE_SQUARED_MIN, _base.SAFE_SQUARED_MAX) == (1e-290, 1e290)
    assert quaternion._NEWTON_RANGE == 1e-6
    # and every such literal in a public function's source is one of the named ranges
    named = {_base.SAFE_NORM_MIN, _base.SAFE_NORM_MAX, _base.SAFE_SQUARED_MIN,
             _base.SAFE_SQUARED_MAX}
    seen = set()
    for public, _, _ in PAIRS:
        tree = ast.parse(textwrap.dedent(inspect.getsource(public)))
        for node in ast.walk(tree):
            if (isinstance(node, ast.Constant) and type(node.value) is float
                    and math.isfinite(node.value) and node.value != 0.0
                    and not 1e-100 < abs(node.value) < 1e100):
                assert node.value in named, (public.__name__, node.value)
                seen.add(node.value)
    assert seen == named, seen


@pytest.mark.parametrize('scale', [1e-150, 1e150, 1e-145, 1e145, 3e-146, 1e-290 ** 0.5,
                                   1e290 ** 0.5])
@pytest.mark.parametrize('public,module,general', PAIRS, ids=IDS)
def test_the_paths_agree_at_the_edges_of_the_safe_ranges(public, module, general, scale):
    rng = random.Random(f'edges-{public.__name__}-{scale}')
    general_path = getattr(module, general)
    for _ in range(50):
        args = _random_args(public.__name__, rng)
        for factor in (1.0 - 2.0 ** -52, 1.0, 1.0 + 2.0 ** -52):
            s = scale * factor
            given = tuple(tuple(c * s for c in a) if type(a) is tuple
                          and not isinstance(a[0], tuple) else a for a in args)
            assert _agree(_outcome(public, given), _outcome(general_path, given)), given
