"""
Shared pieces of :mod:`orientation_node.rotation`: the error, tolerances and checks.

The error type, the named tolerances and the input checks every public
function uses live here.

The checks are written for speed: a value is validated through the arithmetic the
function needs anyway (a norm that is ``0 < n < inf`` proves the components are
finite and not all zero), and only when that fast test fails does the slow path
work out which value was wrong and say so. The fast paths take a vector, quaternion
or matrix row only as a tuple or a list (``type(v) is tuple or type(v) is list``, the
cheapest test measured): anything else (a numpy array, an iterator, a mapping, a set,
bytes, a string, another sequence type) goes to the general path, :func:`floats`,
which converts the numbers to floats or refuses the value naming the argument.
"""

from collections.abc import Mapping, Set
from itertools import islice as _islice
import math
import numbers

# For type checkers only: the annotations are strings, and typing is never imported.
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Iterable, Sequence, Tuple, Type, TypeVar

    from ._types import Quaternion, QuaternionLike, RealLike, Vector3, Vector3Like

    _E = TypeVar('_E', bound='RotationError')

__all__ = [
    'RotationError',
    'ORTHONORMAL_TOLERANCE',
    'GIMBAL_LOCK_TOLERANCE',
    'ANTIPARALLEL_TOLERANCE',
    'UNIT_TOLERANCE',
    'IDENTITY_AXIS',
    'RotationOverflowError',
    'WXYZ',
    'quaternion_text',
]

#: Largest accepted Frobenius norm of ``R Rᵀ - I`` for a rotation matrix.
ORTHONORMAL_TOLERANCE = 1e-6
#: Distance [rad] of the middle Euler angle from its singular value (Tait-Bryan
#: ±π/2, proper Euler 0 or π) within which the angles are reported as gimbal-locked.
GIMBAL_LOCK_TOLERANCE = 1e-9
#: Below this value of ``|a/|a| + b/|b||`` two vectors count as antiparallel in
#: :func:`rotation_between`.
ANTIPARALLEL_TOLERANCE = 1e-12
#: Default tolerance of :func:`is_unit` on ``| |q| - 1 |``.
UNIT_TOLERANCE = 1e-9
#: The axis reported for the identity rotation (angle 0), where any axis is valid.
IDENTITY_AXIS = (1.0, 0.0, 0.0)

# Safe ranges of the fast paths (private: they change no answer beyond the documented
# accuracy, only which path computes it; at the upper ones, scaling down can round away
# the low bits of components far below the norm). Inside them no square, product or
# quotient can under- or overflow; outside, the slow path rescales by an exact power of
# two first. The public functions' fast paths write these values as literals (a constant
# loads faster than a global; test_rotation_fast_paths.py holds the two to each other).
#: Squared norms in (SAFE_SQUARED_MIN, SAFE_SQUARED_MAX) are used as they are: 1e±290
#: leaves ~18 decades of headroom to the float limits (1e-308 normal, 1.8e308).
SAFE_SQUARED_MIN = 1e-290
SAFE_SQUARED_MAX = 1e290
#: Norms in (SAFE_NORM_MIN, SAFE_NORM_MAX) are divided by directly: their squares
#: (1e±300) are still normal floats, so ``hypot`` and the quotients are exact to rounding.
SAFE_NORM_MIN = 1e-150
SAFE_NORM_MAX = 1e150

_INF = math.inf
_hypot = math.hypot
_isfinite = math.isfinite
# 2**600 and 2**-600: exact power-of-two scalings used to bring huge or tiny
# vectors into range before normalizing them.
_UP = 2.0 ** 600
_DOWN = 2.0 ** -600


