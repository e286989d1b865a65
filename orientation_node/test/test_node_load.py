"""
Load over real DDS: a burst of 10 000 valid messages at 1000 msg/s, none lost.

Reliable QoS and the default depth (10) on the sending publisher and on the node. It
holds at any load: the node keeps every input (input_history keep_all) and the sender is
reliable, so a busy machine delays the burst and loses none of it (the load it ran at
is printed with the counts).
The sender and the consumer (of ``quaternion`` and ``pose``) are their own lean
processes (load_peers.py), so what is measured is the node, not this test's
client. Memory: the node's RSS before and after the burst.
"""

import os
import subprocess
import sys

import pytest
import ros_harness

# counts deliveries of a burst at 1 000/s: run with no other test beside it (alone)
pytestmark = pytest.mark.alone

TOTAL = 10_000
RATE = 1000.0
#: How long the counter waits for the whole burst at most [s]; it ends as soon as the burst
#: is through, so only a failing run waits this long (a busy machine takes longer than
#: TOTAL / RATE for the node to work through what it queued).
LONGEST_SEC = 90.0
PEERS = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'load_peers.py')


def test_burst_of_10000_at_1000_per_second_none_lost_memory_flat(node, harness):
    seconds = LONGEST_SEC * ros_harness.PATIENCE
    counter = subprocess.Popen([sys.executable, PEERS, 'count', str(seconds), str(TOTAL),
                                repr(TOTAL * 1e-4)],
                               stdout=subprocess.PIPE, text=True)
    try:
        assert counter.stdout.readline().strip() == 'ready'
        rss_before = node.rss_kib()
        sender = subprocess.run([sys.executable, PEERS, 'send', str(TOTAL), str(RATE)],
                                capture_output=True, text=True, timeout=60)
        assert sender.returncode == 0, sender.stderr
        elapsed = float(sender.stdout.strip())
        rss_after = node.rss_kib()
        received, angle = counter.stdout.readline().split()
        counter.wait(30)
    finally:
        if counter.poll() is None:
            counter.kill()
    received = int(received)
    processed = round(float(angle) / 1e-4)
    print(f'\nburst: {TOTAL} sent in {elapsed:.2f} s ({TOTAL / elapsed:.0f} msg/s), '
          f'{processed} composed into the pose, {received} received on quaternion, '
          f'node RSS {rss_before} -> {rss_after} KiB, load average '
          f'{os.getloadavg()[0]:.2f}')
    # the sender's pace is the machine's, not the node's: printed above, not asserted
    # (timing lives in `make bench`)
    assert received == TOTAL
    assert abs(float(angle) - TOTAL * 1e-4) < 1e-9        # every input, in the pose
    # generous on purpose: a leak of even 10 kB per message would be 100 MiB here, while
    # allocator and DDS history noise on a loaded machine stays far below that
    assert abs(rss_after - rss_before) < 100 * 1024, (rss_before, rss_after)
    assert node.alive()
