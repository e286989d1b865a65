"""The stream parameter layout: names, each block's checks and refusal texts, no DDS."""

import math

import pytest

from orientation_node import rotation as rot
from orientation_node.rules import stream_config as config

from helpers import same_rotation  # noqa: I100
import pages

S = math.sqrt(0.5)


def values(**changes):
    v = {s.name: s.default for s in config.STREAM_PARAMETERS}
    v.update(type='imu', input='imu/data_raw', output='imu/data', frame_id='base_link')
    v.update({k.replace('__', '.'): value for k, value in changes.items()})
    return v


def test_names_are_checked():
    assert config.check_names(['imu0', 'cloud_front']) == ['imu0', 'cloud_front']
    assert config.check_names([]) == []
    for bad, text in [(['imu0', 'imu0'], "'imu0' is given twice"),
                      ([''], r"streams entry '' is not a name \(a letter"),
                      (['imu0', ''], "entry '' is not a name"),
                      (['0imu'], "'0imu' is not a name"), (['a.b'], "'a.b' is not a name"),
                      (['frame_id'], "'frame_id' is the name of a node parameter"),
                      (['initial_pose'], 'node parameter'), (['streams'], 'node parameter')]:
        with pytest.raises(ValueError, match=text):
            config.check_names(bad)


def test_two_streams_with_one_output_topic_are_refused_naming_both():
    config.check_outputs([('imu0', 'imu/data', '/imu/data'), ('mag0', 'mag', '/mag')])
    config.check_outputs([])
    with pytest.raises(ValueError) as info:
        config.check_outputs([('imu0', 'imu/data', '/imu/data'), ('mag0', 'mag', '/mag'),
                              ('imu1', '/imu/data', '/imu/data')])
    assert str(info.value) == ("imu1.output '/imu/data' and imu0.output 'imu/data' are the "
                               'same topic, /imu/data: each stream needs an output of its own')


def test_a_stream_on_one_of_the_nodes_own_topics_is_refused_naming_both():
    own = {'/quaternion': 'geometry_msgs/msg/Quaternion', '/axis_angle': 'std_msgs/msg/X'}
    config.check_own_topics('imu0', [('input', 'a', '/a'), ('output', 'b', '/b')], own)
    config.check_own_topics('imu0', [('output', 'quaternion', '/quaternion')], {})
    with pytest.raises(ValueError) as info:
        config.check_own_topics('imu0', [('input', 'a', '/a'),
                                         ('output', 'quaternion', '/quaternion')], own)
    assert str(info.value) == ("imu0.output 'quaternion' is the node's own topic /quaternion "
                               '(geometry_msgs/msg/Quaternion): a stream needs topics of its own')
    with pytest.raises(ValueError) as info:
        config.check_own_topics('mag0', [('input', '/axis_angle', '/axis_angle'),
                                         ('output', 'quaternion', '/quaternion')], own)
    assert str(info.value).startswith("mag0.input '/axis_angle' is the node's own topic "
                                      '/axis_angle (std_msgs/msg/X)')


@pytest.mark.parametrize('representation,rotation,sequence', [
    ('quaternion', [0.0, 0.0, S, S], 'xyz'),
    ('quaternion', [0.0, 0.0, 2.0, 2.0], 'xyz'),            # normalized, as initial_pose
    ('euler_parameters', [S, 0.0, 0.0, S], 'xyz'),
    ('axis_angle', [0.0, 0.0, 3.0, math.pi / 2], 'xyz'),
    ('rotation_vector', [0.0, 0.0, math.pi / 2], 'xyz'),
    ('rotation_matrix', [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], 'xyz'),
    ('euler_angles', [0.0, 0.0, math.pi / 2], 'xyz'),
    ('euler_angles', [math.pi / 2, 0.0, 0.0], 'ZYX'),       # intrinsic: yaw first
])
def test_every_representation_gives_the_same_yaw_90_mount(representation, rotation, sequence):
    stream = config.parse_stream('imu0', values(mount__representation=representation,
                                                mount__rotation=rotation,
                                                mount__euler_sequence=sequence))
    assert same_rotation(stream.mount.body, (S, 0.0, 0.0, S))
    assert stream.mount.world == rot.IDENTITY and stream.sensor_frame == ''