class RotationError(ValueError):
    """
    A value is not a valid input for a rotation operation.

    ``field`` names the argument that was wrong (``'axis'``, ``'angle'``,
    ``'quaternion'``, ``'matrix'``, ``'sequence'``, ...) and ``detail`` says what
    was wrong with which value; ``str(error)`` is ``'<field> <detail>'``.

    A quaternion the text quotes is kept as its numbers in ``quoted`` (each
    ``(w, x, y, z)``) and printed with its components labelled, scalar first,
    ``(w=1.0, x=nan, y=0.0, z=0.0)``; :meth:`detail_in` prints them in another
    order (message order, ``x, y, z, w``), so a caller that received ``x, y, z, w``
    sees its numbers as it gave them.

    >>> error = RotationError('q', '{} is not finite', quoted=[(1.0, math.nan, 0.0, 0.0)])
    >>> str(error)
    'q (w=1.0, x=nan, y=0.0, z=0.0) is not finite'
    >>> error.detail_in((('x', 1), ('y', 2), ('z', 3), ('w', 0)))
    '(x=nan, y=0.0, z=0.0, w=1.0) is not finite'
    """

    def __init__(self, field: str, detail: str,
                 quoted: 'Iterable[Iterable[object]]' = ()) -> None:
        """
        Build the error from the argument name and what was wrong with it.

        :param field: the argument's name
        :param detail: the text after the name; with ``quoted``, it holds one ``{}``
            where each quoted quaternion goes
        :param quoted: the quaternions ``(w, x, y, z)`` the text quotes, in order
        """
        self.field = field
        self.quoted = tuple(tuple(q) for q in quoted)
        self._template = detail
        self.detail = self.detail_in(WXYZ)
        super().__init__(f'{field} {self.detail}')

    def detail_in(self, layout: 'Sequence[Tuple[str, int]]') -> str:
        """Return ``detail`` with the quoted quaternions labelled in ``layout`` order."""
        if not self.quoted:
            return self._template
        return self._template.format(*(quaternion_text(q, layout) for q in self.quoted))

    def renamed(self: '_E', field: str) -> '_E':
        """Return the same error (same type, same quoted values) naming ``field`` instead."""
        return type(self)(field, self._template, self.quoted)


class RotationOverflowError(RotationError):
    """
    Finite inputs whose result (or a step on the way to it) exceeds the float range.

    Raised where no rescaling can give the answer, e.g. the product of two
    quaternions of norm 1e200; a caller that can rescale tells it apart by type.
    """


#: How a quaternion is quoted in a message: ``(label, index in (w, x, y, z))`` for each
#: component, in the order printed. The library's own order, scalar first.
WXYZ = (('w', 0), ('x', 1), ('y', 2), ('z', 3))


def _number_text(v: 'Any') -> str:
    try:
        return repr(float(v))
    except (TypeError, ValueError):
        return repr(v)


def quaternion_text(q: 'Sequence[object]',
                    layout: 'Iterable[Tuple[str, int]]' = WXYZ) -> str:
    """
    Return the quaternion ``q = (w, x, y, z)`` as labelled text in the order ``layout`` gives.

    >>> quaternion_text((1.0, math.nan, 0.0, 0.0))
    '(w=1.0, x=nan, y=0.0, z=0.0)'
    >>> quaternion_text((1, 2, 3, 4), (('x', 1), ('y', 2), ('z', 3), ('w', 0)))
    '(x=2.0, y=3.0, z=4.0, w=1.0)'

    :param q: four values, scalar first (non-numbers are quoted by ``repr``)
    :param layout: ``(label, index into q)`` pairs, in the order to print them
    """
    return '(' + ', '.join(f'{label}={_number_text(q[i])}' for label, i in layout) + ')'


def short_repr(value: object, limit: int = 40) -> str:
    """
    Return ``repr(value)`` cut to ``limit`` characters for an error message.

    >>> short_repr('x' * 100)
    "'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx..."
    """
    text = f'memoryview({value.tobytes()!r})' if isinstance(value, memoryview) else repr(value)
    if len(text) > limit:
        text = text[:limit - 3] + '...'
    return text


def _fmt(values: 'Iterable[Any]') -> str:
    """Format a short sequence of numbers for an error message."""
    try:
        return '(' + ', '.join(repr(float(v)) for v in values) + ')'
    except (TypeError, ValueError):
        return repr(values)


def _norm_error(field: str, values: 'Sequence[RealLike]', otherwise: str = 'is zero',
                kind: 'Type[RotationError]' = RotationError) -> RotationError:
    """
    Return the RotationError for values of which one is not finite.

    When all are finite, the error is a ``kind`` and says ``otherwise`` (by default:
    the vector is zero). Four values are quoted as a quaternion ``(w, x, y, z)``.
    """
    if len(values) == 4:
        text, quoted = '{}', [values]
    else:
        text, quoted = _fmt(values), ()  # type: ignore[assignment]  # a list or ()
    for v in values:
        if not _isfinite(v):
            return RotationError(field, f'{text} is not finite', quoted)
    return kind(field, f'{text} {otherwise}', quoted)


