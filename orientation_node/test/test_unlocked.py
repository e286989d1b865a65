"""
orientation_node.unlocked without DDS: it can be set up here, and release frees in slices.

Take and send themselves are what every ``~/rotate_points``, ``~/compose_poses`` and
``~/interpolate`` test of test_node_services.py and test_node_reliability.py goes through.
"""

from geometry_msgs.msg import Point, Pose, Quaternion
from orientation_interfaces.srv import ComposePoses, Interpolate, RotatePoints
import pytest

from orientation_node import unlocked


@pytest.mark.parametrize('srv_type', [RotatePoints, ComposePoses, Interpolate])
def test_the_batch_services_are_served_unlocked_not_by_the_fallback(srv_type):
    io = unlocked.service_io(srv_type)
    assert isinstance(io, unlocked.ServiceIO)
    message = io.request.new()   # the capsules are the type's own: create and destroy work
    io.request.destroy(message)


def test_release_empties_a_long_list_shared_by_request_and_response():
    request = RotatePoints.Request(rotation=Quaternion(w=1.0),
                                   points=[Point(x=float(i)) for i in range(40000)])
    response = RotatePoints.Response(points=request.points, success=True, message='kept')
    unlocked.release(request, response)
    assert len(request.points) <= unlocked.RELEASE_CHUNK
    assert [p.x for p in request.points] == [float(i) for i in range(len(request.points))]
    assert response.points is request.points
    assert response.success and response.message == 'kept'
    assert request.rotation.w == 1.0


def test_release_leaves_short_lists_and_other_fields():
    poses = [Pose() for _ in range(10)]
    request = ComposePoses.Request(poses=poses, frame='fixed')
    unlocked.release(request)
    assert request.poses == poses and request.frame == 'fixed'
    req = Interpolate.Request(fractions=[0.0, 0.5, 1.0])
    unlocked.release(req)
    assert list(req.fractions) == [0.0, 0.5, 1.0]
