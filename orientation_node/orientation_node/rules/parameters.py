"""
The node's parameters as one table: names, defaults, what each accepts, and the checks.

Each row of :data:`PARAMETERS` holds a parameter's name, default, description,
read-only flag, accepted choices or range, and its check; the declarations and
``ros2 param describe`` descriptors (:mod:`orientation_node.ros.parameters`), the
validation, ``DEFAULTS`` and the tests of config/orientation_node.yaml and of the
parameter page all read it. The callbacks read the cached :class:`Settings`
instead of the parameter server.

:func:`validate_all` checks a set of values as a whole, the same at start and for a
later ``ros2 param set``: a request that sets several parameters is checked as a
whole (frame_id and child_frame_id can be swapped in one call); an invalid value is
refused with a reason naming the parameter and the value.

What was given at start is read here too: :func:`parameter_sources` lists the ``-p``
rules and ``--params-file`` files of a command line in the order given,
:func:`rule_entries` and :func:`file_entries` read their values as rcl types them, and
:func:`last_given` keeps, per parameter, the value of the last one given, whatever its
type (rcl keeps one value per type and rclpy takes the first of bool, integer, double,
string: ``--params-file f.yaml -p tf_rate:=abc`` would read 20.0 from the file).
Plain functions: no rclpy, no message types.
"""

import array
import dataclasses
import math
import re
import sys

import yaml

from orientation_node import rotation as rot
from orientation_node.rules.layouts import quaternion_from_xyzw, XYZW
from orientation_node.rules.policy import (check_frame_id, check_sequence, COMPOSITIONS,
                                           NORMALIZE_TOLERANCE)

__all__ = ['Settings', 'validate', 'validate_all', 'PARAMETERS', 'Spec', 'DEFAULTS',
           'EXECUTORS', 'MAX_REQUEST_ELEMENTS', 'check_type', 'type_words', 'range_text',
           'parameter_sources', 'ros_arguments',
           'file_entries', 'rule_entries', 'node_name_matches',
           'last_given', 'unchanged']

#: The default of max_request_elements: the largest object-array request whose take and
#: send keep /tf's largest gap within 2/tf_rate at the default rate (docs/benchmarks.md).
MAX_REQUEST_ELEMENTS = 100_000
#: The accepted values of the executor parameter.
EXECUTORS = ('single_threaded', 'events')


@dataclasses.dataclass(frozen=True)
class Spec:
    """One parameter: what it is, what it accepts, and how a value is checked."""

    name: str
    default: object
    description: str
    read_only: bool = False
    #: the accepted values of a few-valued string parameter
    choices: tuple = ()
    #: ``(low, high)`` inclusive, for a number; also the descriptor's range
    value_range: tuple = ()
    #: extra text for ``additional_constraints`` (choices and ranges write their own)
    constraints: str = ''
    #: ``check(spec, value) -> {Settings field: value}``; None: store as is
    check: object = None


def _frame(spec, value):
    return {spec.name: check_frame_id(spec.name, value)}


def _sequence(spec, value):
    return {spec.name: check_sequence(value, spec.name)}


def _finite_list(name, value, length):
    values = list(value)
    if len(values) != length:
        raise ValueError(f'{name} must have {length} elements, got {len(values)}')
    for v in values:
        if not math.isfinite(v):
            raise ValueError(f'{name} {values} has a non-finite element {v!r}')
    return values


def _position(spec, value):
    return {'initial_position': tuple(_finite_list(spec.name, value, 3))}


def _orientation(spec, value):
    xyzw = _finite_list(spec.name, value, 4)
    try:
        q = rot.normalize(quaternion_from_xyzw(xyzw))
    except rot.RotationError:
        quoted = rot.quaternion_text(quaternion_from_xyzw(xyzw), XYZW)   # as the user gave it
        raise ValueError(f'{spec.name} {quoted} is zero: not a rotation') from None
    return {'initial_orientation': q}


