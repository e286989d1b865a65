"""
The node's parameters: one table, from which the declarations, descriptors and checks come.

Each row of :data:`PARAMETERS` holds a parameter's name, default, description,
read-only flag, accepted choices or range, and its check; the declarations, the
``ros2 param describe`` descriptors, the validation, ``DEFAULTS`` and the tests of
config/orientation_node.yaml and of the README's table all read it. The callbacks
read the cached :class:`Settings` instead of the parameter server.

Validation is registered before the parameters are declared, so defaults and
``--params-file`` overrides are checked the same way as a later ``ros2 param set``.
An invalid value is refused with a reason naming the parameter and the value;
the old value stays.
"""

import dataclasses
import math

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                SetParametersResult)
from rclpy.exceptions import InvalidParameterValueException

from orientation_node import rotation as rot
from orientation_node.conversions import quaternion_from_xyzw
from orientation_node.policy import NORMALIZE_TOLERANCE

__all__ = ['Settings', 'validate', 'declare_parameters', 'PARAMETERS', 'Spec', 'DEFAULTS',
           'EXECUTORS']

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
    #: ``check(spec, value, settings, cross) -> {Settings field: value}``; None: store as is
    check: object = None


def _not_empty_frame(spec, value, settings, cross):
    if not value:
        raise ValueError(f'{spec.name} must not be empty')
    other = 'child_frame_id' if spec.name == 'frame_id' else 'frame_id'
    if cross and value == getattr(settings, other):
        raise ValueError(f'{spec.name} {value!r} must differ from {other} (a transform from a '
                         'frame to itself)')
    return {spec.name: value}


def _sequence(spec, value, settings, cross):
    try:
        rot.check_sequence(value)
    except rot.RotationError as error:
        raise ValueError(f'{spec.name} {error.detail}') from None
    return {spec.name: value}


def _finite_list(name, value, length):
    values = list(value)
    if len(values) != length:
        raise ValueError(f'{name} must have {length} elements, got {len(values)}')
    for v in values:
        if not math.isfinite(v):
            raise ValueError(f'{name} {values} has a non-finite element {v!r}')
    return values


def _position(spec, value, settings, cross):
    return {'initial_position': tuple(_finite_list(spec.name, value, 3))}


def _orientation(spec, value, settings, cross):
    xyzw = _finite_list(spec.name, value, 4)
    try:
        q = rot.normalize(quaternion_from_xyzw(xyzw))
    except rot.RotationError:
        raise ValueError(f'{spec.name} {xyzw} is zero: not a rotation') from None
    return {'initial_orientation': q}


#: Every parameter of the node, in declaration order.
PARAMETERS = (
    Spec('frame_id', 'world',
         'header.frame_id of the published pose, markers and /tf transform; not empty, not '
         'equal to child_frame_id.', check=_not_empty_frame),
    Spec('composition', 'fixed',
         "How input rotations compose into the pose: 'fixed' (q = q_new q, about the world "
         "axes) or 'moving' (q = q q_new, about the pose's own axes). Also the default frame "
         'of ~/compose_poses.', choices=rot.FRAMES),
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
    Spec('max_request_elements', 1_000_000,
         'Largest number of points, poses or fractions one service request may hold; larger '
         'requests are refused with a message.', value_range=(1, 100_000_000)),
    Spec('publish_markers', True,
         "Publish visualization_msgs/MarkerArray on markers (transient local) with each pose: "
         "the composed pose's axes as red, green, blue arrows and the last input's rotation "
         'axis as a yellow arrow, in frame_id.'),
    Spec('publish_tf', True,
         'Broadcast the composed pose on /tf (tf2_msgs/TFMessage) as frame_id -> '
         'child_frame_id: at start, on every change, and re-stamped at tf_rate.'),
    Spec('child_frame_id', 'orientation',
         'child_frame_id of the broadcast transform (the frame of the composed pose); not '
         'empty, not equal to frame_id.', check=_not_empty_frame),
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
)
_BY_NAME = {spec.name: spec for spec in PARAMETERS}
#: Default value of every parameter (the same as config/orientation_node.yaml).
DEFAULTS = {spec.name: spec.default for spec in PARAMETERS}


