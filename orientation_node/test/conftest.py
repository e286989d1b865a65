"""
Test set-up shared by every test module.

ROS isolation: before anything creates a ROS context, this claims a DDS domain id
no other test run on the machine holds, through ROS 2's own domain_coordinator
(it holds a local port per claimed id for the life of this process), and limits
discovery to this host, so two ``make test`` runs at once neither hear nor disturb
each other or a node started by hand (which uses domain 0 by default).
"""

import os
import random

import domain_coordinator

# Held until this process exits; start from a random id so parallel runs rarely collide.
_DOMAIN = domain_coordinator.domain_id(selector=lambda: random.SystemRandom().randint(1, 100))
os.environ['ROS_DOMAIN_ID'] = str(_DOMAIN.__enter__())
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')


# --------------------------------------------------------------------------- fixtures
# Imported lazily so that the math tests never load ROS.

from hypothesis import HealthCheck, settings  # noqa: E402
import pytest  # noqa: E402

# Property tests repeat exactly: derandomized, so a failure reproduces on every run.
settings.register_profile('orientation', derandomize=True, max_examples=300, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile('orientation')


def pytest_collection_modifyitems(config, items):
    """Mark every test of a test_node_* module as dds (the ones make test-fast skips)."""
    for item in items:
        if item.path.name.startswith('test_node_'):
            item.add_marker(pytest.mark.dds)


@pytest.fixture(scope='session')
def ros_context():
    """Initialize rclpy once for the test process."""
    import rclpy
    rclpy.init()
    yield
    rclpy.try_shutdown()


@pytest.fixture(scope='module')
def harness(ros_context):
    """Return an rclpy helper node in the test process (one per test module)."""
    from ros_harness import calibrate, Harness
    h = Harness(f'orientation_test_{os.getpid()}')
    calibrate(h)
    yield h
    h.close()


@pytest.fixture(scope='module')
def node(harness):
    """Start the real node once per module (as `make run` does) and stop it after."""
    from ros_harness import NodeProcess
    assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
    proc = NodeProcess()
    assert harness.wait_for_graph(30.0), 'node did not come up:\n' + proc.output()
    yield proc
    code = proc.stop()
    assert code == 0, proc.output()
    harness.wait_gone()


def pytest_terminal_summary(terminalreporter):
    """Say how busy the machine was at the start of the run and how waits were scaled."""
    import sys
    harness = sys.modules.get('ros_harness')
    if harness is not None and harness.CALIBRATION is not None:
        median, load = harness.CALIBRATION
        terminalreporter.write_line(
            f'node tests: a service round trip took {median * 1e3:.2f} ms at the start '
            f'(load average {load:.2f}); their waits were scaled by {harness.PATIENCE:.2f}')