#: Every parameter of the node, in declaration order.
PARAMETERS = (
    Spec('frame_id', 'world',
         'header.frame_id of the published pose, markers and /tf transform; not empty, no '
         "whitespace at either end, no leading '/' (tf2 refuses it), not equal to "
         'child_frame_id.', check=_frame),
    Spec('composition', 'fixed',
         "How input rotations compose into the pose: 'fixed' (q = q_new q, about the world "
         "axes), 'moving' (q = q q_new, about the pose's own axes) or 'replace' (follow mode: "
         "each input sets the pose's orientation, the position stays). Also the default frame "
         "of ~/compose_poses, which composes only ('replace' makes an empty frame an error).",
         choices=COMPOSITIONS),
    Spec('euler_sequence', 'xyz',
         "Euler sequence used when a request or message leaves it empty: three letters from "
         "'xyz', lower case extrinsic, upper case intrinsic (e.g. 'xyz' = roll-pitch-yaw, "
         "'ZYX', 'zxz').", constraints='one of ' + ', '.join(rot.SEQUENCES), check=_sequence),
    Spec('initial_pose.position', [0.0, 0.0, 0.0],
         'Position [m] x, y, z of the composed pose at start and after ~/reset. Changes take '
         'effect at the next ~/reset.', constraints='3 finite numbers [m]', check=_position),
    Spec('initial_pose.orientation', [0.0, 0.0, 0.0, 1.0],
         'Orientation x, y, z, w (geometry_msgs order) of the composed pose at start and '
         'after ~/reset; non-zero, normalized. Changes take effect at the next ~/reset.',
         constraints='4 finite numbers x, y, z, w, not all zero', check=_orientation),
    Spec('normalize_tolerance', NORMALIZE_TOLERANCE,
         'Quaternion or Euler-parameter inputs whose norm differs from 1 by more than this are '
         'normalized and the caller is told (topics: a throttled warning), or refused when '
         'strict is true.', value_range=(0.0, 1.0)),
    Spec('strict', False,
         'If true, refuse inputs whose norm is off 1 by more than normalize_tolerance instead '
         'of normalizing them.'),
    Spec('qos_depth', 10,
         "History depth of the published topics (reliable, keep last), and of the subscribed "
         "ones when input_history is 'keep_last'. Read-only: set it at start-up.",
         read_only=True, value_range=(1, 10000)),
    Spec('max_request_elements', MAX_REQUEST_ELEMENTS,
         'Largest number of points, poses or fractions one rotate_points, compose_poses or '
         'interpolate request may hold; larger requests are refused with a message (point '
         'clouds of any size go through rotate_cloud). Far above the default a call takes '
         'seconds (docs/benchmarks.md) and may outlast the wait of a stop.',
         value_range=(1, 100_000_000)),
    Spec('publish_markers', True,
         "Publish visualization_msgs/MarkerArray on markers (transient local) with each pose: "
         "the composed pose's axes as red, green, blue arrows and the last input's rotation "
         'axis as a yellow arrow, in frame_id.'),
    Spec('publish_tf', True,
         'Broadcast the composed pose on /tf (tf2_msgs/TFMessage) as frame_id -> '
         'child_frame_id: at start, on every change, and re-stamped at tf_rate.'),
    Spec('child_frame_id', 'orientation',
         'child_frame_id of the broadcast transform (the frame of the composed pose); not '
         "empty, no whitespace at either end, no leading '/' (tf2 refuses it), not equal to "
         'frame_id.', check=_frame),
    Spec('tf_rate', 20.0,
         'Rate [Hz] at which the transform on /tf is re-stamped with the current time: the '
         'newest one is at most 1/tf_rate old, so a tf2 lookup at "now" succeeds with a '
         'timeout of at least 1/tf_rate; 0 = only on change.',
         value_range=(0.0, 10000.0)),
    Spec('executor', 'single_threaded',
         "Executor that spins the node: 'single_threaded' (rclpy's SingleThreadedExecutor, "
         "the stable default) or 'events' (rclpy.experimental.EventsExecutor: faster, but "
         'experimental, with open crash reports in this rclpy line). Read-only: set it at '
         'start-up.', read_only=True, choices=EXECUTORS),
    Spec('input_history', 'keep_all',
         "History of the subscribed topics: 'keep_all' (every input is kept until the node "
         "has taken it, since each one changes the composed pose) or 'keep_last' (the last "
         'qos_depth inputs; older ones are dropped when the node falls behind). Read-only: '
         'set it at start-up.', read_only=True, choices=('keep_all', 'keep_last')),
    Spec('publish_euler', True,
         'Publish the Euler angles [rad] of each input rotation on euler, and of each '
         "re-framed Imu stream's orientation on <output>/euler, as geometry_msgs/"
         'Vector3Stamped: x, y, z = the first, second, third angle of euler_sequence (xyz: '
         'roll, pitch, yaw); only while someone subscribes.'),
    Spec('publish_diagnostics', True,
         "Publish the node's health on /diagnostics (diagnostic_msgs/DiagnosticArray) at 1 Hz: "
         'one status named after the node with the input and output rate [Hz] of each topic, '
         'the inputs dropped and the service calls refused since start, the last reason of '
         'each; level WARN while inputs are being dropped, else OK. false: no /diagnostics.'),
)
_BY_NAME = {spec.name: spec for spec in PARAMETERS}
#: Default value of every parameter (the same as config/orientation_node.yaml).
DEFAULTS = {spec.name: spec.default for spec in PARAMETERS}
_FRAMES = ('frame_id', 'child_frame_id')
_KINDS = {bool: 'true or false', int: 'an integer', str: 'a string',
          float: 'a floating-point number (with a decimal point, e.g. 1.0)'}


