"""
The sensor streams' parameters: the layout, the per-stream table, and the checks.

One named block of parameters per stream, as robot_localization configures its
sensors. ``streams`` (string array, read-only) names the streams; each name ``N``
then has the parameters of :data:`STREAM_PARAMETERS` as ``N.<suffix>``, declared
from that list at start-up::

    /**:
      ros__parameters:
        streams: [imu0]
        imu0:
          type: imu                  # imu | magnetic_field | point_cloud2
          input: imu/data_raw
          output: imu/data
          frame_id: base_link        # the target frame
          mount:
            representation: euler_angles
            rotation: [3.141592653589793, 0.0, 0.0]   # upside down: roll π
            euler_sequence: xyz

The mount is one of: a ``preset`` (``ned_to_enu``, ``enu_to_ned``, ``frd_to_flu``),
``mount.rotation`` in any of the library's representations (the orientation q_ts of
the sensor frame in ``frame_id``, plus ``mount.translation`` for point clouds), or
``mount.sensor_frame``, the sensor's frame on ``/tf_static``. Pure functions, no
rclpy: :func:`parse_stream` turns the values of one block into a :class:`StreamConfig`
or raises ValueError naming the parameter.
"""

import dataclasses
import re

from orientation_node.rules import reframe
from orientation_node import rotation as rot
from orientation_node.rules.layouts import EULER_PARAMETERS, quaternion_from_xyzw, XYZW
from orientation_node.rules.parameters import check_frame_id, check_type, PARAMETERS, Spec
from orientation_node.rules.policy import check_sequence

__all__ = ['STREAMS', 'STREAM_TYPES', 'REQUIRED', 'REPRESENTATIONS', 'STREAM_PARAMETERS',
           'StreamConfig', 'check_names', 'check_given_types', 'check_outputs', 'parse_stream',
           'check_own_topics', 'parameter_names']

#: The parameter that names the streams.
STREAMS = Spec('streams', [],
               'Names of the sensor streams to re-frame (read-only; empty = none). Each name N '
               'is configured by the parameters N.type, N.input, N.output, N.frame_id, '
               'N.preset, N.mount.* and N.reliability.', read_only=True)
#: The stream kinds: ``type`` value -> sensor_msgs message name.
STREAM_TYPES = {'imu': 'Imu', 'magnetic_field': 'MagneticField',
                'point_cloud2': 'PointCloud2'}
#: ``mount.representation`` -> (number of values in ``mount.rotation``, what they are).
REPRESENTATIONS = {
    'quaternion': (4, 'x, y, z, w (geometry_msgs order)'),
    'euler_parameters': (4, 'e0, e1, e2, e3 (e0 = cos(φ/2), the scalar)'),
    'axis_angle': (4, 'axis x, y, z, then the angle [rad]'),
    'rotation_vector': (3, 'x, y, z = axis · angle [rad]'),
    'rotation_matrix': (9, 'row-major, orthonormal, det +1'),
    'euler_angles': (3, 'angles [rad] in the order of mount.euler_sequence'),
}
_LAYOUTS = {'quaternion': XYZW, 'euler_parameters': EULER_PARAMETERS}
_IDENTITY_XYZW = [0.0, 0.0, 0.0, 1.0]
_ZERO3 = [0.0, 0.0, 0.0]

