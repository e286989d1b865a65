"""
orientation-calibrate --live over real DDS, and its mount put into the real node's stream.

The test publishes synthetic Imu messages (tools/synthetic_imu_bag.py's samples, with
their sensor stamps) faster than real time; the installed script records them with
``--messages`` and must give the mount they were made from, within what it states. Then
the node is started with the stream block the script printed: an Imu at rest published
to it comes out level (gravity along +z of base_link), and the push of driving forward
comes out along +x within the yaw stated: the block works. And docs/calibration.md's
check, as written: the node started with the page's block, the demo's data published
into it by ``tools/synthetic_imu_bag.py --publish``, and ``orientation-calibrate --live``
of its output, which must be the identity mount.
"""

import importlib.util
import json
import math
import os
from pathlib import Path
import signal
import subprocess
import time
import warnings

from geometry_msgs.msg import Quaternion, Vector3
import pytest
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Imu

from orientation_node import rotation as rot
import pages
import ros_harness
from ros_harness import node_with_params

REPO = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location('synthetic_imu_bag',
                                               REPO / 'tools' / 'synthetic_imu_bag.py')
syn = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(syn)

RPY = (12.5, -7.0, 135.0)
RELIABLE = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST,
                      reliability=ReliabilityPolicy.RELIABLE)


def _imu(t, w, a, frame='imu_link'):
    msg = Imu()
    ns = int(round((1_700_000_000.0 + t) * 1e9))
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(ns, 1_000_000_000)
    msg.header.frame_id = frame
    msg.orientation = Quaternion(x=0.0, y=0.0, z=0.0, w=0.0)
    msg.orientation_covariance[0] = -1.0
    msg.angular_velocity = Vector3(x=w[0], y=w[1], z=w[2])
    msg.linear_acceleration = Vector3(x=a[0], y=a[1], z=a[2])
    return msg


def _mount():
    return rot.euler_to_quaternion([math.radians(a) for a in RPY], 'xyz')


