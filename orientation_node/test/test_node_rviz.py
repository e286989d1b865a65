"""
The RViz displays follow the node's namespace (``namespace:=arm rviz:=true``).

rviz2 is not installable here. What it does with a display topic is what every rcl
client does: a relative name is expanded against the node's namespace. So a client
node created in the same namespace as the node subscribes to each display's topic
exactly as written in ``rviz/orientation_node.rviz``, with the display's QoS, and must
receive the node's latched state.
"""

import pytest
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from ros_harness import message_class, NodeProcess
from test_ecosystem import RVIZ_TOPICS, rviz_displays


@pytest.fixture
def node_in_arm(harness):
    assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
    proc = NodeProcess('-r', '__ns:=/arm')
    yield proc
    assert proc.stop() == 0, proc.output()
    harness.wait_gone()


def test_rviz_displays_receive_the_namespaced_topics(harness, node_in_arm):
    _, displays = rviz_displays()
    viewer = Node('rviz_like_viewer', namespace='arm')
    harness.executor.add_node(viewer)
    got = {}
    try:
        for cls, (_, type_name) in RVIZ_TOPICS.items():
            topic = displays[cls]['Topic']
            qos = QoSProfile(
                depth=topic['Depth'],
                reliability=ReliabilityPolicy[topic['Reliability Policy'].upper()],
                durability=DurabilityPolicy[topic['Durability Policy'].upper().replace(' ', '_')])
            sub = viewer.create_subscription(
                message_class(type_name), topic['Value'],
                lambda msg, cls=cls: got.setdefault(cls, msg), qos)
            assert sub.topic_name == '/arm/' + topic['Value']
        assert harness.spin_until(lambda: len(got) == len(RVIZ_TOPICS), 20.0), (
            f'received only {sorted(got)}:\n' + node_in_arm.output())
    finally:
        harness.executor.remove_node(viewer)
        viewer.destroy_node()
    assert got['rviz_default_plugins/Pose'].header.frame_id == 'world'
    assert got['rviz_default_plugins/MarkerArray'].markers