#: The parameters of one stream, ``N.<name>``, in declaration order.
STREAM_PARAMETERS = (
    Spec('type', '',
         'Message type of the stream: imu (sensor_msgs/Imu), magnetic_field '
         '(sensor_msgs/MagneticField) or point_cloud2 (sensor_msgs/PointCloud2). Read-only.',
         read_only=True, choices=tuple(STREAM_TYPES)),
    Spec('input', '', 'Topic the sensor publishes on (a relative name follows the node '
         'namespace). Read-only.', read_only=True),
    Spec('output', '', 'Topic the re-framed messages go to; not the input. Read-only.',
         read_only=True),
    Spec('frame_id', '', 'The target frame: header.frame_id of the re-framed messages; not '
         "empty, no whitespace at either end, no leading '/' (tf2 refuses it)."),
    Spec('preset', '', "A convention change instead of a mount: 'ned_to_enu' (world NED to "
         "ENU and body FRD to FLU, as MAVROS converts), 'enu_to_ned' (the way back) or "
         "'frd_to_flu' (the body only); empty = the mount.* parameters.",
         choices=('',) + tuple(reframe.PRESETS)),
    Spec('mount.representation', 'quaternion',
         'How mount.rotation is written: ' + '; '.join(
             f'{name} ({count} numbers: {what})'
             for name, (count, what) in REPRESENTATIONS.items()) + '. Read-only (rclpy '
         'sets the parameters of one request one at a time, so a representation and a rotation '
         'of another length could not change together).',
         read_only=True, choices=tuple(REPRESENTATIONS)),
    Spec('mount.rotation', _IDENTITY_XYZW,
         'The mount: the orientation of the sensor frame in frame_id (a vector measured by '
         'the sensor is R v in frame_id), written as mount.representation says.',
         constraints='finite numbers, as many as mount.representation needs'),
    Spec('mount.euler_sequence', 'xyz',
         'Euler sequence of mount.rotation when mount.representation is euler_angles.',
         constraints='one of ' + ', '.join(rot.SEQUENCES)),
    Spec('mount.translation', _ZERO3,
         'Position [m] of the sensor origin in frame_id; point_cloud2 only (lever-arm terms '
         'of Imu data are out of scope).', constraints='3 finite numbers [m]'),
    Spec('mount.sensor_frame', '',
         'If set, the mount is read from /tf_static instead: the static chain from frame_id '
         "to this frame (input is dropped, with a throttled warning, until it is known); no "
         "whitespace at either end, no leading '/'."),
    Spec('reliability', 'reliable',
         "QoS reliability of the input and output: 'reliable' or 'best_effort' (what many "
         'sensor drivers publish). Read-only.', read_only=True,
         choices=('reliable', 'best_effort')),
)
_BY_SUFFIX = {spec.name: spec for spec in STREAM_PARAMETERS}
#: The parameters every stream must set (their default, '', is no value).
REQUIRED = ('type', 'input', 'output', 'frame_id')
_NAME = re.compile(r'[A-Za-z][A-Za-z0-9_]*\Z')
_TAKEN = {spec.name.split('.')[0] for spec in PARAMETERS} | {STREAMS.name}


@dataclasses.dataclass(frozen=True)
class StreamConfig:
    """One stream, checked: what it reads and writes, and its mount (None: /tf_static)."""

    name: str
    type: str
    input: str
    output: str
    frame_id: str
    reliability: str
    mount: object
    sensor_frame: str = ''


def parameter_names(name):
    """Return the full parameter names of stream ``name``, in declaration order."""
    return [f'{name}.{spec.name}' for spec in STREAM_PARAMETERS]


def check_names(names):
    """
    Return the stream names (the ``streams`` parameter), checked.

    :raises ValueError: for a name that is not a plain identifier (also ''), repeated, or
        the name of one of the node's own parameters
    """
    out = []
    for name in names:
        if not _NAME.match(name):
            raise ValueError(f'streams entry {name!r} is not a name (a letter, then letters, '
                             'digits or _)')
        if name in _TAKEN:
            raise ValueError(f'streams entry {name!r} is the name of a node parameter')
        if name in out:
            raise ValueError(f'streams entry {name!r} is given twice')
        out.append(name)
    return out


def check_given_types(given):
    """
    Raise ValueError for a stream parameter given at start (name -> value) of the wrong type.

    In the node's own parameters' words (:func:`~orientation_node.parameters.check_type`),
    before rclpy declares them (it would refuse ``-p imu0.mount.rotation:=[1,0,0,0]``
    in its own terms, naming types such as 'INTEGER_ARRAY').
    """
    if STREAMS.name in given:
        check_type(STREAMS.name, STREAMS.default, given[STREAMS.name])
    for name in check_names(given.get(STREAMS.name, [])):
        for spec in STREAM_PARAMETERS:
            full = f'{name}.{spec.name}'
            if full in given:   # mount.rotation has as many numbers as its representation
                check_type(full, spec.default, given[full],
                           counted=spec.name != 'mount.rotation')


def check_own_topics(name, topics, own):
    """
    Raise ValueError for an input or output of stream ``name`` on a topic the node has.

    :param topics: ``[(parameter suffix, topic as given, topic resolved)]``
    :param own: ``{resolved topic: its message type, e.g. 'geometry_msgs/msg/Quaternion'}``
        of the node's own publishers and subscriptions
    """
    for suffix, given, resolved in topics:
        if resolved in own:
            raise ValueError(f"{name}.{suffix} {given!r} is the node's own topic {resolved} "
                             f'({own[resolved]}): a stream needs topics of its own')


def check_outputs(outputs):
    """
    Raise ValueError for two streams that publish on one topic, naming both.

    :param outputs: ``[(stream name, output as given, output resolved)]``, in order
    """
    first = {}
    for name, output, resolved in outputs:
        if resolved in first:
            other, given = first[resolved]
            raise ValueError(f'{name}.output {output!r} and {other}.output {given!r} are the '
                             f'same topic, {resolved}: each stream needs an output of its own')
        first[resolved] = (name, output)


def _choice(name, spec, value):
    if value not in spec.choices:
        raise ValueError(f'{name}.{spec.name} {value!r} is not one of '
                         + ', '.join(repr(c) for c in spec.choices if c))
    return value