def check_type(name, default, value, counted=True):
    """
    Raise ValueError unless ``value`` has the type of ``default``, in the user's terms.

    The one wording of a value of the wrong type, for the node's parameters and the
    streams', at start and at run time: ``tf_rate must be a floating-point number
    (with a decimal point, e.g. 1.0), got 20``. A list of numbers names its length
    when ``counted`` (the parameter has one length).
    """
    if isinstance(value, array.array):   # as rclpy hands over an array from a request
        value = list(value)
    what = type_words(default, counted)
    if isinstance(default, (list, array.array)):
        element = type(default[0]) if default else str
        ok = not isinstance(value, (str, bytes)) and hasattr(value, '__iter__') and all(
            type(v) is element for v in value)
    else:
        ok = type(value) is type(default)
    if not ok:
        raise ValueError(f'{name} must be {what}, got {value!r}')


def type_words(default, counted):
    """Return what a value of ``default``'s type is, in the user's terms (see check_type)."""
    if not isinstance(default, (list, array.array)):
        return _KINDS[type(default)]
    if not default or type(default[0]) is str:
        return 'a list of strings (e.g. [a, b])'
    count = f'{len(default)} ' if counted else ''
    return f'a list of {count}floating-point numbers (each with a decimal point, e.g. 0.0)'


def _fields(spec, value):
    """Return the :class:`Settings` fields of one parameter value, or raise ValueError."""
    check_type(spec.name, spec.default, value)
    if spec.choices and value not in spec.choices:
        raise ValueError(f'{spec.name} {value!r} is not one of {_one_of(spec)}')
    if spec.value_range:
        low, high = spec.value_range
        if not (math.isfinite(value) and low <= value <= high):
            raise ValueError(
                f'{spec.name} {value!r} is outside {range_text(spec)} (or not finite)')
    if spec.check is not None:
        return spec.check(spec, value)
    return {spec.name: value}


def _check_together(before, after):
    """Raise ValueError if ``after`` breaks a rule between parameters; name what changed."""
    if after.frame_id == after.child_frame_id:
        changed = [name for name in _FRAMES if getattr(after, name) != getattr(before, name)]
        if len(changed) == 1:
            other = _FRAMES[1 - _FRAMES.index(changed[0])]
            raise ValueError(f'{changed[0]} {after.frame_id!r} must differ from {other} (a '
                             'transform from a frame to itself)')
        raise ValueError(f'frame_id and child_frame_id are both {after.frame_id!r}: they '
                         'must differ (a transform from a frame to itself)')


#: The Settings of every default, through the same checks as any other value.
_DEFAULT_FIELDS = {k: v for spec in PARAMETERS for k, v in _fields(spec, spec.default).items()}


