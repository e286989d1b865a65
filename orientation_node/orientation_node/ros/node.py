r"""
The orientation_node ROS 2 node: rotations in, every representation out.

Run it (after ``. ./env.sh`` here, or ``source install/setup.bash`` in a workspace)::

    ros2 run orientation_node orientation_node --ros-args \
        --params-file install/orientation_node/share/orientation_node/config/orientation_node.yaml
    ros2 topic pub --once /axis_angle orientation_interfaces/msg/AxisAngle \
        "{axis: {x: 1.0, y: 1.0, z: 1.0}, angle: 2.0943951}"
    ros2 service call /orientation_node/convert_axis_angle \
        orientation_interfaces/srv/ConvertAxisAngle \
        "{axis_angle: {axis: {x: 1.0, y: 1.0, z: 1.0}, angle: 0.785398163}}"

Data flows one way: message -> :mod:`.conversions` -> :mod:`.rotation` ->
:mod:`.conversions` -> message. Callbacks are thin; parameters are validated by
a pure function and cached, so no callback reads a parameter per message.
"""

import faulthandler
import functools
import gc
import os
import sys
import threading
import time
import traceback
import warnings

from geometry_msgs.msg import PoseStamped, Quaternion
from orientation_interfaces.msg import AxisAngle, EulerAngles, EulerParameters, Orientation
from orientation_interfaces.srv import (ComposePoses, ConvertAxisAngle, ConvertEulerAngles,
                                        ConvertEulerParameters, ConvertQuaternion,
                                        ConvertRotationMatrix, ConvertRotationVector,
                                        Interpolate, RotateCloud, RotatePoints)
import rclpy
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.exceptions import NameValidationException, ParameterException
from rclpy.signals import SignalHandlerOptions
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from std_msgs.msg import Header
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from orientation_node.ros import batch
from orientation_node.ros import conversions as conv
from orientation_node.ros import diagnostics
from orientation_node.ros import endpoints
from orientation_node.ros import markers
from orientation_node.rules import layouts
from orientation_node.rules import policy
from orientation_node import rotation as rot
from orientation_node.ros import startup
from orientation_node.ros import stop
from orientation_node.ros.euler_streams import EulerStreams
from orientation_node.ros.parameters import NodeParameters, rclpy_refusal
from orientation_node.ros.rclpy_private import take_queued
from orientation_node.rules.policy import InputError
from orientation_node.ros.streams import reframe_cloud, SensorStreams

#: Most messages an input's callback takes from its queue after the one it was called with.
#: Few: the services of the node's executor get their turn between two such batches, and
#: the middleware keeps only the last 10 requests of each (the services' default QoS),
#: so a long batch would let a client's calls be dropped while the inputs catch up.
CATCH_UP = 10
#: How long a refused start may take to tear down after its line [s]; then it exits anyway.
REFUSED_EXIT_SEC = 1.5
# nodes whose construction failed, torn down by main() after the refusal line
_HALF_BUILT = []


def _guarded_service(callback):
    """
    Answer success=false for bad input (InputError) and for unexpected errors.

    Callbacks raise InputError naming the field; the message goes to the caller.
    Anything else is a bug: it is logged and answered, and the node keeps running.
    Either way the refusal is counted for /diagnostics.
    """
    service = callback.__name__[:-len('_callback')]

    @functools.wraps(callback)
    def wrapper(self, request, response):
        try:
            return callback(self, request, response)
        except InputError as error:
            self.health.refuse(service, str(error))
            response.success = False
            response.message = str(error)
            return response
        except Exception as error:  # noqa: B902 - the node must outlive any bug
            self.health.refuse(service, f'internal error: {error!r}')
            self.get_logger().error(
                f'{callback.__name__} failed: {error!r}\n{traceback.format_exc()}')
            response = type(response)()
            response.success = False
            response.message = f'internal error: {error!r}'
            return response
        finally:
            # a stop right after this gives the answer time to leave (destroy_node): the
            # time is taken again once the executor's step (its send) is over (stepped)
            self.answered_at = time.monotonic()
            self._answered = True
    return wrapper


