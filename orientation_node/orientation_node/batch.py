"""
Services on threads of their own, so /tf, the topic inputs and small calls keep flowing.

rclpy turns a request into Python objects before any callback sees it (a
``geometry_msgs/Point`` object per point: about 3 s for 1 000 000 points here) and
the response back after it returns, both on the thread that executes the service.
On the node's single-threaded executor that thread is the one that also re-stamps
/tf and handles every input, so one big call would stop them for seconds.

:class:`Worker` serves some of the node's services on one thread of its own: they
are created in its :class:`WorkerGroup`, which the node's executor never waits on
(its ``can_execute`` is false on any other thread), and the worker waits on exactly
those services with an executor of its own that takes only that group. The node has
two: one for the services whose requests have arrays (``~/rotate_points``,
``~/compose_poses``, ``~/interpolate``: a big one takes seconds) and one for the six
``~/convert_*`` services (answered at once, also while a big request is served).
The first also serves them from a DDS participant of its own (:class:`_Participant`),
so a big response's megabytes never go through the transport that /tf and the topics
use. Both kinds of callback only read the node's settings and count refusals. The
topics, timers, ``~/reset`` and the parameter services stay on the node's executor,
which is unchanged and now waits on 8 services instead of 17 on each wake-up. While
a big request is (de)serialized the threads share the interpreter lock, which the
busy one hands over every ``sys.getswitchinterval()`` (5 ms), so the others wait at
most that long for it.

:func:`rotate_in_place` is the batch rotation of ``~/rotate_points`` with numpy:
the same nine multiplications per point, in the same order, as
:func:`orientation_node.rotation.rotate_many` (so the same floats), written back
into the request's own Point objects, which then become the response's (no second
set of objects: a request of n points takes about half the memory it took before).
"""

import gc
import threading
import time

import numpy
import rclpy
from rclpy.callback_groups import CallbackGroup
from rclpy.context import Context
from rclpy.exceptions import InvalidHandle
from rclpy.executors import (ConditionReachedException, ExternalShutdownException,
                             ShutdownException, SingleThreadedExecutor, TimeoutException,
                             await_or_execute)
from rclpy import logging
from rclpy.logging import get_logger, LoggingSeverity
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions

from orientation_node import conversions as conv
from orientation_node import rotation as rot
from orientation_node import unlocked

__all__ = ['Worker', 'WorkerGroup', 'rotate_in_place']

_LOGGER = get_logger('orientation_node.batch')
#: How long a stop waits for a call in progress [s] (README, "Stopping").
STOP_TIMEOUT_SEC = 5.0
#: How long the participant stays after a call answered during a stop [s].
ANSWER_GRACE_SEC = 1.0


class WorkerGroup(CallbackGroup):
    """A callback group whose entities only the worker thread executes."""

    def __init__(self):
        super().__init__()
        self.thread_id = None
        #: when the worker thread last sent a response (time.monotonic()), or None
        self.sent_at = None

    def can_execute(self, entity):
        return threading.get_ident() == self.thread_id

    def beginning_execution(self, entity):
        return threading.get_ident() == self.thread_id

    def ending_execution(self, entity):
        pass


class _GroupExecutor(SingleThreadedExecutor):
    """
    An executor that waits on the entities of one callback group only.

    Its services take and send through :mod:`orientation_node.unlocked` (rcl called
    with the interpreter lock released, the request and response freed a slice at a
    time), or through rclpy when that cannot be set up.
    """

    def __init__(self, group, context):
        super().__init__(context=context)
        self._group = group
        self._io = {}

    def can_execute(self, entity):
        return entity.callback_group is self._group and not entity._executor_event

    def _take_service(self, srv):
        if srv.srv_type not in self._io:
            # rclpy's handle gives the rcl_service_t address as .pointer; without it, rclpy's path
            self._io[srv.srv_type] = (unlocked.service_io(srv.srv_type)
                                      if hasattr(srv.handle, 'pointer') else None)
        io = self._io[srv.srv_type]
        if io is None:
            return super()._take_service(srv)
        try:
            with srv.handle:
                taken = io.take(srv.handle)
        except InvalidHandle:   # destroyed meanwhile: nothing to do, as in rclpy
            return None
        except Exception as error:  # noqa: B902 - rclpy would never wait on it again
            # an exception here escapes before rclpy marks the service ready to be
            # waited on again; this request is lost, the service goes on
            _LOGGER.error(f'{srv.srv_name}: could not take a request: {error!r}',
                          throttle_duration_sec=10.0)
            return None
        if taken is None:
            return None
        request, request_id = taken

        async def _execute():
            response = await await_or_execute(srv.callback, request, srv.srv_type.Response())
            # exactly the type: the generated C conversion asserts it (a subclass too)
            if type(response) is not srv.srv_type.Response:
                raise TypeError(f'{srv.srv_name}: the callback returned {type(response)!r}')
            # destroyed meanwhile (a stop abandoned this call, and said so): InvalidHandle,
            # as from rclpy's own send; the worker's loop drops it
            with srv.handle:
                io.send(srv.handle, response, request_id)
            self._group.sent_at = time.monotonic()
            unlocked.release(request, response)
        return _execute


