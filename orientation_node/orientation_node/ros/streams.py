"""
The sensor streams on the node: one subscription and one publisher per configured stream.

:class:`SensorStreams` declares the ``streams`` parameter and each stream's block
(:mod:`orientation_node.rules.stream_config`), creates one :class:`Stream` per name, and
keeps the mounts current when a parameter changes at run time (a bad value is
refused with the reason, the old mount stays). The re-framing is
:mod:`orientation_node.rules.reframe` (Imu, MagneticField) and :mod:`orientation_node.rules.cloud`
(PointCloud2); the messages are read and filled by :mod:`orientation_node.ros.conversions`.
With no stream configured nothing is created (not even the /tf_static subscription).

A message that cannot be re-framed is dropped with a throttled warning that names
the stream, the topic and the field; the node keeps running.
"""

import contextlib
import traceback

from rcl_interfaces.msg import SetParametersResult
from rclpy.parameter import Parameter
from sensor_msgs.msg import Imu, MagneticField, PointCloud2
from tf2_msgs.msg import TFMessage

from orientation_node.rules import cloud
from orientation_node.rules import policy
from orientation_node.ros import conversions as conv
from orientation_node.ros import endpoints
from orientation_node.ros import euler_streams
from orientation_node.rules import reframe
from orientation_node.rules import stream_config as config
from orientation_node.ros.parameters import declare_given, descriptor
from orientation_node.rules.policy import InputError
from orientation_node.ros.rclpy_private import take_queued
from orientation_node.ros.startup import StartupError

__all__ = ['SensorStreams', 'Stream', 'StaticTransforms', 'reframe_cloud']

#: Most messages one callback takes from its queue after the one it was called with.
CATCH_UP = 50
_MESSAGES = {'imu': Imu, 'magnetic_field': MagneticField, 'point_cloud2': PointCloud2}


def reframe_cloud(msg, matrix, translation, field=''):
    """
    Re-frame a sensor_msgs/PointCloud2 in its own buffer: p' = matrix p + translation.

    The one path of the point-cloud streams and of ``~/rotate_cloud``. A layout that
    cannot be re-framed is refused naming the cloud's field, after ``field.`` (the
    service's request field ``cloud``) when given.

    :returns: ``msg``
    :raises orientation_node.rules.policy.InputError: naming the field
    """
    try:
        grid = cloud.layout(*conv.cloud_layout_from_msg(msg))
    except InputError as error:
        if not field:
            raise
        raise InputError(f'{field}.{error}') from None
    cloud.transform_into(msg.data, grid, matrix, translation)
    return msg