def _guarded_topic(callback):
    """
    Drop a bad message with a throttled warning (InputError), or log an unexpected error.

    The topic named in the warning is the callback's name without ``_callback``.
    Either way nothing is published for the message and the node keeps running.
    """
    topic = callback.__name__[:-len('_callback')]

    @functools.wraps(callback)
    def wrapper(self, msg):
        self.health.receive(topic)
        try:
            return callback(self, msg)
        except InputError as error:
            self.health.drop(topic, str(error))
            self.get_logger().warning(f'dropped a message on {topic}: {error}',
                                      throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
        except Exception as error:  # noqa: B902 - the node must outlive any bug
            self.health.drop(topic, f'internal error: {error!r}')
            self.get_logger().error(
                f'{callback.__name__} failed: {error!r}\n{traceback.format_exc()}',
                throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
    return wrapper


class OrientationNode(Node):
    """Convert, compose, rotate and interpolate rotations over topics and services."""

    def __init__(self, argv, **kwargs):
        """
        Declare the parameters, create every entity, and only then watch parameter changes.

        One order: the values given at start are checked as a whole and declared; the
        publishers, subscriptions, services and the first pose follow; the parameter
        services and the change callback come last, so a change only ever meets a
        complete node.

        :param argv: the command line ``rclpy.init`` was given, where the values given
            at start are read from (``-p``, ``--params-file``)
        :raises orientation_node.ros.startup.StartupError: if a value given at start is invalid
        """
        self._argv = argv
        #: when a service of the node's executor last answered (time.monotonic()), or None
        self.answered_at = None
        self._answered = False
        super().__init__('orientation_node', start_parameter_services=False, **kwargs)
        try:
            self._build()
        except BaseException:
            # its participant is torn down by main(), within a bound, not whenever the
            # garbage collector or the interpreter's exit gets to it
            _HALF_BUILT.append(self)
            raise

    def _build(self):
        """Create everything of the node after rclpy's Node (see __init__)."""
        self.parameter_state = NodeParameters(self, self._argv)
        s = self.settings
        self._composed = s.initial_pose
        self.health = diagnostics.Health()

        topic_qos = endpoints.output(s.qos_depth)
        input_qos = endpoints.input_of(s.qos_depth, s.input_history)
        latched = endpoints.LATCHED
        # every publisher counts what it publishes, for /diagnostics
        out = self.health.output
        self.quaternion_pub = out(self.create_publisher(Quaternion, 'quaternion', topic_qos),
                                  'quaternion')
        self.orientation_pub = out(self.create_publisher(Orientation, 'orientation',
                                                         topic_qos), 'orientation')
        self.pose_pub = out(self.create_publisher(PoseStamped, 'pose', latched), 'pose')
        self.markers_pub = out(self.create_publisher(
            MarkerArray, 'markers', latched,
            event_callbacks=PublisherEventCallbacks(matched=self._markers_matched,
                                                    use_default_callbacks=False)), 'markers')
        self._last_input = None
        # /tf is absolute, as tf2 expects, also under a namespace (remap it for
        # namespaced trees: -r /tf:=tf)
        self.tf_pub = out(self.create_publisher(TFMessage, '/tf', endpoints.TF), '/tf')
        # the header of the outputs per input, filled anew each time (what goes out with
        # it is published, so serialized, at once: nothing keeps a reference)
        self._header_msg = Header()
        self.tf_timer = None
        self._schedule_tf(s.tf_rate)

        self.axis_angle_sub = self._create_input(
            AxisAngle, 'axis_angle', self.axis_angle_callback, input_qos)
        self.euler_parameters_sub = self._create_input(
            EulerParameters, 'euler_parameters', self.euler_parameters_callback, input_qos)
        self.euler_angles_sub = self._create_input(
            EulerAngles, 'euler_angles', self.euler_angles_callback, input_qos)
        # Imu, MagneticField and PointCloud2 streams re-framed through a mount, one per
        # name in the streams parameter; none by default (orientation_node.ros.streams).
        self.sensor_streams = SensorStreams(self, self.parameter_state.given)
        for topic in ('axis_angle', 'euler_parameters', 'euler_angles'):
            self.health.input(topic)
        diagnostics.watch_streams(self.health, self.sensor_streams)
        # Euler angles of the inputs and of the Imu streams, for plotting
        self.euler_streams = EulerStreams(self, self.health, self.sensor_streams)

        # the services with arrays are served beside the executor, on a thread of their
        # own (orientation_node.ros.batch), so a big request never holds up /tf and the inputs
        self.worker = arrays = batch.Worker(self, 'orientation-arrays',
                                            s.executor == 'single_threaded')
        self.service_handles = [
            self.create_service(ConvertAxisAngle, '~/convert_axis_angle',
                                self.convert_axis_angle_callback),
            self.create_service(ConvertEulerParameters, '~/convert_euler_parameters',
                                self.convert_euler_parameters_callback),
            self.create_service(ConvertQuaternion, '~/convert_quaternion',
                                self.convert_quaternion_callback),
            self.create_service(ConvertRotationMatrix, '~/convert_rotation_matrix',
                                self.convert_rotation_matrix_callback),
            self.create_service(ConvertRotationVector, '~/convert_rotation_vector',
                                self.convert_rotation_vector_callback),
            self.create_service(ConvertEulerAngles, '~/convert_euler_angles',
                                self.convert_euler_angles_callback),
            self.create_service(Trigger, '~/reset', self.reset_callback),
            arrays.create_service(ComposePoses, '~/compose_poses', self.compose_poses_callback),
            arrays.create_service(RotatePoints, '~/rotate_points', self.rotate_points_callback),
            arrays.create_service(Interpolate, '~/interpolate', self.interpolate_callback),
            arrays.create_service(RotateCloud, '~/rotate_cloud', self.rotate_cloud_callback),
        ]
        self.diagnostics = diagnostics.Diagnostics(self, self.health, s.publish_diagnostics,
                                                   [diagnostics.TypeWatch(self).check])
        self.publish_pose()
        self.parameter_state.watch(self._on_settings_changed)
        self.worker.start()
        self.get_logger().info(
            f'ready: composition={s.composition} euler_sequence={s.euler_sequence} '
            f'frame_id={s.frame_id}')

    # ------------------------------------------------------------------ entities

    def create_publisher(self, *args, event_callbacks=None, **kwargs):
        """
        Create a publisher with no QoS event handlers unless some are asked for.

        rclpy gives every publisher and subscription two default handlers (warnings
        about an incompatible QoS or type), each one more entity in the wait set the
        executor rebuilds on every wake-up: they were 22 of the node's 45 entities,
        for a warning the peer with the mismatched QoS or type logs on its own side
        too (docs/benchmarks.md, "Where the time goes"). rclpy's own publisher made by
        ``Node.__init__`` (/parameter_events) comes through here as well.
        """
        if event_callbacks is None:
            event_callbacks = PublisherEventCallbacks(use_default_callbacks=False)
        return super().create_publisher(*args, event_callbacks=event_callbacks, **kwargs)

    def create_subscription(self, *args, event_callbacks=None, **kwargs):
        """Create a subscription with no QoS event handlers unless some are asked for."""
        if event_callbacks is None:
            event_callbacks = SubscriptionEventCallbacks(use_default_callbacks=False)
        return super().create_subscription(*args, event_callbacks=event_callbacks, **kwargs)

    def _create_input(self, msg_type, topic, callback, qos):
        """
        Subscribe ``callback`` to the input ``topic``; it also handles what queued behind.

        An input that fell behind (a busy machine, a burst) costs one pass of the executor
        per message otherwise: up to :data:`CATCH_UP` messages already queued are taken
        after the one the executor took, as it would take them, in their order (as a
        sensor stream does, orientation_node.ros.streams).
        """
        def handle(msg):
            callback(msg)
            for _ in range(CATCH_UP):
                queued = take_queued(subscription)
                if queued is None:
                    return
                callback(queued)
        subscription = self.create_subscription(msg_type, topic, handle, qos)
        return subscription

    def destroy_node(self):
        """Stop the service thread (a call in progress ends first), then destroy the node."""
        if not hasattr(self, 'worker'):   # half built: nothing of ours runs yet
            return super().destroy_node()
        self.worker.stop()
        # an answer sent just before the stop gets its time to reach the client
        batch.grace(max((t for t in (self.answered_at, self.worker.sent_at) if t is not None),
                        default=None))
        return super().destroy_node()

    def stepped(self):
        """
        Note that the node's executor ended a step (call after each one).

        A step in which a service answered has sent that answer by now: a stop soon after
        gives it :data:`~orientation_node.ros.batch.ANSWER_GRACE_SEC` from here.
        """
        if self._answered:
            self._answered = False
            self.answered_at = time.monotonic()

    # ------------------------------------------------------------------ settings

    @property
    def settings(self):
        """Return the current validated parameter values (a parameters.Settings)."""
        return self.parameter_state.settings

    def _on_settings_changed(self, old, settings):
        if settings.tf_rate != old.tf_rate:
            self._schedule_tf(settings.tf_rate)
        if settings.publish_diagnostics != old.publish_diagnostics:
            self.diagnostics.enable(settings.publish_diagnostics)
        if (settings.publish_tf, settings.frame_id, settings.child_frame_id) != (
                old.publish_tf, old.frame_id, old.child_frame_id):
            self.publish_tf()

    def _schedule_tf(self, rate):
        """(Re)create the timer that re-stamps the transform at ``rate`` Hz (0: none)."""
        if self.tf_timer is not None:
            self.destroy_timer(self.tf_timer)
            self.tf_timer = None
        if rate > 0.0:
            self.tf_timer = self.create_timer(1.0 / rate, self.publish_tf)

    # ------------------------------------------------------------------ outputs

    def _header(self):
        """
        Return the node's one Header, now in frame_id and stamped now.

        Filled in place: every message it goes into is published before the next call.
        """
        header = self._header_msg
        header.frame_id = self.settings.frame_id
        stamp = header.stamp
        stamp.sec, stamp.nanosec = divmod(self.get_clock().now().nanoseconds, 1_000_000_000)
        return header

    def publish_pose(self, header=None):
        """
        Publish the composed pose (transient local, so late subscribers get it) and tf.

        ``header`` is the input's (one clock read per input), or None for a fresh one.
        """
        header = header if header is not None else self._header()
        position, q = self._composed
        pose = (position, rot.canonical(q))
        self.pose_pub.publish(conv.pose_stamped_to_cdr(header, pose))
        self.publish_tf(header, pose)
        if self.settings.publish_markers and self.markers_pub.get_subscription_count():
            self.publish_markers(header)

    def publish_tf(self, header=None, pose=None):
        """
        Broadcast the composed pose on /tf as frame_id -> child_frame_id, if anyone listens.

        ``header`` and ``pose`` (canonical) are the ones just published on ``pose``, or
        None for a re-stamp (the timer): a fresh header and the current composed pose.
        /tf is volatile: a listener that is not there yet would not get this message
        anyway, and gets the next re-stamp or change once it is (so nothing is built or
        serialized for nobody).
        """
        s = self.settings
        if not s.publish_tf or not self.tf_pub.get_subscription_count():
            return
        if pose is None:
            position, q = self._composed
            pose = (position, rot.canonical(q))
        header = header if header is not None else self._header()
        self.tf_pub.publish(conv.tf_message_to_cdr(header, s.child_frame_id, pose))

    def publish_markers(self, header):
        """Publish the composed pose's axes and the last input's axis as markers."""
        axis = None
        if self._last_input is not None:
            axis = rot.quaternion_to_axis_angle(self._last_input)[0]
        self.markers_pub.publish(markers.marker_array(header, self._composed, axis))

    def _markers_matched(self, info):
        """Give a subscriber that just joined the current markers."""
        if info.current_count_change > 0 and self.settings.publish_markers:
            self.publish_markers(self._header())

    def _publish_input(self, q):
        """
        Publish one valid input rotation on every output topic and compose it.

        The quaternion goes out first (what a client waits for), the secondary outputs
        after it; one header (one clock read) serves the Euler angles, pose and /tf.
        quaternion, pose and /tf go out as their serialized bytes (conversions.*_to_cdr).
        """
        self.quaternion_pub.publish(conv.quaternion_to_cdr(q))
        s = self.settings
        if self.orientation_pub.get_subscription_count():
            self.orientation_pub.publish(
                conv.fill_orientation(Orientation(), q, s.euler_sequence))
        header = self._header()
        self.euler_streams.input(header, q)
        self._composed = policy.follow(self._composed, q, s.composition)
        self._last_input = q
        self.publish_pose(header)

    # ------------------------------------------------------------------ topics

    @_guarded_topic
    def axis_angle_callback(self, msg):
        """Handle an AxisAngle on ``axis_angle``."""
        self._publish_input(policy.from_axis_angle(conv.vector3_from_msg(msg.axis), msg.angle,
                                                   'axis_angle'))

    @_guarded_topic
    def euler_parameters_callback(self, msg):
        """Handle EulerParameters on ``euler_parameters``."""
        q, note = policy.unit(conv.euler_parameters_from_msg(msg), 'euler_parameters',
                              self.settings, layouts.EULER_PARAMETERS)
        if note:
            self.get_logger().warning(f'euler_parameters: {note}',
                                      throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)
        self._publish_input(q)

    @_guarded_topic
    def euler_angles_callback(self, msg):
        """Handle EulerAngles on ``euler_angles``."""
        self._publish_input(policy.from_euler_angles(msg.sequence, msg.angles.tolist(),
                                                     'euler_angles', self.settings))

    # ------------------------------------------------------------------ services

    def _convert(self, request, response, parse):
        q, note = parse()
        sequence = policy.sequence(request.euler_sequence, 'euler_sequence', self.settings)
        conv.fill_orientation(response.orientation, q, sequence)
        response.success = True
        response.message = note
        return response

    @_guarded_service
    def convert_axis_angle_callback(self, request, response):
        """Serve ``~/convert_axis_angle``."""
        a = request.axis_angle
        return self._convert(request, response, lambda: (policy.from_axis_angle(
            conv.vector3_from_msg(a.axis), a.angle, 'axis_angle'), ''))

    @_guarded_service
    def convert_euler_parameters_callback(self, request, response):
        """Serve ``~/convert_euler_parameters``."""
        return self._convert(request, response, lambda: policy.unit(
            conv.euler_parameters_from_msg(request.euler_parameters), 'euler_parameters',
            self.settings, layouts.EULER_PARAMETERS))

    @_guarded_service
    def convert_quaternion_callback(self, request, response):
        """Serve ``~/convert_quaternion``."""
        return self._convert(request, response, lambda: policy.unit(
            conv.quaternion_from_msg(request.quaternion), 'quaternion', self.settings))

    @_guarded_service
    def convert_rotation_matrix_callback(self, request, response):
        """Serve ``~/convert_rotation_matrix``."""
        return self._convert(request, response, lambda: (policy.from_matrix(
            request.rotation_matrix.tolist(), 'rotation_matrix'), ''))

    @_guarded_service
    def convert_rotation_vector_callback(self, request, response):
        """Serve ``~/convert_rotation_vector``."""
        return self._convert(request, response, lambda: (policy.from_rotation_vector(
            conv.vector3_from_msg(request.rotation_vector), 'rotation_vector'), ''))

    @_guarded_service
    def convert_euler_angles_callback(self, request, response):
        """Serve ``~/convert_euler_angles``."""
        e = request.euler_angles
        return self._convert(request, response, lambda: (policy.from_euler_angles(
            e.sequence, e.angles.tolist(), 'euler_angles', self.settings), ''))

    @_guarded_service
    def compose_poses_callback(self, request, response):
        """Serve ``~/compose_poses``."""
        s = self.settings
        frame = policy.frame(request.frame, s)
        policy.check_size(len(request.poses), 'poses', s)
        poses, notes = policy.poses(map(conv.pose_from_msg, request.poses), s)
        conv.pose_to_msg(policy.compose(poses, frame), response.pose)
        response.success = True
        response.message = policy.summarize(notes)
        return response

    @_guarded_service
    def rotate_points_callback(self, request, response):
        """Serve ``~/rotate_points``."""
        s = self.settings
        policy.check_size(len(request.points), 'points', s,
                          'send a sensor_msgs/PointCloud2 to ~/rotate_cloud instead')
        q, note = policy.unit(conv.quaternion_from_msg(request.rotation), 'rotation', s)
        response.points = policy.rotate_points(q, request.points, batch.rotate_in_place)
        response.success = True
        response.message = note
        return response

    @_guarded_service
    def rotate_cloud_callback(self, request, response):
        """Serve ``~/rotate_cloud``: the cloud re-framed in its own buffer, p' = R p + t."""
        q, note = policy.unit(conv.quaternion_from_msg(request.rotation), 'rotation',
                              self.settings)
        t = policy.translation(conv.vector3_from_msg(request.translation), 'translation')
        frame = policy.cloud_frame(request.frame_id, 'frame_id')
        cloud = reframe_cloud(request.cloud, rot.quaternion_to_matrix(q), t, 'cloud')
        if frame:
            cloud.header.frame_id = frame
        response.cloud = cloud
        response.success = True
        response.message = note
        return response

    @_guarded_service
    def interpolate_callback(self, request, response):
        """Serve ``~/interpolate``."""
        s = self.settings
        policy.check_size(len(request.fractions), 'fractions', s)
        start, note1 = policy.unit(conv.quaternion_from_msg(request.start), 'start', s)
        end, note2 = policy.unit(conv.quaternion_from_msg(request.end), 'end', s)
        response.quaternions = [conv.quaternion_to_msg(q) for q in policy.interpolate(
            start, end, request.fractions.tolist())]
        response.success = True
        response.message = policy.summarize([n for n in (note1, note2) if n])
        return response

    @_guarded_service
    def reset_callback(self, request, response):
        """Serve ``~/reset``: the composed pose goes back to initial_pose."""
        self._composed = self.settings.initial_pose
        self._last_input = None
        self.publish_pose()
        response.success = True
        response.message = 'composed pose reset to initial_pose'
        return response


def _refuses_environment():
    """Return whether rcl refuses this process's environment with no arguments at all."""
    context = rclpy.Context()
    try:
        rclpy.init(args=[], context=context, signal_handler_options=SignalHandlerOptions.NO)
    except RuntimeError:
        return True
    context.try_shutdown()
    return False


def main(args=None):
    """
    Run the node until SIGINT or SIGTERM; exit 1 with one clear line on bad start-up.

    Only the start can be refused (:func:`_start`); once the node runs, a callback that
    raises is logged and the node goes on (:func:`spin`).
    """
    stop.install()   # also when started as `python -m orientation_node.ros.node`
    node = None
    code = 0
    try:
        node = _start(args)
        if node is not None:
            spin(node)
    except ExternalShutdownException:
        pass
    except startup.StartupError as error:
        print(f'{startup.PREFIX}{error}', file=sys.stderr, flush=True)
        code = 1
    except Exception as error:  # noqa: B902 - a bug of the start: still one line
        if node is not None:
            raise
        print(f'{startup.PREFIX}internal error: {error!r}', file=sys.stderr, flush=True)
        code = 1
    finally:
        stop.ignore_further()
        if code or _HALF_BUILT:
            _refused_exit(code or 1)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


def _refused_exit(code):
    """
    Tear down what a refused start made, then end the process with ``code`` at once.

    The middleware's tear-down joins its threads with no bound (a peer that died holding
    a shared-memory lock costs it a second or more per lock), and by now signals are
    ignored: a watchdog outside the interpreter lock (faulthandler's) ends the process
    with exit code 1 after :data:`REFUSED_EXIT_SEC` if it is not done by then. The
    interpreter's own finalization is skipped: there is nothing left for it to do.
    """
    sys.stdout.flush()
    sys.stderr.flush()
    quiet = open(os.devnull, 'w')   # the watchdog's dump of the stacks goes nowhere
    faulthandler.dump_traceback_later(REFUSED_EXIT_SEC, exit=True, file=quiet)
    try:
        while _HALF_BUILT:
            _HALF_BUILT.pop().destroy_node()
        rclpy.try_shutdown()
    except BaseException:   # noqa: B902 - the line is out; nothing else may be printed
        pass
    finally:
        os._exit(code)


def _start(args):
    """
    Initialize rclpy and create the node; return it, or None if stopped meanwhile.

    :raises orientation_node.ros.startup.StartupError: why the start cannot go on
    """
    # rcl and the middleware print their own lines about a refused start; the one
    # line of main() replaces them (they are written out when the node does start)
    with startup.held_stderr():
        argv = sys.argv if args is None else args   # what rclpy.init reads
        secured = startup.decide_security(os.environ)
        try:
            # rclpy's own signal handlers raise KeyboardInterrupt inside its C++ code
            # on a second SIGINT (see orientation_node.ros.stop); ours only set a flag.
            rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        except RuntimeError as error:   # rcl refused the command line or the keystore
            raise startup.StartupError(startup.init_failure(
                argv, os.environ, secured, error,
                environment=not secured and _refuses_environment())) from None
        if stop.requested:
            return None
        # before the middleware creates its participant, which it may not survive
        startup.check_domain(os.environ, rclpy.get_default_context().get_domain_id())
        with warnings.catch_warnings():
            # rclpy warns 'Failed to fini rosout publisher' after a node it could not
            # create (e.g. no DDS security); the error itself is reported below
            warnings.filterwarnings('ignore', 'Failed to fini rosout publisher')
            try:
                node = OrientationNode(argv)
            except ParameterException as error:   # rclpy refused its own (use_sim_time:=5)
                raise startup.StartupError(rclpy_refusal(error)) from None
            except NameValidationException as error:   # -r __node:= too long for its services
                raise startup.StartupError(startup.name_refusal(error)) from None
            except RuntimeError as error:
                # rcl checks the namespace and the name only when it creates the node
                problem = startup.node_name_failure(argv)
                if problem:
                    raise startup.StartupError(problem) from None
                if secured:
                    raise startup.StartupError(startup.security_failure(
                        os.environ, error, middleware=True)) from None
                if type(error).__name__ != 'RCLError':   # not rcl's: the node's own error
                    raise
                raise startup.StartupError(
                    f'rcl could not create the node: {startup.rcl_text(error)}') from None
    unknown = startup.unknown_parameters(node.parameter_state.given,
                                         node.list_parameters([], 0).names)
    if unknown:
        node.get_logger().warning(unknown)
    return node


def spin(node):
    """Execute the node's callbacks until a stop is requested or rclpy shuts down."""
    # Everything made so far lives as long as the node: keep it out of the
    # garbage collector's scans, so collections stay short under load.
    gc.collect()
    gc.freeze()
    if node.settings.executor == 'events':
        executor = EventsExecutor()
        executor.add_node(node)

        def step():
            executor.spin_once(timeout_sec=0.1)
            node.stepped()
    else:
        # No timeout: spin_once(timeout) makes a new rcl timer on every wake-up.
        # A signal triggers a guard condition instead, whose (empty) callback ends
        # the wait, and the loop sees stop.requested (stop.wake_on_signal).
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        woken = node.create_guard_condition(   # this thread's alone (batch.ThreadGroup)
            lambda: None, callback_group=batch.ThreadGroup(threading.get_ident()))
        stop.wake_on_signal(woken.trigger)

        def step():
            executor.spin_once()
            node.stepped()
    execute(step, lambda: not stop.requested and rclpy.ok(), node.get_logger())


def execute(step, running, logger):
    """
    Call ``step()`` (one executor wake-up) while ``running()``; no callback error ends it.

    An error a callback lets escape into the executor (one raised inside rclpy's own
    callbacks, for one) is logged with its traceback, throttled, and the loop goes on,
    as the guarded topic and service callbacks do: once the node runs, a bad message or
    call never ends it, and nothing it raises reads as a refused start.
    """
    while running():
        try:
            step()
        except ExternalShutdownException:
            raise
        except Exception as error:  # noqa: B902 - the node must outlive any bug
            logger.error(f'a callback failed: {error!r}\n{traceback.format_exc()}',
                         throttle_duration_sec=endpoints.WARN_THROTTLE_SEC)


if __name__ == '__main__':
    sys.exit(main())