def _check_required(name, values):
    """Raise ValueError naming every required parameter of stream ``name`` left empty."""
    missing = [f'{name}.{suffix}' for suffix in REQUIRED if not values[suffix]]
    if not missing:
        return
    listed = ' and '.join([', '.join(missing[:-1]), missing[-1]] if len(missing) > 1
                          else missing)
    text = f'{listed} {"are" if len(missing) > 1 else "is"} required (not set, or empty)'
    if not values['type']:
        text += f'; {name}.type is one of ' + ', '.join(repr(t) for t in STREAM_TYPES)
    raise ValueError(text)


def _rotation(name, representation, values, sequence):
    """Return the unit quaternion (w, x, y, z) that ``mount.rotation`` writes."""
    field = f'{name}.mount.rotation'
    count, what = REPRESENTATIONS[representation]
    values = list(values)
    if len(values) != count:
        raise ValueError(f'{field} must have {count} numbers for {representation} ({what}), '
                         f'got {len(values)}')
    try:
        if representation == 'quaternion':
            return rot.normalize(quaternion_from_xyzw(values))
        if representation == 'euler_parameters':
            return rot.normalize(values)
        if representation == 'axis_angle':
            return rot.axis_angle_to_quaternion(values[:3], values[3])
        if representation == 'rotation_vector':
            return rot.rotation_vector_to_quaternion(values)
        if representation == 'rotation_matrix':
            return rot.matrix_to_quaternion((values[0:3], values[3:6], values[6:9]))
        check_sequence(sequence, f'{name}.mount.euler_sequence')
        return rot.euler_to_quaternion(values, sequence)
    except rot.RotationError as error:
        if representation in _LAYOUTS:   # the quaternion quoted in the order it was given
            raise ValueError(f'{field} {error.detail_in(_LAYOUTS[representation])} (as '
                             f'{representation})') from None
        raise ValueError(f'{field} {values} ({representation}): {error}') from None


def _differs(value, default):
    return list(value) != default if isinstance(default, list) else value != default


def parse_stream(name, values):
    """
    Return the :class:`StreamConfig` of stream ``name`` from its parameter values.

    :param values: ``{suffix: value}`` for every entry of :data:`STREAM_PARAMETERS`
    :raises ValueError: naming the parameter (``imu0.mount.rotation``, ...) and the value
    """
    v = values
    _check_required(name, v)
    kind = _choice(name, _BY_SUFFIX['type'], v['type'])
    topic_in, topic_out = v['input'], v['output']
    if topic_out == topic_in:
        raise ValueError(f'{name}.output {topic_out!r} must differ from {name}.input')
    frame_id = check_frame_id(f'{name}.frame_id', v['frame_id'])
    reliability = _choice(name, _BY_SUFFIX['reliability'], v['reliability'])
    preset = _choice(name, _BY_SUFFIX['preset'], v['preset'])
    representation = _choice(name, _BY_SUFFIX['mount.representation'],
                             v['mount.representation'])
    explicit = [f'{name}.{suffix}' for suffix in ('mount.representation', 'mount.rotation',
                                                  'mount.translation')
                if _differs(v[suffix], _BY_SUFFIX[suffix].default)]
    try:
        translation = rot.finite3(list(v['mount.translation']), 'translation')
    except rot.RotationError as error:
        raise ValueError(f'{name}.mount.{error}') from None
    if kind != 'point_cloud2' and any(translation):
        raise ValueError(f'{name}.mount.translation {list(translation)} applies to point_cloud2 '
                         f'streams only (lever-arm terms of {kind} data are out of scope)')
    sensor_frame = v['mount.sensor_frame']
    common = dict(name=name, type=kind, input=topic_in, output=topic_out, frame_id=frame_id,
                  reliability=reliability)
    if sensor_frame:
        check_frame_id(f'{name}.mount.sensor_frame', sensor_frame)
        if preset or explicit:
            raise ValueError(f'{name}.mount.sensor_frame {sensor_frame!r} reads the mount from '
                             f'/tf_static: leave ' + ', '.join(
                                 ([f'{name}.preset'] if preset else []) + explicit)
                             + ' unset')
        if sensor_frame == frame_id:
            raise ValueError(f'{name}.mount.sensor_frame {sensor_frame!r} must differ from '
                             f'{name}.frame_id')
        return StreamConfig(mount=None, sensor_frame=sensor_frame, **common)
    if preset:
        if explicit:
            raise ValueError(f'{name}.preset {preset!r} is the mount: leave '
                             + ', '.join(explicit) + ' unset')
        return StreamConfig(mount=reframe.preset(preset), **common)
    body = _rotation(name, representation, v['mount.rotation'], v['mount.euler_sequence'])
    return StreamConfig(mount=reframe.Mount(body=body, translation=translation), **common)
