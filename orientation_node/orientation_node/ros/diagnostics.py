"""
The node's health on ``/diagnostics``: what came in, what went out, what was refused.

:class:`Health` counts, per topic, the messages received and published and the
inputs dropped, and the service calls refused; :meth:`Health.report` turns the counts
since the last report into one status (plain values, no rclpy, unit-tested).
:class:`Diagnostics` publishes that status once a second as a
``diagnostic_msgs/DiagnosticArray`` on ``/diagnostics`` (absolute, where
diagnostic_aggregator and rqt_robot_monitor look), while the ``publish_diagnostics``
parameter is true.

On the same 1 Hz timer, also while the statuses are off, :class:`TypeWatch` warns once
about each publisher on an input topic whose type is not the node's: DDS matches a
publisher and a subscription only when their types agree, so those messages never
arrive, and without the default QoS event handlers (left out for speed,
orientation_node.ros.node) neither side would say so
(:func:`wrong_type_publishers`, :func:`wrong_type_warning`: plain values, unit-tested).

The status (one, named after the node, e.g. ``orientation_node``):

- level ``OK``, or ``WARN`` while inputs are being dropped (one or more since the
  last report), message ``ok`` or ``dropping inputs: N in the last T s``;
- values, in this order: ``in <topic> [Hz]`` for each subscribed topic, ``out <topic>
  [Hz]`` for each published one (rates over the last report's period), ``dropped
  inputs`` and ``refused calls`` (counts since start), ``last drop`` and ``last refusal``
  (``<topic or service>: <reason>``, empty until one happens).
"""

import threading
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

__all__ = ['Health', 'Report', 'Diagnostics', 'TypeWatch', 'wrong_type_publishers',
           'wrong_type_warning', 'watch_streams', 'PERIOD_SEC', 'OK', 'WARN']

#: Seconds between two statuses on /diagnostics (1 Hz).
PERIOD_SEC = 1.0
#: The levels used (diagnostic_msgs/DiagnosticStatus).
OK = DiagnosticStatus.OK
WARN = DiagnosticStatus.WARN


class Report:
    """One status: ``level`` (OK or WARN), ``message``, ``values`` as (key, text) pairs."""

    __slots__ = ('level', 'message', 'values')

    def __init__(self, level, message, values):
        self.level = level
        self.message = message
        self.values = values


class _Counted:
    """A publisher whose publish() also counts one message on its topic."""

    __slots__ = ('_publisher', '_count', '_topic')

    def __init__(self, publisher, count, topic):
        self._publisher = publisher
        self._count = count
        self._topic = topic

    def publish(self, msg):
        self._publisher.publish(msg)
        self._count[self._topic] += 1

    def get_subscription_count(self):
        # asked per input of most publishers: not through __getattr__'s failed lookup
        return self._publisher.get_subscription_count()

    def __getattr__(self, name):
        return getattr(self._publisher, name)


class Health:
    """Counts of the node's traffic since start, and the rates since the last report."""

    def __init__(self, clock=time.monotonic):
        self._clock = clock
        self.received = {}
        self.published = {}
        self.dropped = 0
        self.refused = 0
        self.last_drop = ''
        self.last_refusal = ''
        self._since = clock()
        self._at_last = ({}, {}, 0)
        # the services with arrays are answered on a thread of their own (ros/batch.py)
        self._refusals = threading.Lock()

    def input(self, topic):
        """Register a subscribed topic (listed, at 0 Hz, before its first message)."""
        self.received.setdefault(topic, 0)

    def output(self, publisher, topic):
        """Register a published topic; return the publisher, counting what it publishes."""
        self.published.setdefault(topic, 0)
        return _Counted(publisher, self.published, topic)

    def receive(self, topic):
        """Count one message received on ``topic``."""
        self.received[topic] = self.received.get(topic, 0) + 1

    def drop(self, topic, reason):
        """Count one input dropped on ``topic`` for ``reason``."""
        self.dropped += 1
        self.last_drop = f'{topic}: {reason}'

    def refuse(self, service, reason):
        """Count one service call refused, for ``reason`` (from any thread)."""
        with self._refusals:
            self.refused += 1
            self.last_refusal = f'{service}: {reason}'

    def report(self):
        """Return the :class:`Report` of the period since the last one, and start a new one."""
        now = self._clock()
        elapsed = now - self._since
        received, published, dropped = self._at_last

        def rate(counts, before, topic):
            n = counts[topic] - before.get(topic, 0)
            return f'{n / elapsed:.1f}' if elapsed > 0 else '0.0'
        values = [(f'in {t} [Hz]', rate(self.received, received, t)) for t in self.received]
        values += [(f'out {t} [Hz]', rate(self.published, published, t))
                   for t in self.published]
        values += [('dropped inputs', str(self.dropped)), ('refused calls', str(self.refused)),
                   ('last drop', self.last_drop), ('last refusal', self.last_refusal)]
        recent = self.dropped - dropped
        if recent:
            level, message = WARN, f'dropping inputs: {recent} in the last {elapsed:.1f} s'
        else:
            level, message = OK, 'ok'
        self._since = now
        self._at_last = (dict(self.received), dict(self.published), self.dropped)
        return Report(level, message, values)


