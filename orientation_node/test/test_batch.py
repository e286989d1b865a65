"""
orientation_node.batch without DDS: the numpy batch rotation and the worker's group.

The batch rotation must give exactly what the library's rotate_many gives (the same
floats), change the request's own messages only when every point is fine, and keep
rotate_many's errors; the worker's callback group lets only its own thread execute.
"""

import random
import threading

from geometry_msgs.msg import Point
import pytest

from orientation_node import batch
from orientation_node import rotation as rot

Q = rot.normalize((0.9, 0.1, -0.2, 0.3))


def points(count, seed=7):
    rng = random.Random(seed)
    return [(rng.uniform(-1e3, 1e3), rng.uniform(-1.0, 1.0), rng.uniform(-1e6, 1e6))
            for _ in range(count)]


def msgs(values):
    return [Point(x=x, y=y, z=z) for x, y, z in values]


@pytest.mark.parametrize('chunk', [batch.CHUNK, 3, 1])
def test_rotates_in_place_exactly_as_rotate_many(chunk, monkeypatch):
    monkeypatch.setattr(batch, 'CHUNK', chunk)
    values = points(10)
    given = msgs(values)
    out = batch.rotate_in_place(Q, given)
    assert out is given                              # the request's own messages
    assert [(p.x, p.y, p.z) for p in out] == rot.rotate_many(Q, values)


def test_many_points_exactly_as_rotate_many():
    values = points(batch.CHUNK + 17)
    out = batch.rotate_in_place(Q, msgs(values))
    assert [(p.x, p.y, p.z) for p in out] == rot.rotate_many(Q, values)


def test_no_points():
    assert batch.rotate_in_place(Q, []) == []


@pytest.mark.parametrize('chunk', [batch.CHUNK, 2])
def test_an_overflowing_point_comes_out_as_rotate_many_rescales_it(chunk, monkeypatch):
    monkeypatch.setattr(batch, 'CHUNK', chunk)
    values = points(5) + [(1e308, 1e308, 1e308)]
    out = batch.rotate_in_place(Q, msgs(values))
    assert [(p.x, p.y, p.z) for p in out] == rot.rotate_many(Q, values)
    assert all(c == c and abs(c) < float('inf') for p in out for c in (p.x, p.y, p.z))


@pytest.mark.parametrize('chunk', [batch.CHUNK, 2])
def test_a_bad_point_is_named_and_nothing_is_changed(chunk, monkeypatch):
    monkeypatch.setattr(batch, 'CHUNK', chunk)
    values = points(5)
    values[3] = (1.0, float('nan'), 2.0)
    given = msgs(values)
    with pytest.raises(rot.RotationError, match=r'points\[3\]'):
        batch.rotate_in_place(Q, given)
    assert [p.x for p in given[:3]] == [v[0] for v in values[:3]]


def test_only_the_worker_thread_executes_the_worker_group():
    group = batch.WorkerGroup()
    seen = []

    def as_worker():
        group.thread_id = threading.get_ident()
        seen.append((group.can_execute(None), group.beginning_execution(None)))
    thread = threading.Thread(target=as_worker)
    thread.start()
    thread.join()
    assert seen == [(True, True)]
    assert not group.can_execute(None) and not group.beginning_execution(None)