@dataclasses.dataclass(frozen=True)
class Settings:
    """
    The validated parameter values, cached for the callbacks.

    ``Settings()`` holds the defaults of :data:`PARAMETERS`, passed through the same
    checks as any value (so ``initial_orientation`` is the table's x, y, z, w default
    as a unit ``(w, x, y, z)``).
    """

    frame_id: str = _DEFAULT_FIELDS['frame_id']
    composition: str = _DEFAULT_FIELDS['composition']
    euler_sequence: str = _DEFAULT_FIELDS['euler_sequence']
    initial_position: tuple = _DEFAULT_FIELDS['initial_position']
    initial_orientation: tuple = _DEFAULT_FIELDS['initial_orientation']   # (w, x, y, z), unit
    normalize_tolerance: float = _DEFAULT_FIELDS['normalize_tolerance']
    strict: bool = _DEFAULT_FIELDS['strict']
    qos_depth: int = _DEFAULT_FIELDS['qos_depth']
    max_request_elements: int = _DEFAULT_FIELDS['max_request_elements']
    publish_markers: bool = _DEFAULT_FIELDS['publish_markers']
    publish_tf: bool = _DEFAULT_FIELDS['publish_tf']
    child_frame_id: str = _DEFAULT_FIELDS['child_frame_id']
    tf_rate: float = _DEFAULT_FIELDS['tf_rate']
    executor: str = _DEFAULT_FIELDS['executor']
    input_history: str = _DEFAULT_FIELDS['input_history']
    publish_euler: bool = _DEFAULT_FIELDS['publish_euler']
    publish_diagnostics: bool = _DEFAULT_FIELDS['publish_diagnostics']

    @property
    def initial_pose(self):
        """Return the initial pose as ``(position, (w, x, y, z))``."""
        return (self.initial_position, self.initial_orientation)


def validate_all(settings, values):
    """
    Return ``settings`` with every parameter of ``values`` (name -> value) set, or raise.

    A pure function: no ROS, no side effects. Each value is checked alone (type,
    choices, range, its own rule), then the result as a whole (frame_id differs from
    child_frame_id), so values given together (a params file, one request) are judged
    on the state they make together, never on a half-applied one. The ValueError
    names the parameter and the refused value; a broken rule between parameters
    names the ones ``values`` changes (at start: those given other than their
    default). Names not in :data:`PARAMETERS` (use_sim_time, ...) are others'
    to check and are skipped. When several values are wrong, the error names each, in
    the order given, joined by '; '.
    """
    fields = {}
    wrong = []
    for name, value in values.items():
        spec = _BY_NAME.get(name)
        if spec is not None:
            try:
                fields.update(_fields(spec, value))
            except ValueError as error:
                wrong.append(str(error))
    if wrong:
        raise ValueError('; '.join(wrong))
    result = dataclasses.replace(settings, **fields)
    _check_together(settings, result)
    return result


def validate(settings, name, value):
    """Return ``settings`` with parameter ``name`` set to ``value``, or raise ValueError."""
    return validate_all(settings, {name: value})


def _one_of(spec):
    return ', '.join(repr(choice) for choice in spec.choices)


def range_text(spec):
    """Return ``'low <= value <= high'`` of a parameter with a range (else '')."""
    if not spec.value_range:
        return ''
    low, high = spec.value_range
    return f'{low:g} <= value <= {high:g}'


# ------------------------------------------------------------------ what was given at start

#: The ROS arguments that give a parameter value (rcl's arguments.h).
_PARAMETER_FLAGS = ('-p', '--param', '--params-file')
#: Every ROS argument that takes the next argument as its value (rcl's arguments.h).
_FLAGS_WITH_VALUE = frozenset(_PARAMETER_FLAGS + (
    '-r', '--remap', '-e', '--enclave', '--log-level', '--log-file-name', '--log-config-file'))


def ros_arguments(argv):
    """
    Return ``(flag, value)`` of every ROS argument of ``argv`` that takes a value, in order.

    Read as rcl reads a command line: only inside ``--ros-args`` sections (a ``--``
    ends one), each flag of :data:`_FLAGS_WITH_VALUE` taking the next argument as its
    value (None when the command line ends first), so a remap rule or a log file name is
    never taken for a parameter.
    """
    found = []
    inside = False
    tokens = iter(argv)
    for token in tokens:
        if token == '--ros-args':
            inside = True
        elif not inside:
            continue
        elif token == '--':
            inside = False
        elif token in _FLAGS_WITH_VALUE:
            found.append((token, next(tokens, None)))
    return found


