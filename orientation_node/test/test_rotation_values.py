"""
Every kind of bad value, at every argument position of every public function: a RotationError.

test_rotation_arguments.py gives each parameter a few wrong arguments as a whole; here each
value that can stand where a number belongs (an int too large for a float, a Decimal, a
complex, None, a string, bytes, nan, inf) goes in as the parameter itself when it is a
number, and as each component, row entry and part when it is a vector, quaternion,
matrix, pose or list, and each wrong container (a dict, a set, bytes, a string, the wrong
length, an iterator) as the parameter. Every call of ``rotation.__all__``'s functions
must end in a valid answer or a RotationError whose field names the parameter, never in
another exception. The library's rule for numbers (README, "The math module"): a real
number ``float()`` converts (int, float, bool, Fraction, Decimal, numpy's) is accepted,
as its float where the function computes with floats; complex, strings, bytes and None
are refused, and so are ints beyond the float range wherever they meet a float. A
Decimal or Fraction gives what its float gives. No ROS.
"""

from decimal import Decimal
from fractions import Fraction
import inspect
import math

import pytest

import orientation_node.rotation as rot
from test_rotation_arguments import _functions, _names, FLAGS, VALID

HUGE = 10 ** 400
#: Values that stand where a number belongs: (id, value, what must happen). 'refused': a
#: RotationError naming the parameter; 'float': the answer of ``float(value)`` there;
#: 'either': refused, or any answer that is not an exception of another type.
NUMBERS = [
    ('huge-int', HUGE, 'either'),
    ('decimal', Decimal('0.25'), 'float'),
    ('fraction', Fraction(1, 4), 'float'),
    ('complex', 0.25j, 'refused'),
    ('complex-real', complex(0.25, 0.0), 'refused'),
    ('None', None, 'refused'),
    ('str', '0.25', 'refused'),
    ('bytes', b'1', 'refused'),
    ('nan', math.nan, 'either'),
    ('inf', -math.inf, 'either'),
]
#: Where each parameter's value holds numbers: a path of indices to each number in it.
NUMBER_PARAMS = {'angle', 't', 'tol', 'length'}
#: Known, not yet refused (strict: a fix makes these fail, to be removed from here). A
#: vector or quaternion given as a mapping (unpacking reads its keys), a set (no order) or
#: bytes (unpacking reads ints) goes through the fast paths, which do not look at the
#: type: refusing them costs a type check on every call (measured about 13 ns with
#: ``value.__class__``, 4 % of axis_angle_to_quaternion). And canonical's fast path adds
#: 0.0 to x, y, z without an ordering test, so a complex x, y or z comes back as complex.
FAST_PATH_CONTAINERS = {'dict', 'set', 'frozenset', 'bytes', 'bytearray'}
KNOWN_GAP = pytest.mark.xfail(strict=True, reason='known gap, see FAST_PATH_CONTAINERS')
TEXT_PARAMS = {'frame', 'sequence'}


def _paths(value):
    """Yield the index path of every number inside ``value`` (nested tuples/lists)."""
    if isinstance(value, (tuple, list)):
        for index, item in enumerate(value):
            for path in _paths(item):
                yield (index,) + path
    elif not isinstance(value, (str, bool)):
        yield ()


def _replace(value, path, new):
    if not path:
        return new
    items = list(value)
    items[path[0]] = _replace(items[path[0]], path[1:], new)
    return type(value)(items)


def _containers(valid):
    """Yield (id, value, expectation) for wrong containers in place of ``valid``."""
    lists = isinstance(valid, list)   # poses, points: any length
    n = len(valid)
    first = valid[0]
    numbers = all(isinstance(v, (int, float)) for v in valid)
    if not lists:
        yield 'short', tuple(valid)[:-1], 'refused'
        yield 'long', tuple(valid) + (first,), 'refused'
        yield 'short-iterator', iter(tuple(valid)[:-1]), 'refused'
    yield 'iterator', iter(valid), 'same'
    yield 'list', list(valid), 'same'
    yield 'dict', {i + 1: v for i, v in enumerate(valid)}, 'refused'
    yield 'str', 'xyzw'[:n] if n <= 4 else 'x' * n, 'refused'
    if numbers:
        yield 'bytes', bytes(range(1, n + 1)), 'refused'
        yield 'bytearray', bytearray(range(1, n + 1)), 'refused'
        yield 'set', set(range(1, n + 1)), 'refused'
        yield 'frozenset', frozenset(range(1, n + 1)), 'refused'


