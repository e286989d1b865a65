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


def _shares_node(item):
    """Return True if ``item`` belongs to a module marked shared_node."""
    return item is not None and item.get_closest_marker('shared_node') is not None


def _uses_module_fixture(item):
    """
    Return True if ``item`` uses a module-scoped fixture other than harness.

    (harness is an rclpy node in the test process, cheap to make again on another worker.)
    A test whose fixtures cannot be read is counted as using one: it stays with its module.
    """
    info = getattr(item, '_fixtureinfo', None)
    if info is None:
        return True
    return any(defs[-1].scope == 'module' and name != 'harness'
               for name, defs in info.name2fixturedefs.items() if defs)


@pytest.hookimpl(tryfirst=True)   # before pytest-xdist's, which reads the groups given here
def pytest_collection_modifyitems(config, items):
    """
    Mark every test of a test_node_* module as dds (the ones make test-fast skips).

    And run the modules marked shared_node one after the other, where the first of them
    came (after pytest-randomly's shuffle, which this keeps within and between them), so
    that one node serves them all. They pass in any order: a shared_node module that
    follows another module starts the shared node anew (:func:`node`).
    """
    for item in items:
        if item.path.name.startswith('test_node_'):
            item.add_marker(pytest.mark.dds)
        # with `-n N --dist loadgroup` (tools/run_tests.sh) the shared_node modules run on
        # one worker, and so do the tests of a module that share a module-scoped fixture
        # (a node, a build, a page's outputs: made once); the rest go to any worker one by one
        if _shares_node(item):
            item.add_marker(pytest.mark.xdist_group('shared_node'))
        elif _uses_module_fixture(item):
            item.add_marker(pytest.mark.xdist_group(item.path.stem))
    first = next((k for k, item in enumerate(items) if _shares_node(item)), None)
    if first is not None:
        rest = [item for item in items if not _shares_node(item)]
        items[:] = rest[:first] + [item for item in items if _shares_node(item)] + rest[first:]


#: The test pytest runs after the one being torn down (pytest_runtest_teardown), or None.
_NEXT_ITEM = [None]
#: The node the shared_node modules share while it runs (at most one NodeProcess).
_SHARED_NODE = []


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_teardown(item, nextitem):
    """Note the next test before fixtures are torn down: node() stops a shared node by it."""
    _NEXT_ITEM[0] = nextitem


def pytest_sessionfinish(session):
    """Stop a shared node left running by an interrupted run."""
    while _SHARED_NODE:
        _SHARED_NODE.pop().stop()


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
def node(request, harness):
    """
    Start the real node once per module (as `make run` does) and stop it after.

    A module marked shared_node (``pytestmark = pytest.mark.shared_node``) promises to
    only read from the node: services that keep no state, published topics, the graph. It
    gets the node the shared_node module before it left running, after a check that this
    is still the same process, alive and on the graph; at its end its parameters must be
    what they were at its start. The shared node is stopped (exit code 0 asserted) once
    the next test is not of a shared_node module, before that test sets anything up.
    """
    from ros_harness import NodeProcess
    shared = _shares_node(request.node)
    if shared and _SHARED_NODE:
        proc = _SHARED_NODE[0]
        assert proc.alive(), 'the shared node ended:\n' + proc.output()
        assert harness.wait_for_graph(30.0), 'the shared node left the graph:\n' + proc.output()
    else:
        assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
        proc = NodeProcess()
        if not harness.wait_for_graph(30.0):
            proc.stop()     # not left on the graph for the modules after this one
            pytest.fail('node did not come up:\n' + proc.output())
        if shared:
            _SHARED_NODE.append(proc)
    before = harness.parameter_values() if shared else None
    yield proc
    if shared:
        try:
            assert proc.alive(), 'the shared node ended:\n' + proc.output()
            assert harness.parameter_values() == before, 'a shared_node module changed parameters'
        except AssertionError:
            _SHARED_NODE.remove(proc)   # the next shared_node module starts a fresh one
            proc.stop()
            raise
        if _shares_node(_NEXT_ITEM[0]):
            return
        _SHARED_NODE.remove(proc)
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