def rotation_parts(q: 'QuaternionLike') -> 'Tuple[RealLike, RealLike, RealLike, RealLike, float]':
    """
    Return ``(w, x, y, z, n2)`` of a rotation quaternion, ``n2 = |q|²`` in a safe range.

    The fast path of every function that uses ``q`` as a rotation scaled by
    ``1 / |q|²``; a ``q`` whose squared norm would under- or overflow is replaced
    by its unit direction (``n2 = 1``).

    >>> rotation_parts((0.0, 0.0, 0.0, 2.0))
    (0.0, 0.0, 0.0, 2.0, 4.0)
    >>> rotation_parts((0.0, 0.0, 0.0, 1e200))
    (0.0, 0.0, 0.0, 1.0, 1.0)

    :raises RotationError: if ``q`` is zero, not finite or not four numbers
    """
    if type(q) is not tuple and type(q) is not list:
        return rotation_parts(floats(q, 'quaternion', 4))
    try:
        w, x, y, z = q
        n2 = 0.0 + w * w + x * x + y * y + z * z   # 0.0 first: a Decimal raises here
        if SAFE_SQUARED_MIN < n2 < SAFE_SQUARED_MAX:
            return w, x, y, z, n2
    except (TypeError, ValueError, ArithmeticError):
        return rotation_parts(floats(q, 'quaternion', 4))
    w, x, y, z = unit4((w, x, y, z))
    return w, x, y, z, 1.0


def _scaled_norm(field: str, values: 'Sequence[RealLike]') -> 'Tuple[float, float]':
    """
    Return ``(scale, norm)`` for a vector whose plain norm under- or overflowed.

    The components times ``scale`` (an exact power of two) have the norm ``norm``,
    which is finite and non-zero. Raise RotationError for zero or non-finite input.
    """
    for v in values:
        if not _isfinite(v):
            raise _norm_error(field, values)
    n = _hypot(*values)
    if n == 0.0:
        raise _norm_error(field, values)
    scale = _UP if n < 1.0 else _DOWN
    n = _hypot(*[v * scale for v in values])
    if n == 0.0:  # pragma: no cover - below 2**-600 only subnormals remain, and those scale up
        raise _norm_error(field, values)
    return scale, n


def unit3(v: 'Vector3Like', field: str = 'vector') -> 'Vector3':
    """
    Return the unit vector of a non-zero finite 3-vector.

    Never overflows or underflows: ``(1e-320, 0, 0)`` and ``(1e308, 1e308, 0)``
    have unit results.

    >>> unit3((0.0, 3.0, 4.0))
    (0.0, 0.6, 0.8)

    :param v: three finite numbers, not all zero
    :param field: name of the argument for error messages
    :returns: ``(x, y, z)`` with norm 1
    :raises RotationError: if ``v`` is not three numbers, is zero or is not finite
    """
    if type(v) is not tuple and type(v) is not list:
        return unit3(floats(v, field, 3), field)
    try:
        x, y, z = v
        n = _hypot(x, y, z)
        if SAFE_NORM_MIN < n < SAFE_NORM_MAX:
            return (x / n, y / n, z / n)
    except (TypeError, ValueError, ArithmeticError):
        return unit3(floats(v, field, 3), field)
    x, y, z = floats((x, y, z), field, 3)   # Decimals: the scaled path computes with floats
    scale, n = _scaled_norm(field, (x, y, z))
    return (x * scale / n, y * scale / n, z * scale / n)


def unit4(q: 'QuaternionLike', field: str = 'quaternion') -> 'Quaternion':
    """
    Return ``q / |q|`` for a non-zero finite 4-sequence, without overflow or underflow.

    >>> unit4((0.0, 0.0, -1e-320, 0.0))
    (0.0, 0.0, -1.0, 0.0)

    :param q: four finite numbers, not all zero
    :param field: name of the argument for error messages
    :returns: ``(w, x, y, z)`` with norm 1 (the sign is kept)
    :raises RotationError: if ``q`` is not four numbers, is zero or is not finite
    """
    if type(q) is not tuple and type(q) is not list:
        return unit4(floats(q, field, 4), field)
    try:
        w, x, y, z = q
        n = _hypot(w, x, y, z)
        if SAFE_NORM_MIN < n < SAFE_NORM_MAX:
            return (w / n, x / n, y / n, z / n)
    except (TypeError, ValueError, ArithmeticError):
        return unit4(floats(q, field, 4), field)
    w, x, y, z = floats((w, x, y, z), field, 4)   # Decimals: the scaled path computes with floats
    scale, n = _scaled_norm(field, (w, x, y, z))
    return (w * scale / n, x * scale / n, y * scale / n, z * scale / n)