def parameter_sources(argv):
    """Return ``(flag, value)`` of each ``-p`` rule and ``--params-file`` of ``argv``, in order."""
    return [(flag, value) for flag, value in ros_arguments(argv)
            if flag in _PARAMETER_FLAGS and value is not None]


class _Loader(yaml.SafeLoader):
    """PyYAML's safe parser; each scalar remembers whether rcl reads it as a string as is."""

    def compose_scalar_node(self, anchor):
        tag = self.peek_event().tag
        node = super().compose_scalar_node(anchor)
        # rcl (rcl_yaml_param_parser's get_value) takes a quoted scalar or one tagged !!str
        # as a string; any other scalar is typed by its text alone (_typed)
        node.text_only = node.style in ('"', "'") or (
            tag not in (None, '!') and node.tag == 'tag:yaml.org,2002:str')
        return node


_RCL_TRUE = frozenset('Y y yes Yes YES true True TRUE on On ON'.split())
_RCL_FALSE = frozenset('N n no No NO false False FALSE off Off OFF'.split())
_RCL_SPECIAL = {f'{sign}.{word}': float(f'{sign or "+"}{word.lower()}')
                for sign in ('', '+', '-') for word in ('inf', 'Inf', 'INF')}
_RCL_SPECIAL.update({f'.{word}': math.nan for word in ('nan', 'NaN', 'NAN')})
# what C's strtoll(text, &end, 0) and strtod(text, &end) read to the end of the text
_SPACE = '[ \t\n\v\f\r]*'
_C_INTEGER = re.compile(_SPACE + r'[+-]?(?:(?P<hex>0[xX][0-9a-fA-F]+)|(?P<octal>0[0-7]*)|'
                        r'[1-9][0-9]*)')
_C_DECIMAL = re.compile(_SPACE + r'[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?')
_C_HEX = re.compile(_SPACE + r'[+-]?0[xX](?:[0-9a-fA-F]+\.?[0-9a-fA-F]*|\.[0-9a-fA-F]+)'
                    r'(?:[pP][+-]?[0-9]+)?')
_C_WORD = re.compile(_SPACE + r'[+-]?(?:inf(?:inity)?|nan(?:\([0-9A-Za-z_]*\))?)', re.I)
_INT64 = (-2 ** 63, 2 ** 63 - 1)
#: a decimal number whose digits before its exponent are not all zero
_NONZERO = re.compile(_SPACE + r'[+-]?[0.]*[1-9]')


def _typed(text):
    """
    Return the value rcl reads from a YAML scalar's text: bool, int, float, else the text.

    rcl's rules, not YAML's (rcl_yaml_param_parser's get_value): true and false are the
    words of :data:`_RCL_TRUE` and :data:`_RCL_FALSE` (``y`` and ``n`` too); an integer is
    what C's ``strtoll(text, &end, 0)`` reads to the end, in range (``0x10`` is 16, ``010``
    is 8); a double what ``strtod`` reads to the end within range (``1e5``, ``08``,
    ``0x1p3``, ``inf``, ``.nan``); anything else, ``null`` and ``~`` too, is a string.
    """
    if text in _RCL_TRUE or text in _RCL_FALSE:
        return text in _RCL_TRUE
    integer = _C_INTEGER.fullmatch(text)
    if integer:
        value = int(text, 16 if integer['hex'] else 8 if integer['octal'] else 10)
        if _INT64[0] <= value <= _INT64[1]:
            return value
    if text in _RCL_SPECIAL:
        return _RCL_SPECIAL[text]
    if _C_WORD.fullmatch(text):
        return float(text.strip().split('(')[0])
    if _C_HEX.fullmatch(text):
        try:
            return float.fromhex(text)
        except OverflowError:   # strtod: ERANGE
            return text
    if _C_DECIMAL.fullmatch(text):
        value = float(text)
        # strtod fails (ERANGE) on overflow, and on underflow: an inexact result below
        # the smallest normal double (a decimal one always is)
        if math.isfinite(value) and (value == 0 and not _NONZERO.match(text)
                                     or abs(value) >= sys.float_info.min):
            return value
    return text


def _value(node):
    """Return the value of a parameter's YAML node: a scalar, or a list of scalars."""
    if isinstance(node, yaml.SequenceNode):
        return [_value(item) for item in node.value]
    if isinstance(node, yaml.ScalarNode):
        return node.value if node.text_only else _typed(node.value)
    raise ValueError('a parameter value is a value or a list of values, not a mapping')