def test_presets_and_sensor_frames():
    stream = config.parse_stream('mag0', values(type='magnetic_field', preset='ned_to_enu'))
    assert stream.mount.body == (0.0, 1.0, 0.0, 0.0)
    assert same_rotation(stream.mount.world, (0.0, S, S, 0.0))
    stream = config.parse_stream('imu0', values(mount__sensor_frame='imu_link'))
    assert stream.mount is None and stream.sensor_frame == 'imu_link'
    stream = config.parse_stream('c', values(type='point_cloud2',
                                             mount__translation=[0.0, 0.0, 1.5]))
    assert stream.mount.translation == (0.0, 0.0, 1.5)


@pytest.mark.parametrize('changes,text', [
    ({'type': 'Imu'}, "imu0.type 'Imu' is not one of 'imu', 'magnetic_field', 'point_cloud2'"),
    ({'input': ''}, 'imu0.input is required (not set, or empty)'),
    ({'output': ''}, 'imu0.output is required (not set, or empty)'),
    ({'type': ''}, "imu0.type is required (not set, or empty); imu0.type is one of 'imu', "
     "'magnetic_field', 'point_cloud2'"),
    ({'type': '', 'input': '', 'output': '', 'frame_id': ''},
     'imu0.type, imu0.input, imu0.output and imu0.frame_id are required (not set, or empty); '
     "imu0.type is one of 'imu', 'magnetic_field', 'point_cloud2'"),
    ({'input': '', 'frame_id': ''},
     'imu0.input and imu0.frame_id are required (not set, or empty)'),
    ({'output': 'imu/data_raw'}, "imu0.output 'imu/data_raw' must differ from imu0.input"),
    ({'frame_id': ''}, 'imu0.frame_id is required (not set, or empty)'),
    # tf2 strips the '/' of a frame on /tf_static: a stream's '/imu_link' would never match
    ({'frame_id': '/base_link'}, "imu0.frame_id '/base_link' must not start with '/' (tf2 "
                                 "refuses such frame ids; write 'base_link')"),
    ({'frame_id': ' '}, "imu0.frame_id ' ' is only whitespace: give a frame name"),
    ({'frame_id': 'base_link '}, "imu0.frame_id 'base_link ' must not start or end with "
                                 "whitespace (tf2 compares frame ids exactly; write 'base_link')"),
    ({'mount__sensor_frame': '\t'}, "imu0.mount.sensor_frame '\\t' is only whitespace: give a "
                                    'frame name'),
    ({'mount__sensor_frame': '/imu_link'}, "imu0.mount.sensor_frame '/imu_link' must not start "
                                           "with '/' (tf2 refuses such frame ids; write "
                                           "'imu_link')"),
    ({'reliability': 'sometimes'}, "imu0.reliability 'sometimes' is not one of 'reliable', "
                                   "'best_effort'"),
    ({'preset': 'nwu'}, "imu0.preset 'nwu' is not one of 'ned_to_enu', 'enu_to_ned', "
                        "'frd_to_flu'"),
    ({'mount__representation': 'dcm'}, "imu0.mount.representation 'dcm' is not one of"),
    ({'mount__rotation': [0.0, 0.0, 0.0, 0.0]},
     'imu0.mount.rotation (x=0.0, y=0.0, z=0.0, w=0.0) is zero (as quaternion)'),
    ({'mount__rotation': [0.0, 0.0, 1.0]},
     'imu0.mount.rotation must have 4 numbers for quaternion (x, y, z, w (geometry_msgs '
     'order)), got 3'),
    ({'mount__representation': 'euler_parameters', 'mount__rotation': [math.nan, 0.0, 0.0, 1.0]},
     'imu0.mount.rotation (e0=nan, e1=0.0, e2=0.0, e3=1.0) is not finite (as euler_parameters)'),
    ({'mount__representation': 'axis_angle', 'mount__rotation': [0.0, 0.0, 0.0, 1.0]},
     'imu0.mount.rotation [0.0, 0.0, 0.0, 1.0] (axis_angle): axis (0.0, 0.0, 0.0) is zero'),
    ({'mount__representation': 'rotation_matrix', 'mount__rotation': [1.0] * 9},
     'imu0.mount.rotation [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0] (rotation_matrix): '
     'matrix is not orthonormal'),
    ({'mount__representation': 'euler_angles', 'mount__rotation': [0.0, 0.0, 0.0],
      'mount__euler_sequence': 'xyy'}, "imu0.mount.euler_sequence 'xyy' is not one of"),
    ({'mount__translation': [0.0, 0.0, 0.1]},
     'imu0.mount.translation [0.0, 0.0, 0.1] applies to point_cloud2 streams only (lever-arm '
     'terms of imu data are out of scope)'),
    ({'type': 'point_cloud2', 'mount__translation': [0.0, math.inf, 0.0]},
     'imu0.mount.translation (0.0, inf, 0.0) is not finite'),
    ({'preset': 'ned_to_enu', 'mount__rotation': [1.0, 0.0, 0.0, 0.0]},
     "imu0.preset 'ned_to_enu' is the mount: leave imu0.mount.rotation unset"),
    ({'mount__sensor_frame': 'imu_link', 'preset': 'frd_to_flu'},
     "imu0.mount.sensor_frame 'imu_link' reads the mount from /tf_static: leave imu0.preset "
     'unset'),
    ({'mount__sensor_frame': 'imu_link', 'mount__representation': 'rotation_vector'},
     "imu0.mount.sensor_frame 'imu_link' reads the mount from /tf_static: leave "
     'imu0.mount.representation unset'),
    ({'mount__sensor_frame': 'base_link'},
     "imu0.mount.sensor_frame 'base_link' must differ from imu0.frame_id"),
])
def test_bad_blocks_are_refused_naming_the_parameter(changes, text):
    with pytest.raises(ValueError) as info:
        config.parse_stream('imu0', values(**changes))
    assert str(info.value).startswith(text), str(info.value)