def finite3(v: 'Vector3Like', field: str = 'vector') -> 'Vector3':
    """
    Return a finite 3-vector as a tuple.

    >>> finite3([1.0, 2.0, 3.0])
    (1.0, 2.0, 3.0)

    :raises RotationError: if ``v`` is not three finite numbers
    """
    if type(v) is not tuple and type(v) is not list:
        return finite3(floats(v, field, 3), field)
    try:
        x, y, z = v
        s = 0.0 + x + y + z   # 0.0 first: a huge int or a Decimal raises here
        if s - s <= 0.0:   # an ordering, which complex values do not have
            return (x, y, z)
    except (TypeError, ValueError, ArithmeticError):
        return finite3(floats(v, field, 3), field)
    # inf - inf or nan: some component is not finite (or the sum overflowed).
    for c in (x, y, z):
        if not _isfinite(c):
            raise RotationError(field, f'{_fmt((x, y, z))} is not finite')
    return (x, y, z)


#: What is never a number nor a sequence of numbers, though ``float()`` or unpacking
#: reads it: text and bytes (and, as sequences, mappings, whose keys unpacking reads, and
#: sets, which have no order).
_TEXT = (str, bytes, bytearray, memoryview)
_NOT_SEQUENCES = (str, bytes, bytearray, memoryview, Mapping, Set)
_FLOAT_RANGE = 'within the float range (about ±1.8e308)'


def _to_float(value: 'Any') -> float:
    """Return ``float(value)`` of a real number; raise TypeError, or OverflowError if too large."""
    # (the ignore: after `or`, mypy checks getattr's default against the bool on its left)
    if isinstance(value, _TEXT) or getattr(value, 'ndim', 0) or (  # type: ignore[arg-type]
            isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real)):
        raise TypeError(value)   # text, an array (also of one number), a complex
    try:
        return float(value)
    except ValueError:   # a Decimal signalling NaN
        raise TypeError(value) from None


def real(value: object, field: str) -> float:
    """
    Return ``float(value)`` if ``value`` is a real number, the library's one rule for numbers.

    A real number is what ``float()`` converts, text and bytes aside: int, bool, float,
    Fraction, Decimal, numpy's scalars. A complex number (also one with a zero imaginary
    part), a string, bytes, None and an int beyond the float range are refused. The slow
    path of every function: its fast path computes with the values as given and comes
    here only when that raised.

    >>> real(10 ** 3, 'angle')
    1000.0

    :raises RotationError: naming ``field`` if ``value`` is not a real number
    """
    try:
        return _to_float(value)
    except OverflowError:
        raise RotationError(field, f'must be a number {_FLOAT_RANGE}, got '
                            f'{short_repr(value)}') from None
    except TypeError:
        raise number_error(field, value) from None


def _at_most(value: 'Any', length: int) -> 'Tuple[Any, ...]':
    """
    Return the items of ``value`` as a tuple; of one without a length, at most ``length + 1``.

    An iterator may never end (``itertools.count()``): one item past ``length`` is enough to
    refuse it.
    """
    if hasattr(value, '__len__'):
        return tuple(value)
    return tuple(_islice(value, length + 1))


def floats(value: 'Any', field: str, length: int) -> 'Tuple[float, ...]':
    """
    Return the ``length`` numbers of ``value`` as floats, or raise the RotationError saying why.

    The slow path of the functions that take vectors and quaternions (see :func:`real`).
    An iterator is read once: one the fast path already read from cannot be read again,
    so its error says what was left.

    >>> floats([1, 2, 3], 'axis', 3)
    (1.0, 2.0, 3.0)

    :raises RotationError: naming ``field`` if ``value`` is not ``length`` real numbers
    """
    if isinstance(value, _NOT_SEQUENCES):
        raise RotationError(field, f'must be a sequence of {length} numbers, got '
                            f'{short_repr(value)}')
    try:
        iterator = iter(value) is value
        items = _at_most(value, length)
    except TypeError:
        raise RotationError(field, f'must be a sequence of {length} numbers, got '
                            f'{short_repr(value)}') from None
    if len(items) != length:
        if len(items) > length and not hasattr(value, '__len__'):
            raise RotationError(field, f'must be a sequence of {length} numbers, got more '
                                f'than {length}')
        if iterator:
            raise RotationError(field, f'must be {length} numbers, got an iterator that held '
                                'another count or a value that is not a number (an iterator '
                                'cannot be read again to say which)')
        raise RotationError(field, f'must have {length} elements, got {len(items)}')
    try:
        return tuple([_to_float(v) for v in items])
    except OverflowError:
        raise RotationError(field, f'must hold numbers {_FLOAT_RANGE}, got '
                            f'{short_repr(items)}') from None
    except TypeError:
        if length == 4:
            raise RotationError(field, 'must hold numbers only, got {}', quoted=[items]) from None
        raise RotationError(field, f'must hold numbers only, got {items!r}') from None