def _pairs(node):
    """Yield ``(key text, value node)`` of a YAML mapping node, in document order."""
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            yield str(key.value), value


def _file_parameters(node, pattern, prefix, entries):
    for key, value in _pairs(node):
        if isinstance(value, yaml.MappingNode):   # a nested name: a.b
            _file_parameters(value, pattern, f'{prefix}{key}.', entries)
        else:
            entries.append((pattern, prefix + key, _value(value)))


def _file_nodes(node, path, entries):
    for key, value in _pairs(node):
        if key == 'ros__parameters':
            _file_parameters(value, '/'.join(path), '', entries)
        else:   # a node name, or a namespace holding node names
            _file_nodes(value, path + [key], entries)


def file_entries(text):
    """
    Return ``[(node pattern, parameter name, value)]`` of a params file's text, in order.

    ``text`` is a ``str``, or the file's bytes (UTF-8, or UTF-16 with a byte-order mark,
    as libyaml reads them for rcl).

    A node pattern is the file's node name with its namespaces (``/**``,
    ``/robot/orientation_node``, ...); nested names are joined with '.'; a name given
    twice appears twice, in the order written. Values as rcl reads them (:func:`_typed`).

    :raises yaml.YAMLError: for text that is not YAML
    :raises ValueError: for a parameter whose value is a mapping inside a list
    """
    entries = []
    for document in yaml.compose_all(text, Loader=_Loader):
        _file_nodes(document, [], entries)
    return entries


def rule_entries(rule):
    """
    Return ``[(node pattern, parameter name, value)]`` of one ``-p`` rule.

    ``name:=value`` is for every node (``/**``), ``node:name:=value`` for the node of
    that name; the value is YAML, read as rcl reads it (:func:`_typed`).

    :raises yaml.YAMLError: for a value that is not YAML
    :raises ValueError: for a value that is a mapping
    """
    target, _, text = rule.partition(':=')
    node, colon, name = target.rpartition(':')
    return [(node if colon else '/**', name, _value(yaml.compose(text, Loader=_Loader)))]


def node_name_matches(pattern, fqn):
    """
    Return whether parameters given for node ``pattern`` apply to the node named ``fqn``.

    rclpy's rule (its node.cpp): a leading '/' is added when missing, then each ``/*`` in
    the pattern stands for one namespace level or name (so ``/**`` for any number of them).
    """
    if not pattern.startswith('/'):
        pattern = '/' + pattern
    try:   # rcl's names hold only letters, digits, '_', '/' and '*'
        return re.fullmatch(pattern.replace('/*', r'(/\w+)'), fqn) is not None
    except re.error:
        return False


def last_given(entries, fqn):
    """
    Return ``{name: value}``: the last value given to each parameter of the node ``fqn``.

    :param entries: ``(node pattern, parameter name, value)`` of every ``-p`` rule and
        params file of a command line, in the order given (:func:`rule_entries`,
        :func:`file_entries`); those whose pattern matches ``fqn`` count, and a later
        one replaces an earlier one whatever the types of the two values
    """
    return {name: value for pattern, name, value in entries
            if node_name_matches(pattern, fqn)}


def _array(value):
    return isinstance(value, (list, tuple, array.array))


def unchanged(current, value):
    """
    Return whether setting a parameter of value ``current`` to ``value`` changes nothing.

    Same type and value; lists compare by their elements (a request's array of floats
    is an ``array.array``). Two readings of ``ros2 param load``, which reads each value
    of a file back from its text (``str(value)``, typed as YAML 1.1 types it), count as
    unchanged too: two empty lists whatever their element type (a dump's ``[]`` loads
    back as an empty list of booleans), and a double given as the text ``str()`` writes
    for it (``1e-06``, which YAML 1.1 reads as a string for lack of a decimal point).
    """
    if isinstance(current, float) and isinstance(value, str):
        return value == str(current)
    if _array(current) and _array(value):
        current, value = list(current), list(value)
        return len(current) == len(value) and all(
            type(a) is type(b) and a == b for a, b in zip(current, value))
    return type(current) is type(value) and current == value