FLOATS = 'floating-point numbers (each with a decimal point, e.g. 0.0)'


@pytest.mark.parametrize('given, text', [
    ({'streams': 'imu0'}, "streams must be a list of strings (e.g. [a, b]), got 'imu0'"),
    ({'streams': ['imu0'], 'imu0.mount.rotation': [1, 0, 0, 0]},
     f'imu0.mount.rotation must be a list of {FLOATS}, got [1, 0, 0, 0]'),
    ({'streams': ['imu0'], 'imu0.mount.translation': [0, 0, 1]},
     f'imu0.mount.translation must be a list of 3 {FLOATS}, got [0, 0, 1]'),
    ({'streams': ['imu0'], 'imu0.frame_id': 5}, 'imu0.frame_id must be a string, got 5'),
    ({'streams': ['imu0'], 'imu0.reliability': True},
     'imu0.reliability must be a string, got True'),
])
def test_values_of_the_wrong_type_given_at_start_are_named(given, text):
    with pytest.raises(ValueError) as info:
        config.check_given_types(given)
    assert str(info.value) == text


def test_values_of_the_right_type_and_other_names_pass_the_type_check():
    config.check_given_types({'streams': ['imu0'], 'imu0.mount.rotation': [1.0, 0.0, 0.0],
                              'imu0.frame_id': 'base', 'imu1.frame_id': 5, 'tf_rate': 20})
    config.check_given_types({})


