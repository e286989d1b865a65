"""
How a command-line tool starts rclpy and its node: the node's security rule, one line.

orientation-echo, ``orientation-calibrate --live`` and tools/cli_examples.py start
here. Security is decided before ``rclpy.init`` as the node decides it
(:func:`orientation_node.ros.startup.decide_security`); a refusal by rcl or the
middleware, at ``rclpy.init`` or when the node is created, is one line
(:func:`orientation_node.ros.startup.tool_failure`) instead of their own lines. When
nothing answers, a tool's line says where it looked (:func:`where`).
"""

import os

import rclpy
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from orientation_node.ros import startup
from orientation_node.ros import stop


def start(prog, name):
    """
    Start rclpy and a tool's node called ``name``; None if stopped (Ctrl-C) meanwhile.

    rclpy's signal handlers are not installed: the tool's are
    (:mod:`orientation_node.ros.stop`). The caller shuts rclpy down in any case.

    :raises orientation_node.ros.startup.StartupError: why it cannot start, in one line
    """
    # rcl's and the middleware's own lines about a refused start: the one line instead
    with startup.held_stderr():
        secured = startup.decide_security(os.environ)
        try:
            rclpy.init(args=[prog], signal_handler_options=SignalHandlerOptions.NO)
        except RuntimeError as error:   # given no arguments: the environment or keystore
            raise startup.StartupError(
                startup.tool_failure(os.environ, secured, error)) from None
        if stop.requested:
            return None
        startup.check_domain(os.environ, rclpy.get_default_context().get_domain_id())
        try:
            return Node(name, enable_rosout=False, start_parameter_services=False)
        except RuntimeError as error:   # e.g. no secure participant: the middleware's refusal
            raise startup.StartupError(
                startup.tool_failure(os.environ, secured, error, created=True)) from None


def where():
    """Return the DDS domain and discovery range this process looks in, as text."""
    return (f"ROS_DOMAIN_ID={os.environ.get('ROS_DOMAIN_ID', '0 (unset)')}, "
            f"ROS_AUTOMATIC_DISCOVERY_RANGE="
            f"{os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE', 'SUBNET (unset)')}")