@pytest.fixture(scope='module')
def live_result(harness):
    """Publish the synthetic run; return the script's exit code, JSON and text output."""
    topic = f'/calibrate_test_{time.monotonic_ns()}/imu'
    pub = harness.node.create_publisher(Imu, topic, RELIABLE)
    data = syn.samples(_mount(), seed=31)
    patience = ros_harness.PATIENCE
    proc = subprocess.Popen(['orientation-calibrate', '--live', topic, '--messages',
                             str(len(data)), '--duration', str(120 * patience), '--wait',
                             str(30 * patience), '--json'], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        matched = harness.spin_until(lambda: pub.get_subscription_count() > 0, 30.0)
        assert matched, 'orientation-calibrate never subscribed'
        time.sleep(0.5)   # its recording starts once it has seen the publisher
        for index, (t, w, a) in enumerate(data):
            pub.publish(_imu(t, w, a))
            if index % 50 == 49:
                time.sleep(0.05)   # a burst no deeper than the subscription keeps
        out, err = proc.communicate(timeout=180 * ros_harness.PATIENCE)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
        harness.node.destroy_publisher(pub)
    return proc.returncode, out, err, topic


def test_live_recording_gives_the_mount(live_result):
    code, out, err, topic = live_result
    assert code == 0, err
    assert err.startswith(f'orientation-calibrate: recording {topic} for ')
    result = json.loads(out)
    assert result['count'] == 1800 and result['topic'] == topic
    # the sensor's stamps (the clock a bag of them would be timed by)
    assert result['clock'] == 'header.stamp' and result['duration_s'] == pytest.approx(17.99)
    x, y, z, w = result['quaternion_xyzw']
    error = rot.quaternion_to_rotation_vector(rot.multiply((w, x, y, z),
                                                           rot.inverse(_mount())))
    stated = [math.radians(v) for v in result['uncertainty_deg']]
    assert all(abs(e) <= s for e, s in zip(error, stated)), (error, stated)


def test_ctrl_c_ends_the_recording_and_the_estimate_uses_what_came(harness):
    topic = f'/calibrate_test_{time.monotonic_ns()}/imu'
    pub = harness.node.create_publisher(Imu, topic, RELIABLE)
    data = syn.samples(_mount(), seed=33)
    proc = subprocess.Popen(['orientation-calibrate', '--live', topic, '--duration', '0',
                             '--wait', str(30 * ros_harness.PATIENCE), '--json'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert harness.spin_until(lambda: pub.get_subscription_count() > 0, 30.0)
        time.sleep(0.5)
        for index, (t, w, a) in enumerate(data):
            pub.publish(_imu(t, w, a))
            if index % 50 == 49:
                time.sleep(0.05)
        time.sleep(2.0 * ros_harness.PATIENCE)   # the last ones on their way
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60 * ros_harness.PATIENCE)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
        harness.node.destroy_publisher(pub)
    assert proc.returncode == 0, err
    assert 'Traceback' not in err
    assert err.startswith(f'orientation-calibrate: recording {topic} until Ctrl-C: '), err
    result = json.loads(out)
    assert result['count'] > 1000 and result['yaw_observable']


def test_a_topic_of_another_type_is_refused(harness):
    topic = f'/calibrate_test_{time.monotonic_ns()}/not_imu'
    pub = harness.node.create_publisher(Vector3, topic, RELIABLE)
    try:
        out = subprocess.run(['orientation-calibrate', '--live', topic, '--wait',
                              str(30 * ros_harness.PATIENCE)], capture_output=True, text=True,
                             timeout=120 * ros_harness.PATIENCE)
    finally:
        harness.node.destroy_publisher(pub)
    assert out.returncode == 1
    assert out.stderr == (f"orientation-calibrate: error: topic '{topic}' is "
                          'geometry_msgs/msg/Vector3, not sensor_msgs/msg/Imu\n')


def test_no_publisher_is_refused_after_the_wait():
    out = subprocess.run(['orientation-calibrate', '--live', '/nobody/publishes/this',
                          '--wait', '0.5'], capture_output=True, text=True, timeout=60)
    assert out.returncode == 1
    # where it looked, as tools/cli_examples.py says it (ros/tool_node.where)
    assert out.stderr == ('orientation-calibrate: error: no publisher of topic '
                          '/nobody/publishes/this found within 0.5 s on '
                          f'ROS_DOMAIN_ID={os.environ["ROS_DOMAIN_ID"]}, '
                          'ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: does it run with the same '
                          'ROS_DOMAIN_ID? discovery can take longer, try a longer --wait\n')


def test_the_printed_stream_block_makes_the_real_node_level(harness, tmp_path):
    bag = tmp_path / 'bag'
    data = syn.samples(_mount(), seed=32)
    syn.write_bag(bag, data)
    text = subprocess.run(['orientation-calibrate', '--bag', str(bag), '--stream', 'imu0',
                           '--output', 'calibrated/imu'], capture_output=True, text=True,
                          timeout=120, check=True).stdout
    block = text[text.index('/**:'):text.index('URDF:')]
    # a relative input topic, so that the test's publisher finds it in the node's namespace
    block = block.replace('input: /imu/data_raw', 'input: raw/imu')
    stated = text.split('(roll, pitch, yaw when near level): ')[1].split('\n')[0]
    yaw_stated = float(stated.split(', ')[2].lstrip('±'))
    # the push of the data (0.5 m/s² along the robot's x) as the IMU measures it, without
    # its noise: the heading that comes out is the mount's yaw error alone
    forward = rot.rotate(rot.conjugate(_mount()), (0.5, 0.0, 0.0))
    received = []
    sub = harness.node.create_subscription(Imu, '/calibrated/imu', received.append, RELIABLE)
    pub = harness.node.create_publisher(Imu, '/raw/imu', RELIABLE)
    try:
        with node_with_params(harness, block) as proc:
            t, w, a = data[100]
            msg = harness.publish_until(pub, _imu(t, w, a), received, timeout=30.0)
            assert msg is not None, 'no re-framed Imu came:\n' + proc.output()
            pushed = harness.publish_until(pub, _imu(10.5, (0.0, 0.0, 0.0), forward), received,
                                           timeout=30.0)
            assert pushed is not None, 'no re-framed push came:\n' + proc.output()
    finally:
        harness.node.destroy_subscription(sub)
        harness.node.destroy_publisher(pub)
    g = msg.linear_acceleration
    tilt = math.degrees(math.atan2(math.hypot(g.x, g.y), g.z))
    # one sample's noise (0.014 m/s² is 0.08°) on top of the stated tilt
    assert tilt < 0.6, (g, tilt)
    assert msg.header.frame_id == 'base_link'
    f = pushed.linear_acceleration
    assert f.x > 0.4, f   # forward, not backward
    heading = math.degrees(math.atan2(f.y, f.x))
    assert abs(heading) <= yaw_stated, (f, heading, yaw_stated)


def _check_commands():
    """Return the page's check: the stream block, the three commands and what they print."""
    text = pages.text('docs/calibration.md')
    shown = text[text.index('$ orientation-calibrate --bag demo_bag\n'):]
    block = shown[shown.index('/**:'):shown.index('URDF:')]
    blocks = pages.code_blocks(pages.section(text, '## From the output to a working stream'))

    def find(start):
        return next(b for b in blocks if start in b)
    return (block, find('--params-file imu_mount.yaml'), find('orientation-calibrate --live'),
            find('synthetic_imu_bag.py --publish'), find('\npublished '),
            find('\nread: /imu/data in a live recording'))


def test_the_page_check_of_the_node_output_gives_the_identity(harness, tmp_path):
    block, start_node, record, play, played, recorded = _check_commands()
    # the repository root as the page has it, with the page's imu_mount.yaml in it
    for name in ('env.sh', '.venv', 'install', 'tools'):
        (tmp_path / name).symlink_to(REPO / name)
    (tmp_path / 'imu_mount.yaml').write_text(block)
    assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
    patience = ros_harness.PATIENCE
    with open(tmp_path / 'node.log', 'w') as log:
        node = subprocess.Popen(['bash', '-c', start_node], cwd=tmp_path, stdout=log,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=True)
    recorder = None
    try:
        assert harness.wait_for_graph(30.0), (tmp_path / 'node.log').read_text()
        recorder = subprocess.Popen(['bash', '-c', record], cwd=tmp_path, text=True,
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        began = recorder.stderr.readline()
        assert began.startswith('orientation-calibrate: recording /imu/data '), began
        player = subprocess.run(['bash', '-c', play], cwd=tmp_path, capture_output=True,
                                text=True, timeout=120 * patience)
        assert (player.returncode, player.stderr) == (0, ''), player.stderr
        assert player.stdout == played
        out, err = recorder.communicate(timeout=120 * patience)
    finally:
        if recorder is not None and recorder.poll() is None:
            recorder.kill()
            recorder.wait(5)
        os.killpg(node.pid, signal.SIGINT)
        code = node.wait(30 * patience)
        harness.wait_gone()
    assert code == 0, (tmp_path / 'node.log').read_text()
    assert (recorder.returncode, err) == (0, ''), err
    lines = [began.rstrip('\n')] + out.splitlines()
    shown = recorded.splitlines()
    # 'read: /imu/data in a live recording: 1800 messages, 100.0 Hz, ...'
    came = int(lines[1].split(': ')[2].split(' messages')[0])
    assert 0 < came <= 1800, lines[1]
    if came == 1800:   # the usual case (5 of 5 runs at load 4 to 9): the page, literally
        assert lines[:len(shown)] == shown
    else:
        # a busy machine lost some on the way (the node's output keeps the last 10 for a
        # reader that falls behind), as the page says: the mount is still the identity
        # within what it states (below), but the lines are not the page's; said, not quiet
        warnings.warn(f"the page check of calibration.md: {came} of 1800 messages came, so "
                      "its output was not compared with the page's, only the identity within "
                      'the stated uncertainty')
    euler = next(x for x in lines if x.startswith('  euler xyz'))
    angles = [float(v) for v in euler.split(': ')[1].split()]
    stated = next(x for x in lines if x.startswith('  uncertainty'))
    bounds = [float(v.lstrip('±')) for v in stated.split('): ')[1].split(', ')]
    assert all(abs(a) <= b for a, b in zip(angles, bounds)), (angles, bounds)
    assert 'mount of imu_data in base_link (v_base_link = R v_imu_data):' in lines


def _publisher(*args):
    import sys
    return [sys.executable, str(REPO / 'tools' / 'synthetic_imu_bag.py'), '--publish', *args]


def test_the_publisher_without_a_subscriber_says_where_it_looked():
    out = subprocess.run(_publisher('--topic', '/nobody/subscribes/this', '--wait', '0.5'),
                         capture_output=True, text=True, timeout=60)
    assert (out.returncode, out.stdout) == (1, '')
    assert out.stderr == ('synthetic_imu_bag.py: error: nothing subscribed to '
                          '/nobody/subscribes/this within 0.5 s on '
                          f'ROS_DOMAIN_ID={os.environ["ROS_DOMAIN_ID"]}, '
                          'ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: start the node first, with '
                          'the same ROS_DOMAIN_ID\n')


def test_ctrl_c_ends_the_publisher_quietly(harness):
    proc = subprocess.Popen(_publisher('--topic', '/nobody/subscribes/this', '--wait', '600'),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # once its node is on the graph, it is waiting for a subscriber
        name = f'_synthetic_imu_{proc.pid}'
        assert harness.spin_until(lambda: name in [
            n for n, _ in harness.node.get_node_names_and_namespaces()], 60.0)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(5)
    assert (proc.returncode, out, err) == (130, '', '')
