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


def test_a_response_of_another_type_is_refused_before_the_c_conversion():
    # the generated conversion asserts the exact type and would abort the process
    io = unlocked.service_io(RotatePoints)

    class Derived(RotatePoints.Response):
        pass
    for wrong in (RotatePoints.Request(), ComposePoses.Response(), Derived()):
        with pytest.raises(TypeError) as info:
            io.send(None, wrong, None)
        assert str(info.value).startswith('a response must be a RotatePoints_Response, got ')


def test_rclpy_still_takes_services_through_the_method_the_batch_executor_overrides():
    """orientation_node.batch overrides Executor._take_service; rclpy must still call it."""
    import inspect
    from rclpy.executors import Executor
    from orientation_node.batch import _GroupExecutor
    assert list(inspect.signature(Executor._take_service).parameters) == ['self', 'srv']
    assert 'self._take_service' in inspect.getsource(Executor._wait_for_ready_callbacks)
    assert _GroupExecutor._take_service is not Executor._take_service


@pytest.mark.dds   # a participant of its own (no other process)
def test_the_service_handle_gives_its_rcl_pointer():
    import rclpy
    from rclpy.node import Node
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = Node('unlocked_pointer_test', context=context, start_parameter_services=False,
                    enable_rosout=False)
        srv = node.create_service(RotatePoints, 'unlocked_pointer_test', lambda q, r: r)
        with srv.handle:
            assert isinstance(srv.handle.pointer, int) and srv.handle.pointer
        node.destroy_node()
    finally:
        context.try_shutdown()