def given(value: 'Any') -> str:
    """
    Return ``value`` for an error message: its short repr, or what an iterator was.

    >>> given(iter([1.0, 2.0]))
    'an iterator (read once: what it held cannot be shown again)'
    """
    try:
        if iter(value) is value:
            return 'an iterator (read once: what it held cannot be shown again)'
    except TypeError:
        pass
    return short_repr(value)


def number_error(field: str, value: object) -> RotationError:
    """Return the RotationError for ``value`` given as ``field`` where a number belongs."""
    return RotationError(field, f'must be a number, got {value!r}')


def finite_number(a: 'RealLike', field: str) -> float:
    """
    Return ``a`` as a float if it is a finite real number (see :func:`real`).

    >>> finite_number(0.5, 'angle')
    0.5

    :raises RotationError: if ``a`` is not a finite number
    """
    try:
        f = a * 1.0   # a float (a Decimal raises; numpy's keep their type)
        if f - f <= 0.0:   # an ordering, which complex values do not have
            if type(f) is float or not getattr(f, 'ndim', 0):   # not an array of numbers
                return f  # type: ignore[no-any-return]  # a float or a numpy float
            return finite_number(real(a, field), field)
    except (TypeError, ValueError, ArithmeticError):
        return finite_number(real(a, field), field)
    raise RotationError(field, f'{a!r} is not finite')


def canonical(q: 'QuaternionLike') -> 'Quaternion':
    """
    Return the one of ``q`` and ``-q`` with ``w >= 0``, the tie at ``w == 0`` broken.

    Tie-break at ``w == 0`` (rotations by exactly π): the first non-zero of
    ``x, y, z`` is made positive (:func:`flip_at_pi`). ``-0.0`` components become
    ``0.0``. (Axis-angle outputs apply the same tie-break to every result whose angle
    is the float ``math.pi``, also where ``w`` is a tiny non-zero; see
    :func:`orientation_node.rotation.quaternion_to_axis_angle`.)

    >>> canonical((-0.5, 0.5, -0.5, 0.5))
    (0.5, -0.5, 0.5, -0.5)
    >>> canonical((0.0, 0.0, -1.0, 0.0))
    (0.0, 0.0, 1.0, 0.0)

    :raises RotationError: if ``q`` is not four numbers
    """
    if type(q) is not tuple and type(q) is not list:
        return canonical(floats(q, 'quaternion', 4))
    try:
        w, x, y, z = q
        # x, y, z are compared, an ordering, which complex values do not have (it raises);
        # the literal 1e999 is the float inf (a constant loads faster than a global)
        if w > 0.0:
            if x < 1e999 and y < 1e999 and z < 1e999:
                return (w + 0.0, x + 0.0, y + 0.0, z + 0.0)
        elif w < 0.0:
            if x < 1e999 and y < 1e999 and z < 1e999:
                return (0.0 - w, 0.0 - x, 0.0 - y, 0.0 - z)
        # w is 0 or nan, or one of x, y, z is not finite: each is still compared
        min(x, y, z)
        if w < 0.0 or (w == 0.0 and flip_at_pi(x, y, z)):
            return (0.0 - w, 0.0 - x, 0.0 - y, 0.0 - z)
        return (w + 0.0, x + 0.0, y + 0.0, z + 0.0)
    except (TypeError, ValueError, ArithmeticError):
        return canonical(floats(q, 'quaternion', 4))


def flip_at_pi(x: 'RealLike', y: 'RealLike', z: 'RealLike') -> bool:
    """
    Return True if the axis ``(x, y, z)`` of a π rotation must be negated to be canonical.

    At π, ``u`` and ``-u`` are the same rotation; the canonical one has its first
    non-zero component positive.

    >>> flip_at_pi(-1.0, 0.0, 0.0), flip_at_pi(0.0, 0.5, -0.5)
    (True, False)
    """
    return x < 0.0 or (x == 0.0 and (y < 0.0 or (y == 0.0 and z < 0.0)))