def _cases():
    for name, function in _functions():
        for param in inspect.signature(function).parameters:
            if (name, param) in FLAGS or param in TEXT_PARAMS:
                continue
            valid = VALID[param]
            if param in NUMBER_PARAMS:
                for label, bad, expect in NUMBERS:
                    yield pytest.param(function, param, (), bad, expect,
                                       id=f'{name}-{param}-{label}')
                continue
            flat = all(isinstance(v, (int, float)) for v in valid)
            for label, bad, expect in _containers(valid):
                marks = [KNOWN_GAP] if flat and label in FAST_PATH_CONTAINERS else []
                yield pytest.param(function, param, None, bad, expect, marks=marks,
                                   id=f'{name}-{param}-{label}')
            for path in _paths(valid):
                where = ''.join(f'[{i}]' for i in path)
                for label, bad, expect in NUMBERS:
                    known = name == 'canonical' and path != (0,) and 'complex' in label
                    yield pytest.param(function, param, path, bad, expect,
                                       marks=[KNOWN_GAP] if known else [],
                                       id=f'{name}-{param}{where}-{label}')


def _call(function, kwargs):
    try:
        return 'answer', function(**kwargs)
    except rot.RotationError as error:
        return 'refused', error
    except Exception as error:  # noqa: B902 - the defect this test looks for
        return 'raised', error


def _same(a, b):
    """Return whether two answers are equal, nan equal to nan, in any nesting."""
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


@pytest.mark.parametrize('function, param, path, bad, expect', list(_cases()))
def test_a_bad_value_anywhere_is_refused_naming_the_argument(function, param, path, bad,
                                                             expect):
    kwargs = {p: VALID[p] for p in inspect.signature(function).parameters}
    given = bad if path is None else _replace(VALID[param], path, bad)
    kwargs[param] = given
    outcome, result = _call(function, kwargs)
    call = f'{function.__name__}({param}={given!r})'
    assert outcome != 'raised', f'{call} raised {result!r}'
    if expect in ('float', 'same'):
        # what the plain float (or the tuple) gives: the same answer or the same refusal
        plain = float(bad) if expect == 'float' else None
        kwargs[param] = (VALID[param] if expect == 'same' else
                         plain if path == () else _replace(VALID[param], path, plain))
        want, answer = _call(function, kwargs)
        assert outcome == want, f'{call}: {result!r}, with floats {answer!r}'
        assert _same(result, answer) if want == 'answer' else str(result) == str(answer), call
        return
    if outcome == 'refused':
        assert _names(result.field, param), f'{call}: {result}'
        assert str(result).startswith(result.field + ' ')
        assert '\n' not in str(result) and ' at 0x' not in str(result), str(result)
        return
    assert expect == 'either', f'{call} was accepted: {result!r}'


def test_every_number_parameter_is_swept():
    # a new public function's number parameter must be named here to be swept as one
    params = {p for _, f in _functions() for p in inspect.signature(f).parameters}
    numbers = {p for p in params if isinstance(VALID[p], float)}
    assert numbers == NUMBER_PARAMS


@pytest.mark.parametrize('call, field, text', [
    (lambda: rot.axis_angle_to_quaternion((1, 0, 0), HUGE), 'angle',
     'angle must be a number within the float range (about ±1.8e308), got '),
    (lambda: rot.quaternion_to_matrix((HUGE, 0, 0, 0)), 'quaternion',
     'quaternion must hold numbers within the float range'),
    (lambda: rot.axis_angle_to_quaternion((1, 0, 0), 1j), 'angle', 'angle must be a number'),
    (lambda: rot.axis_angle_to_rotation_vector((1, 0, 0), 1j), 'angle',
     'angle must be a number, got 1j'),
    (lambda: rot.axis_angle_to_rotation_vector((1.0, 0.0, 0.0), math.nan), 'angle',
     'angle nan is not finite'),
    (lambda: rot.axis_angle_to_rotation_vector((math.inf, 0.0, 0.0), 1.0), 'axis',
     'axis (inf, 0.0, 0.0) is not finite'),
    (lambda: rot.axis_angle_to_quaternion(iter([1, 0]), 1.0), 'axis',
     'axis must be 3 numbers, got an iterator that held another count'),
])
def test_the_values_found_by_hand_are_refused_naming_the_argument(call, field, text):
    with pytest.raises(rot.RotationError) as caught:
        call()
    assert caught.value.field == field
    assert str(caught.value).startswith(text)


def test_a_decimal_gives_what_its_float_gives():
    assert rot.axis_angle_to_quaternion((Decimal(1), 0, 0), Decimal('0.5')) == \
        rot.axis_angle_to_quaternion((1.0, 0.0, 0.0), 0.5)
    m = ((Decimal(0), Decimal(-1), 0), (1, 0, 0), (0, 0, 1))
    plain = ((0, -1, 0), (1, 0, 0), (0, 0, 1))
    assert rot.matrix_to_quaternion(m) == rot.matrix_to_quaternion(plain)
