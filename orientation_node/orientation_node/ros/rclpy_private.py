"""
The only place that uses private API of rclpy and of its generated message classes.

Each use below says why it is needed. They were written against rclpy 7.1.6 (Jazzy) and
the rosidl_generator_py code of its messages; ``test/test_rclpy_private.py`` is their
canary: one test per use checks that what the use relies on is there and behaves as it
is used here, so an rclpy that changes one fails there, by name, before the node
misbehaves.

- **Point slots** (``_x``, ``_y``, ``_z``, ``_check_fields`` of geometry_msgs/Point):
  ``~/rotate_points`` reads and fills up to ``max_request_elements`` points; the
  generated properties check each value and cost several times as much
  (docs/design/where-the-time-goes.md).
- **Subscription.handle.take_message**: an input topic or a sensor stream that fell
  behind takes the messages already queued behind the one in its callback there,
  instead of one pass of the executor per message.
- **ParameterService's set callbacks and _get_node**: ``set_parameters`` tries a request
  as a whole first, and both set services answer every request instead of letting an
  error end the node (:class:`ParameterServiceHooks`).

One reliance lives in the node itself, as an override has to: ``OrientationNode``'s
``create_publisher`` gives no default QoS event handlers, also to rclpy's own
/parameter_events publisher, because ``Node.__init__`` makes that one through
``self.create_publisher`` (its canary is here too).
"""

from geometry_msgs.msg import Point
from rclpy.parameter_service import ParameterService

__all__ = ['points_from_msgs', 'points_columns', 'fill_points', 'points_to_msgs',
           'take_queued', 'ParameterServiceHooks']


def points_from_msgs(msgs):
    """Return a list of ``(x, y, z)`` tuples of geometry_msgs/Point messages."""
    return [(p._x, p._y, p._z) for p in msgs]


def points_columns(msgs):
    """Return ``(xs, ys, zs)``: three lists of the coordinates of geometry_msgs/Point messages."""
    return [p._x for p in msgs], [p._y for p in msgs], [p._z for p in msgs]


def fill_points(msgs, xs, ys, zs):
    """Set the coordinates of geometry_msgs/Point messages in place from three float lists."""
    for p, x, y, z in zip(msgs, xs, ys, zs):
        p._x = x
        p._y = y
        p._z = z
    return msgs


def points_to_msgs(points):
    """
    Return a list of geometry_msgs/Point messages from ``(x, y, z)`` float tuples.

    Each Point is made without its keyword constructor: the instance's slots are
    filled directly with the floats, as the generated ``__init__`` would with
    field checks off (the rosidl default).
    """
    new = Point.__new__
    out = []
    append = out.append
    for x, y, z in points:
        p = new(Point)
        p._check_fields = False
        p._x = x
        p._y = y
        p._z = z
        append(p)
    return out


def take_queued(subscription):
    """Return the next message already queued on ``subscription``, or None."""
    with subscription.handle:
        taken = subscription.handle.take_message(subscription.msg_type, False)
    return None if taken is None else taken[0]


class ParameterServiceHooks(ParameterService):
    """
    rclpy's parameter services, with their two set callbacks routed to overridable methods.

    A subclass defines ``set_parameters`` and ``set_parameters_atomically`` (each
    ``(request, response) -> response``) and may call :meth:`rclpy_set_parameters`
    and :meth:`rclpy_set_parameters_atomically`, rclpy's own handling; :meth:`node` is
    the node served.
    """

    def _set_parameters_callback(self, request, response):
        return self.set_parameters(request, response)

    def _set_parameters_atomically_callback(self, request, response):
        return self.set_parameters_atomically(request, response)

    def rclpy_set_parameters(self, request, response):
        """Answer a ``set_parameters`` request as rclpy does."""
        return super()._set_parameters_callback(request, response)

    def rclpy_set_parameters_atomically(self, request, response):
        """Answer a ``set_parameters_atomically`` request as rclpy does."""
        return super()._set_parameters_atomically_callback(request, response)

    def node(self):
        """Return the node whose parameters these services serve."""
        return self._get_node()
