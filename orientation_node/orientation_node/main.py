"""
Console entry point of the node: quiet signals while its modules load, then run it.

Importing rclpy and the message packages takes a few hundred milliseconds; a
Ctrl-C or SIGTERM in that window would otherwise print a KeyboardInterrupt
traceback or end the process with -15. Until :func:`orientation_node.node.main`
hands signals to rclpy, either one ends the process quietly with exit code 0.
"""

import signal
import sys


def _quit(signum, frame):
    raise SystemExit(0)


def main(args=None):
    """Install the quiet handlers, import the node, run it; return its exit code."""
    signal.signal(signal.SIGINT, _quit)
    signal.signal(signal.SIGTERM, _quit)
    from orientation_node.node import main as node_main
    return node_main(args)


if __name__ == '__main__':
    sys.exit(main())