class Diagnostics:
    """Publish the node's :class:`Health` on /diagnostics at 1 Hz while enabled."""

    def __init__(self, node, health, enabled, checks=()):
        """
        Start publishing if ``enabled`` (the publish_diagnostics parameter).

        :param checks: functions called on each tick of the 1 Hz timer, also while the
            statuses are off (:meth:`TypeWatch.check`)
        """
        self.node = node
        self.health = health
        self.name = node.get_fully_qualified_name().lstrip('/')
        self.publisher = None
        self.checks = list(checks)
        self.enable(enabled)
        self.timer = node.create_timer(PERIOD_SEC, self.tick)

    def enable(self, enabled):
        """Start or stop the 1 Hz statuses; off, the node has no /diagnostics publisher."""
        if enabled and self.publisher is None:
            self.publisher = self.node.create_publisher(DiagnosticArray, '/diagnostics', 10)
            self.health.report()     # the first status covers the time from now
        elif not enabled and self.publisher is not None:
            self.node.destroy_publisher(self.publisher)
            self.publisher = None

    def tick(self):
        """Run the checks, then publish a status while enabled."""
        for check in self.checks:
            check()
        if self.publisher is not None:
            self.publish()

    def publish(self):
        """Publish one status of the period since the last."""
        report = self.health.report()
        status = DiagnosticStatus(level=report.level, name=self.name, message=report.message,
                                  hardware_id='',
                                  values=[KeyValue(key=k, value=v) for k, v in report.values])
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self.publisher.publish(msg)


def wrong_type_publishers(subscribed, publishers):
    """
    Return ``{(topic, type): publisher node names}`` of the publishers of another type.

    :param subscribed: ``{topic: type}`` of the node's subscriptions (``pkg/msg/Name``)
    :param publishers: ``{topic: [(type, node name)]}`` as the graph shows them
    """
    found = {}
    for topic, expected in subscribed.items():
        for kind, node in publishers.get(topic, ()):
            if kind != expected:
                found.setdefault((topic, kind), set()).add(node)
    return {key: sorted(nodes) for key, nodes in found.items()}


def wrong_type_warning(topic, expected, kind, nodes):
    """Return the warning about ``nodes`` publishing ``kind`` on ``topic`` (``expected``)."""
    who = ', '.join(nodes)
    return (f'{topic}: {who} publish{"es" if len(nodes) == 1 else ""} {kind}, but this node '
            f'subscribes to {expected} there, so none of those messages arrive')


def _type_name(msg_type):
    """Return ``pkg/msg/Name`` of a message class."""
    return f'{msg_type.__module__.split(".")[0]}/msg/{msg_type.__name__}'


class TypeWatch:
    """Warn once about each publisher type on one of the node's input topics it cannot take."""

    def __init__(self, node):
        """Watch every subscription of ``node``, also the ones made later."""
        self.node = node
        #: the (topic, type) pairs warned about and still on the graph
        self.warned = set()

    def check(self):
        """Look at the graph; warn about each (topic, type) found that was not there before."""
        subscribed = {s.topic_name: _type_name(s.msg_type) for s in self.node.subscriptions}
        publishers = {}
        for topic in subscribed:
            publishers[topic] = [
                (info.topic_type, f"{info.node_namespace.rstrip('/')}/{info.node_name}")
                for info in self.node.get_publishers_info_by_topic(topic)]
        found = wrong_type_publishers(subscribed, publishers)
        for topic, kind in sorted(found.keys() - self.warned):
            self.node.get_logger().warning(wrong_type_warning(
                topic, subscribed[topic], kind, found[(topic, kind)]))
        self.warned = set(found)


def watch_streams(health, streams):
    """
    Count the traffic of the sensor streams (orientation_node.ros.streams) in ``health``.

    Each stream's input is counted as received when its re-framing starts and as
    dropped when that raises (the stream then drops the message, as it says); its
    publisher counts what it publishes.
    """
    for stream in streams.streams.values():
        topic = stream.config.input
        health.input(topic)
        stream.publisher = health.output(stream.publisher, stream.config.output)
        stream.reframe = _counting(health, topic, stream.reframe)


def _counting(health, topic, reframe):
    def counted(msg):
        health.receive(topic)
        try:
            return reframe(msg)
        except Exception as error:  # noqa: B902 - counted, then handled by the stream
            health.drop(topic, str(error))
            raise
    return counted