@dataclasses.dataclass(frozen=True)
class Settings:
    """The validated parameter values, cached for the callbacks."""

    frame_id: str = DEFAULTS['frame_id']
    composition: str = DEFAULTS['composition']
    euler_sequence: str = DEFAULTS['euler_sequence']
    initial_position: tuple = (0.0, 0.0, 0.0)
    initial_orientation: tuple = (1.0, 0.0, 0.0, 0.0)   # (w, x, y, z), unit
    normalize_tolerance: float = DEFAULTS['normalize_tolerance']
    strict: bool = DEFAULTS['strict']
    qos_depth: int = DEFAULTS['qos_depth']
    max_request_elements: int = DEFAULTS['max_request_elements']
    publish_markers: bool = DEFAULTS['publish_markers']
    publish_tf: bool = DEFAULTS['publish_tf']
    child_frame_id: str = DEFAULTS['child_frame_id']
    tf_rate: float = DEFAULTS['tf_rate']
    executor: str = DEFAULTS['executor']
    input_history: str = DEFAULTS['input_history']

    @property
    def initial_pose(self):
        """Return the initial pose as ``(position, (w, x, y, z))``."""
        return (self.initial_position, self.initial_orientation)


def validate(settings, name, value, cross=True):
    """
    Return ``settings`` with parameter ``name`` set to ``value``, or raise ValueError.

    A pure function: no ROS, no side effects. The message names the parameter
    and the refused value. ``cross=False`` skips the checks against other
    parameters (frame_id != child_frame_id), for start-up, where they are made
    once all parameters are declared.
    """
    spec = _BY_NAME.get(name)
    if spec is None:
        return settings   # parameters of others (use_sim_time, ...) are not ours to check
    if spec.choices and value not in spec.choices:
        raise ValueError(f'{name} {value!r} is not one of {_one_of(spec)}')
    if spec.value_range:
        low, high = spec.value_range
        if not (math.isfinite(value) and low <= value <= high):
            raise ValueError(f'{name} {value!r} is outside {range_text(spec)} (or not finite)')
        value = type(spec.default)(value)
    if spec.check is not None:
        return dataclasses.replace(settings, **spec.check(spec, value, settings, cross))
    return dataclasses.replace(settings, **{name: value})


def _one_of(spec):
    return ', '.join(repr(choice) for choice in spec.choices)


def range_text(spec):
    """Return ``'low <= value <= high'`` of a parameter with a range (else '')."""
    if not spec.value_range:
        return ''
    low, high = spec.value_range
    return f'{low:g} <= value <= {high:g}'


def descriptor(spec):
    """Return the ParameterDescriptor of a parameter (description, range, constraints)."""
    description = spec.description
    if spec.value_range:
        description += f' Range: {range_text(spec)}.'
    d = ParameterDescriptor(description=description, read_only=spec.read_only)
    if spec.choices:
        d.additional_constraints = 'one of ' + _one_of(spec)
    elif spec.value_range:
        low, high = spec.value_range
        if isinstance(spec.default, float):
            d.floating_point_range = [FloatingPointRange(from_value=float(low),
                                                         to_value=float(high), step=0.0)]
        else:
            d.integer_range = [IntegerRange(from_value=low, to_value=high, step=1)]
        d.additional_constraints = range_text(spec)
    else:
        d.additional_constraints = spec.constraints
    return d


def declare_parameters(node, on_change):
    """
    Declare every parameter on ``node`` and keep a validated :class:`Settings` current.

    ``on_change(settings)`` is called after each accepted change. Returns the
    Settings after declaration.

    :raises rclpy.exceptions.ParameterException: if a default or override is invalid
    """
    state = {'settings': Settings(), 'pending': None, 'declared': False}

    def check(parameters):
        settings = state['settings']
        try:
            for p in parameters:
                settings = validate(settings, p.name, p.value, cross=state['declared'])
        except (TypeError, ValueError) as error:
            return SetParametersResult(successful=False, reason=str(error))
        state['pending'] = settings
        return SetParametersResult(successful=True)

    def commit(parameters):
        if state['pending'] is not None:
            state['settings'] = state['pending']
            state['pending'] = None
            on_change(state['settings'])

    node.add_on_set_parameters_callback(check)
    node.add_post_set_parameters_callback(commit)
    for spec in PARAMETERS:
        node.declare_parameter(spec.name, spec.default, descriptor(spec))
    state['declared'] = True
    settings = state['settings']
    try:   # the checks against other parameters, deferred while declaring
        validate(settings, 'child_frame_id', settings.child_frame_id)
    except ValueError as error:
        raise InvalidParameterValueException(
            'child_frame_id', settings.child_frame_id, str(error)) from None
    return settings