class _GroupView:
    """
    What the executor reads of a node, cut to one group's services.

    rclpy's executor rebuilds its wait set from every entity of the nodes it is given
    on each wake-up (and asks each one's group); given this instead of the node, the
    worker's executor looks at its own few services only.
    """

    subscriptions = timers = clients = guards = waitables = ()

    def __init__(self, node, group):
        self.services = [srv for srv in node.services if srv.callback_group is group]


class Worker:
    """The thread that serves the node's :class:`WorkerGroup` entities."""

    def __init__(self, node, name, enabled=True, participant=None):
        """
        Make the group; :meth:`create_service` its services, then :meth:`start`.

        Not ``enabled`` (the node on rclpy's EventsExecutor, which runs every entity of
        a node whatever its group), :attr:`group` is None, the node's default group,
        the services are the node's own, start does nothing and stop only gives an
        answer sent just before it its grace (see :meth:`stepped`).

        ``participant``, when enabled: the command-line arguments the process was
        started with. The services are then served from a DDS participant of their own
        (see :class:`_Participant`), so the megabytes of a big response never share the
        node's transport with /tf and the topics. None: from the node's participant.
        """
        self.node = node
        self.name = name
        self.group = WorkerGroup() if enabled else None
        self._own = _Participant(node, participant) if enabled and participant is not None \
            else None
        self._serving = node if self._own is None else self._own.node
        self._stopping = False
        self._executor = None
        self._thread = None
        #: the name of the service whose call the thread is executing, or None
        self.busy = None
        # not enabled: whether a callback returned during the executor's current step
        self._returned = False
        #: not enabled: when a step that answered a call ended (time.monotonic()), or None
        self.sent_at = None

    def create_service(self, srv_type, name, callback):
        """
        Create the service ``name`` (resolved as the node resolves it) in this group.

        Its name is the one the node would give it (``~/rotate_points`` is
        ``<namespace>/<node name>/rotate_points``, the node's remappings applied), also
        when it is served from a participant of its own.
        """
        if self._own is not None:   # the node's rules, not the hidden node's (it has none)
            name = self.node.resolve_service_name(name)
        srv = self._serving.create_service(srv_type, name, callback,
                                           callback_group=self.group)
        if self.group is None:
            srv.callback = self._noting(srv.service_name, callback)
        return srv

    def _noting(self, name, callback):
        # not enabled: the node's executor runs the callback and sends its response in
        # one step (see stepped); the debug line is the thread's
        def noted(request, response):
            _LOGGER.debug(f'{name}: serving a call')
            response = callback(request, response)
            self._returned = True
            return response
        return noted

    def stepped(self):
        """
        Not enabled: note that the node's executor ended a step (call after each one).

        A step in which one of the services returned has sent its response by now: a
        stop right after it gives that answer :data:`ANSWER_GRACE_SEC`, as the thread's
        answers get.
        """
        if self._returned:
            self._returned = False
            self.sent_at = time.monotonic()

    def start(self):
        """Start serving the group's entities on a thread of their own."""
        if self.group is None:
            return
        self._executor = _GroupExecutor(self.group, self._serving.context)
        self._thread = threading.Thread(target=self._run, name=self.name, daemon=True)
        self._thread.start()

    def _stopped(self):
        return self._stopping

    def _run(self):
        self.group.thread_id = threading.get_ident()
        nodes = [_GroupView(self._serving, self.group)]
        while not self._stopping:
            try:
                handler, entity, _ = self._executor.wait_for_ready_callbacks(
                    None, nodes, self._stopped)
            except (ConditionReachedException, ShutdownException, TimeoutException):
                continue
            except ExternalShutdownException:
                return
            # rclpy takes the request and sends the response inside handler(): with the
            # cyclic collector off meanwhile, (de)serializing a million Point objects
            # does not trigger collections that rescan them (40 % of the time here)
            try:
                self.busy = entity.service_name     # resolved, as a user names it
            except InvalidHandle:   # destroyed: only a stop does that
                return
            _LOGGER.debug(f'{self.busy}: serving a call')
            gc.disable()
            try:
                handler()
            finally:
                gc.enable()
                self.busy = None
            error = handler.exception()
            if isinstance(error, InvalidHandle) and self._stopping:
                continue    # the send of a call a stop abandoned (and reported)
            if error is not None:   # the services answer their own errors
                self.node.get_logger().error(f'{self.name}: {error!r}')

    def stop(self, timeout=STOP_TIMEOUT_SEC):
        """
        Let a call in progress finish (up to ``timeout`` s), then end the thread.

        A call in progress is named in one line. An answer sent less than
        :data:`ANSWER_GRACE_SEC` before the end of the wait (during it, or just before the
        stop) gets the rest of that time to leave the participant. Calls not yet taken
        are not answered. A call still in progress after ``timeout`` is
        abandoned, with one warning naming its service: its client gets no answer, and
        the thread, a daemon, ends with the process (a send it reaches after the service
        is destroyed is dropped quietly).
        """
        self._stopping = True
        if self._thread is None:
            self._grace(self.sent_at)
        else:
            self._executor.wake()
            busy = self.busy
            if busy is not None:
                self.node.get_logger().info(
                    f'stopping: waiting up to {timeout:g} s for the call in progress on {busy}')
            self._thread.join(timeout)
            self._grace(self.group.sent_at)
            busy = self.busy or busy
            if self._thread.is_alive() and busy is not None:
                self.node.get_logger().warning(
                    f'stopping: abandoned the call in progress on {busy} after {timeout:g} s; '
                    'its client gets no answer')
            self._executor.shutdown(0)
        if self._own is not None:
            self._own.close()     # and the participant of its own, if any
            self._own = None

    @staticmethod
    def _grace(sent_at):
        # rcl has no way to wait until a client took its answer, and closing the
        # participant drops what it has not delivered yet: a 1 000 000-point answer sent
        # during the stop was lost so every time here, and arrived with this pause
        if sent_at is not None:
            left = sent_at + ANSWER_GRACE_SEC - time.monotonic()
            if left > 0:
                time.sleep(left)