def test_parameter_names_follow_the_table():
    names = config.parameter_names('imu0')
    assert names[:4] == ['imu0.type', 'imu0.input', 'imu0.output', 'imu0.frame_id']
    assert 'imu0.mount.rotation' in names and len(names) == len(config.STREAM_PARAMETERS)


def test_readme_table_lists_every_stream_parameter_with_its_default():
    import re
    text = pages.everything()
    rows = re.findall(r'^\| `N\.([a-z_.]+)` \| [^|]+ \| ([^|]+) \|', text, re.M)
    assert [name for name, _ in rows] == [s.name for s in config.STREAM_PARAMETERS]
    for (name, default), spec in zip(rows, config.STREAM_PARAMETERS):
        literal = re.fullmatch(r'`(.*)`', default.strip())
        if literal:
            assert literal.group(1) == str(spec.default).replace("'", ''), name
        else:   # required strings and empty defaults
            assert spec.default == '' and default.strip() in ('(required)', 'empty'), name
        if spec.read_only:
            row = next(line for line in text.splitlines()
                       if line.startswith(f'| `N.{name}` |'))
            assert 'read-only' in row, name


@pytest.mark.parametrize('changes', [
    {},                                           # an explicit mount
    {'preset': 'ned_to_enu'},
    {'mount__sensor_frame': 'imu_link'},
])
def test_a_parsed_stream_carries_every_setting_it_was_given(changes):
    stream = config.parse_stream('mag1', values(type='magnetic_field', input='mag/raw',
                                                output='mag/enu', frame_id='odom',
                                                reliability='best_effort', **changes))
    assert (stream.name, stream.type, stream.input, stream.output, stream.frame_id,
            stream.reliability) == ('mag1', 'magnetic_field', 'mag/raw', 'mag/enu', 'odom',
                                    'best_effort')


@pytest.mark.parametrize('changes, text', [
    ({'mount__sensor_frame': 'imu_link', 'preset': 'frd_to_flu',
      'mount__rotation': [1.0, 0.0, 0.0, 0.0]},
     "imu0.mount.sensor_frame 'imu_link' reads the mount from /tf_static: leave imu0.preset, "
     'imu0.mount.rotation unset'),
    ({'preset': 'ned_to_enu', 'mount__rotation': [1.0, 0.0, 0.0, 0.0],
      'mount__representation': 'euler_parameters'},
     "imu0.preset 'ned_to_enu' is the mount: leave imu0.mount.representation, "
     'imu0.mount.rotation unset'),
    ({'frame_id': '', 'output': ''},
     'imu0.output and imu0.frame_id are required (not set, or empty)'),
])
def test_refusals_listing_several_parameters_in_full(changes, text):
    with pytest.raises(ValueError) as info:
        config.parse_stream('imu0', values(**changes))
    assert str(info.value) == text


def test_a_bad_stream_name_is_refused_in_full():
    with pytest.raises(ValueError) as info:
        config.check_names(['0imu'])
    assert str(info.value) == (
        "streams entry '0imu' is not a name (a letter, then letters, digits or _)")


def test_a_default_mount_given_as_a_tuple_is_not_an_explicit_mount():
    # parameter arrays need not come as lists: equal to the default is unset
    stream = config.parse_stream('imu0', values(preset='ned_to_enu',
                                                mount__rotation=(0.0, 0.0, 0.0, 1.0)))
    assert stream.mount.body == (0.0, 1.0, 0.0, 0.0)


def test_a_rotation_vector_mount_is_read_as_a_rotation_vector():
    # (1, 0.5, 0) read as Euler angles would be another rotation
    stream = config.parse_stream('imu0', values(mount__representation='rotation_vector',
                                                mount__rotation=[1.0, 0.5, 0.0]))
    assert stream.mount.body == rot.rotation_vector_to_quaternion((1.0, 0.5, 0.0))
    assert not same_rotation(stream.mount.body, rot.euler_to_quaternion((1.0, 0.5, 0.0)))