class StaticTransforms:
    """Every transform seen on /tf_static, by child frame, and chains composed from them."""

    def __init__(self, node, on_change):
        """Subscribe to /tf_static (absolute, as tf2 expects); call ``on_change()`` per message."""
        self.transforms = {}
        self._node = node
        self._on_change = on_change
        self.subscription = node.create_subscription(TFMessage, '/tf_static', self._callback,
                                                     endpoints.TF_STATIC)

    def _callback(self, msg):
        problems = []
        for i, t in enumerate(msg.transforms):
            child = policy.received_frame_id(t.child_frame_id)
            parent = policy.received_frame_id(t.header.frame_id)
            try:
                pose, note = reframe.static_transform(
                    *conv.transform_from_msg(t.transform), f'transforms[{i}].transform',
                    self._node.settings)
            except InputError as error:   # ignored; a frame known before keeps its pose
                problems.append(f'ignored {parent!r} -> {child!r}: {error}')
                continue
            if note:
                problems.append(note)
            self.transforms[child] = (parent, pose)
        if problems:
            self._node.get_logger().warning('/tf_static: ' + '; '.join(problems),
                                            throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
        self._on_change()

    def lookup(self, target, source):
        """Return the pose of ``source`` in ``target`` (raises :class:`reframe.ChainError`)."""
        return reframe.static_chain(self.transforms, target, source)


class Stream:
    """One configured stream: re-frames each message from ``input`` onto ``output``."""

    def __init__(self, node, stream, static_tf, orientation_listeners):
        """
        Create the publisher and the subscription of ``stream`` (a StreamConfig).

        ``static_tf`` is the node's :class:`StaticTransforms`, or None while no stream
        reads its mount from /tf_static (set when one starts to).
        """
        self.node = node
        self.config = stream
        self.logger = node.get_logger().get_child(stream.name)
        self.static_tf = static_tf
        self._listeners = orientation_listeners
        self.mount = stream.mount
        self.dropped = 0
        msg_type = _MESSAGES[stream.type]
        depth = node.settings.qos_depth
        qos = endpoints.output(depth, stream.reliability)
        # the input keeps what the node's other inputs keep (input_history)
        input_qos = endpoints.input_of(depth, node.settings.input_history, stream.reliability)
        self.reframe = {'imu': self._imu, 'magnetic_field': self._magnetic_field,
                        'point_cloud2': self._cloud}[stream.type]
        self.publisher = node.create_publisher(msg_type, stream.output, qos)
        self.subscription = node.create_subscription(msg_type, stream.input, self.callback,
                                                     input_qos)

    def reconfigure(self, stream):
        """Take a changed configuration (frame_id, mount) of the same stream."""
        self.config = stream
        self.mount = stream.mount
        if stream.mount is None:
            self.update_mount()

    def update_mount(self):
        """Read the mount from /tf_static again (a stream whose mount comes from there)."""
        if self.config.mount is not None:
            return
        try:
            position, q = self.static_tf.lookup(self.config.frame_id, self.config.sensor_frame)
        except reframe.ChainError:
            self.mount = None
            return
        translation = position if self.config.type == 'point_cloud2' else (0.0, 0.0, 0.0)
        self.mount = reframe.Mount(body=q, translation=translation)

    def _current_mount(self):
        if self.mount is None:
            c = self.config
            try:
                self.static_tf.lookup(c.frame_id, c.sensor_frame)
            except reframe.ChainError as error:
                raise InputError(f'the mount from {c.frame_id!r} to {c.sensor_frame!r} is not '
                                 f'known: {error}') from None
            self.update_mount()
        return self.mount

    # Each message is re-framed into itself: a received message belongs to its callback
    # (rclpy deserializes a new one each time), and building a second one costs more
    # than the re-framing of an Imu.

    def _imu(self, msg):
        mount = self._current_mount()
        data, note = reframe.reframe_imu(reframe.ImuData(*conv.imu_from_msg(msg)), mount,
                                         self.node.settings, prefix='')
        if note:
            self.logger.warning(f'{self.config.input}: {note}',
                                throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
        msg.header.frame_id = self.config.frame_id
        conv.fill_imu(msg, data)
        if self._listeners and data.orientation_covariance[0] != reframe.UNKNOWN:
            for listener in self._listeners:
                listener(self.config.name, msg.header, data.orientation)
        return msg

    def _magnetic_field(self, msg):
        mount = self._current_mount()
        field, cov = reframe.reframe_magnetic_field(*conv.magnetic_field_from_msg(msg), mount,
                                                    prefix='')
        msg.header.frame_id = self.config.frame_id
        return conv.fill_magnetic_field(msg, field, cov)

    def _cloud(self, msg):
        mount = self._current_mount()
        reframe_cloud(msg, mount.matrix, mount.translation)
        msg.header.frame_id = self.config.frame_id
        return msg

    def callback(self, msg):
        """
        Re-frame the message and publish it, then the ones already waiting behind it.

        A stream that fell behind (a 1000 Hz IMU on a busy machine) catches up without
        a pass through the executor per message: up to :data:`CATCH_UP` messages that
        are already queued are taken here, as the executor would take them.
        """
        self.handle(msg)
        for _ in range(CATCH_UP):
            taken = take_queued(self.subscription)
            if taken is None:
                return
            self.handle(taken)

    def handle(self, msg):
        """Re-frame one message and publish it, or drop it with a throttled warning."""
        try:
            out = self.reframe(msg)
        except InputError as error:
            self.dropped += 1
            self.logger.warning(f'dropped a message on {self.config.input}: {error}',
                                throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
            return
        except Exception as error:  # noqa: B902 - the node must outlive any bug
            self.dropped += 1
            self.logger.error(f'{self.config.name} failed: {error!r}\n{traceback.format_exc()}',
                              throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
            return
        self.publisher.publish(out)


#: The topics the node makes after its streams, or that rcl makes: ``{topic: type}``.
LATER_TOPICS = {euler_streams.INPUTS_TOPIC: 'geometry_msgs/msg/Vector3Stamped',
                '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray',
                '/tf_static': 'tf2_msgs/msg/TFMessage', '/rosout': 'rcl_interfaces/msg/Log'}


def _own_topics(node, configs):
    """
    Return ``{resolved topic: message type}`` of every topic the node has besides its streams.

    Those made already (its inputs and outputs), those made after the streams
    (:data:`LATER_TOPICS`) and each Imu stream's Euler angles (``<output>/euler``).
    """
    own = {endpoint.topic_name: _type_name(endpoint.msg_type)
           for endpoint in (*node.publishers, *node.subscriptions)}
    for topic, type_name in LATER_TOPICS.items():
        own[endpoints.resolve_topic(node, topic)] = type_name
    for stream in configs.values():
        if stream.type == 'imu':
            with contextlib.suppress(ValueError):   # an output rcl refuses: named after
                own[endpoints.resolve_topic(node, stream.output + euler_streams.SUFFIX)] = (
                    'geometry_msgs/msg/Vector3Stamped')
    return own


def _check_topics(node, stream, own):
    """
    Refuse a stream whose topics rcl cannot resolve, are one, or are the node's own.

    ``own``: the node's topics besides the streams (:func:`_own_topics`).

    :returns: the output, resolved
    :raises orientation_node.ros.startup.StartupError: naming the parameter
    """
    resolved = []
    for suffix in ('input', 'output'):
        value = getattr(stream, suffix)
        try:
            resolved.append(endpoints.resolve_topic(node, value))
        except ValueError as error:
            raise StartupError(f'{stream.name}.{suffix} {value!r} {error}') from None
    if resolved[0] == resolved[1]:
        raise StartupError(f'{stream.name}.output {stream.output!r} and {stream.name}.input '
                           f'{stream.input!r} are the same topic, {resolved[0]}')
    try:
        config.check_own_topics(stream.name, [('input', stream.input, resolved[0]),
                                              ('output', stream.output, resolved[1])], own)
    except ValueError as error:
        raise StartupError(str(error)) from None
    return resolved[1]


def _type_name(msg_type):
    """Return ``msg_type`` as ROS writes it: geometry_msgs/msg/Quaternion."""
    return f'{msg_type.__module__.split(".")[0]}/msg/{msg_type.__name__}'


def _declare_streams(node, names):
    """
    Declare the read-only ``streams`` parameter with ``names``, a string array also when empty.

    rclpy declares a value ``[]`` as a byte array, and a parameter declared by its type
    alone has no value, which ``ros2 param get`` and ``ros2 param dump`` leave out: so
    the array is declared writable, set as a string array, then made read-only.
    """
    spec = config.STREAMS
    final = descriptor(spec)
    final.type = Parameter.Type.STRING_ARRAY.value
    writable = descriptor(spec)
    writable.read_only = False
    node.declare_parameter(spec.name, Parameter.Type.STRING_ARRAY, writable,
                           ignore_override=True)
    node.set_parameters([Parameter(spec.name, Parameter.Type.STRING_ARRAY, names)])
    node.set_descriptor(spec.name, final)


class SensorStreams:
    """
    The streams named by the ``streams`` parameter, declared and created at start-up.

    ``orientation_listeners`` is a list of ``f(stream name, header, (w, x, y, z))``
    called with each re-framed Imu orientation that is known (for other outputs of
    the node, such as Euler angles).
    """

    def __init__(self, node, given):
        """
        Declare the stream parameters on ``node`` and create the streams they configure.

        :param given: the last value given at start to each parameter
            (:func:`orientation_node.ros.parameters.given_parameters`)
        :raises orientation_node.ros.startup.StartupError: with the reason alone, for a stream
            parameter that is not valid at start-up
        """
        self.node = node
        self.streams = {}
        self.orientation_listeners = []
        self.static_tf = None
        self._pending = {}
        self._declared = False
        node.add_on_set_parameters_callback(self._check)
        node.add_post_set_parameters_callback(self._commit)
        try:
            config.check_given_types(given)
            names = config.check_names(given.get(config.STREAMS.name, []))
        except ValueError as error:
            raise StartupError(str(error)) from None
        _declare_streams(node, names)
        self._names = names
        for name in names:
            for s in config.STREAM_PARAMETERS:
                declare_given(node, f'{name}.{s.name}', given, s.default, descriptor(s))
        self._declared = True
        configs = {}
        for name in names:
            try:
                configs[name] = config.parse_stream(name, self._values(name))
            except ValueError as error:
                raise StartupError(str(error)) from None
        own = _own_topics(node, configs)
        outputs = [(name, stream.output, _check_topics(node, stream, own))
                   for name, stream in configs.items()]
        try:
            config.check_outputs(outputs)
        except ValueError as error:
            raise StartupError(str(error)) from None
        for name, stream in configs.items():
            self.streams[name] = Stream(node, stream, None, self.orientation_listeners)
        if any(c.mount is None for c in configs.values()):
            self._listen_to_tf_static()

    def _values(self, name, changes=None):
        changes = changes or {}
        values = {}
        for s in config.STREAM_PARAMETERS:
            full = f'{name}.{s.name}'
            values[s.name] = changes[full] if full in changes else (
                self.node.get_parameter(full).value)
        return values

    def _stream_of(self, parameter_name):
        head = parameter_name.split('.', 1)[0]
        return head if head in self._names and '.' in parameter_name else None

    def _check(self, parameters):
        """Refuse a run-time change that makes a stream's configuration invalid."""
        if not self._declared:
            return SetParametersResult(successful=True)
        changes = {}
        for p in parameters:
            if self._stream_of(p.name):
                changes[p.name] = p.value
        pending = {}
        for name in {self._stream_of(n) for n in changes}:
            try:
                pending[name] = config.parse_stream(name, self._values(name, changes))
            except (TypeError, ValueError) as error:
                return SetParametersResult(successful=False, reason=str(error))
        self._pending = pending
        return SetParametersResult(successful=True)

    def _commit(self, parameters):
        pending, self._pending = self._pending, {}
        if self.static_tf is None and any(c.mount is None for c in pending.values()):
            self._listen_to_tf_static()   # a stream switched to a mount from /tf_static
        for name, stream in pending.items():
            if name in self.streams:
                self.streams[name].reconfigure(stream)

    def _listen_to_tf_static(self):
        self.static_tf = StaticTransforms(self.node, self._static_changed)
        for stream in self.streams.values():
            stream.static_tf = self.static_tf

    def _static_changed(self):
        for stream in self.streams.values():
            stream.update_mount()