class _Participant:
    """
    A DDS participant of the worker's own, with a hidden node to serve from.

    Why: a big response (24 MB for 1 000 000 points) is written through the transport
    of the participant that serves it. From the node's own participant it filled the
    buffers /tf and the topic outputs share (Fast DDS's shared-memory segment and UDP
    socket are per participant), so that now and then a /tf sample was dropped and
    repaired by the reliable protocol 0.4-1.2 s later, and every later /tf sample
    waited for it (bench/where_the_time_goes.md). rclpy makes one participant per
    context: this is a second :class:`rclpy.context.Context`, initialized with the
    process's own command line (so the same ``--enclave``, log level and domain) and
    its own signal handlers off (the node's module handles signals), and one node in
    it that ignores that command line's remappings and parameters.

    The node is hidden (its name begins with ``_``, as ``ros2 node list`` and ``ros2
    param list`` skip by default) and lives in the node's namespace:
    ``_<node name>_arrays``. Its services keep the names the node gives them. It has
    no parameter services, no type description service and no /rosout: its log lines
    are the node's.
    """

    def __init__(self, node, args):
        self.context = Context()
        # With DDS security on, rcl's init logs 'Found security directory: <enclave>'
        # (INFO, logger rcl) for each context: the node's has said it for the same
        # command line and environment, so this context's INFO lines of rcl would only
        # repeat it. Its warnings and errors still show, and all of it with a
        # --log-level that asks rcl for debug lines.
        level = logging.get_logger_level('rcl')
        if logging.get_logger_effective_level('rcl') == LoggingSeverity.INFO:
            logging.set_logger_level('rcl', LoggingSeverity.WARN)
        try:
            rclpy.init(args=args, context=self.context,
                       domain_id=node.context.get_domain_id(),
                       signal_handler_options=SignalHandlerOptions.NO)
        finally:
            logging.set_logger_level('rcl', level)
        try:
            self.node = rclpy.create_node(
                f'_{node.get_name()}_arrays', namespace=node.get_namespace(),
                context=self.context, use_global_arguments=False,
                start_parameter_services=False, enable_rosout=False,
                parameter_overrides=[Parameter('start_type_description_service', value=False)])
        except BaseException:
            self.context.try_shutdown()
            raise

    def close(self):
        """Destroy the node and shut its context down."""
        self.node.destroy_node()
        self.context.try_shutdown()


#: Points rotated per numpy pass: bounds the temporary lists and arrays (about 150 B
#: per point of a chunk) whatever the size of the request.
CHUNK = 65536


def rotate_in_place(q, points):
    """
    Rotate geometry_msgs/Point messages by the unit rotation ``q`` in place; return them.

    The result equals :func:`orientation_node.rotation.rotate_many` for every point;
    when any point is not finite or a rotated one overflows, the points are left
    unchanged and rotate_many's answer (or its error naming the point) is used.

    :raises orientation_node.rotation.RotationError: as rotate_many does
    """
    (a, b, c), (d, e, f), (g, h, i) = rot.quaternion_to_matrix(q)
    chunks = []
    with numpy.errstate(all='ignore'):
        for start in range(0, len(points), CHUNK):
            x, y, z = (numpy.array(column, dtype=float)
                       for column in conv.points_columns(points[start:start + CHUNK]))
            rotated = (a * x + b * y + c * z, d * x + e * y + f * z, g * x + h * y + i * z)
            if not all(numpy.isfinite(column).all() for column in rotated):
                return conv.points_to_msgs(rot.rotate_many(q, conv.points_from_msgs(points)))
            chunks.append(rotated)
    # only now, with every point known to be fine, are the messages changed
    for index, rotated in enumerate(chunks):
        start = index * CHUNK
        conv.fill_points(points[start:start + CHUNK], *(column.tolist() for column in rotated))
    return points
