"""
The parameter table is the one home of every parameter's facts.

config/orientation_node.yaml lists every parameter at its default; docs/parameters.md's
table lists every parameter with its type and default; the descriptors and the
validation agree on each range. No ROS graph needed.
"""

import array
import ast
import math
from pathlib import Path
import re

import pytest
from rclpy.exceptions import InvalidParameterTypeException, ParameterAlreadyDeclaredException
from rclpy.parameter import Parameter
import yaml

from orientation_node import rotation as rot
from orientation_node.ros.parameters import descriptor, rclpy_refusal
from orientation_node.rules.layouts import quaternion_from_xyzw
from orientation_node.rules.parameters import (check_type, DEFAULTS, PARAMETERS, range_text,
                                               Settings, validate, validate_all)
from orientation_node.rules.policy import check_frame_id
import pages

PKG = Path(__file__).resolve().parents[1]
README = pages.text('docs/parameters.md')
TYPES = {bool: 'bool', int: 'int', float: 'double', str: 'string'}


def _flatten(tree, prefix=''):
    out = {}
    for key, value in tree.items():
        name = f'{prefix}{key}'
        if isinstance(value, dict):
            out.update(_flatten(value, name + '.'))
        else:
            out[name] = value
    return out


def test_config_lists_every_parameter_at_its_default():
    config = yaml.safe_load((PKG / 'config' / 'orientation_node.yaml').read_text())
    values = _flatten(config['/**']['ros__parameters'])
    assert values == {spec.name: spec.default for spec in PARAMETERS}


def test_readme_table_lists_every_parameter_with_type_and_default():
    rows = dict(re.findall(r'^\| `([a-z_.]+)` \| (.+?) \|$', README, re.M))
    for spec in PARAMETERS:
        assert spec.name in rows, spec.name
        kind, default = [c.strip() for c in rows[spec.name].split('|')[:2]]
        if isinstance(spec.default, list):
            assert kind.startswith(f'double[{len(spec.default)}]'), spec.name
        else:
            assert kind == TYPES[type(spec.default)], spec.name
        shown = default.strip('`')
        expected = spec.default
        if isinstance(expected, bool):
            assert shown == str(expected).lower(), spec.name
        elif isinstance(expected, (int, float)) and not isinstance(expected, bool):
            assert float(shown) == expected, spec.name
        elif isinstance(expected, list):
            assert yaml.safe_load(shown) == expected, spec.name
        else:
            assert shown == expected, spec.name


@pytest.mark.parametrize('spec', [s for s in PARAMETERS if s.value_range], ids=lambda s: s.name)
def test_readme_table_states_each_range_as_enforced(spec):
    # tf_rate's upper limit (10000, the descriptor's range) was stated nowhere
    row = re.search(rf'^\| `{re.escape(spec.name)}` \|(.+)\|$', README, re.M).group(1)
    low, high = (f'{v:g}' if isinstance(v, float) else str(v) for v in spec.value_range)
    assert re.search(rf'(?<![\d.]){low}\.\.{high}(?![\d.])', row), (spec.name, row)


@pytest.mark.parametrize('spec', [s for s in PARAMETERS if s.value_range], ids=lambda s: s.name)
def test_ranges_are_the_same_in_the_descriptor_and_the_check(spec):
    low, high = spec.value_range
    d = descriptor(spec)
    r = (d.floating_point_range or d.integer_range)[0]
    assert (r.from_value, r.to_value) == (low, high)
    settings = Settings()
    for ok in (low, high):
        validate(settings, spec.name, type(spec.default)(ok))
    for bad in (low - 1, high + 1) + ((math.nan, math.inf) if isinstance(low, float) else ()):
        with pytest.raises(ValueError, match=spec.name):
            validate(settings, spec.name, bad)
    assert d.description.endswith(f'Range: {range_text(spec)}.')
    assert d.additional_constraints == range_text(spec)


@pytest.mark.parametrize('spec', PARAMETERS, ids=lambda s: s.name)
def test_every_default_validates_and_is_described(spec):
    assert len(spec.description) > 30
    validate(Settings(), spec.name, spec.default)
    if spec.choices:
        assert spec.default in spec.choices
        with pytest.raises(ValueError, match=f"{spec.name} 'nope' is not one of"):
            validate(Settings(), spec.name, 'nope')
    assert descriptor(spec).read_only == spec.read_only


def test_settings_defaults_are_the_tables_through_the_same_checks():
    s = Settings()
    assert s == validate_all(Settings(), DEFAULTS)
    assert s.initial_position == tuple(DEFAULTS['initial_pose.position'])
    # the table's x, y, z, w default, reordered to (w, x, y, z) by conversions alone
    assert s.initial_orientation == rot.normalize(
        quaternion_from_xyzw(DEFAULTS['initial_pose.orientation']))
    for spec in PARAMETERS:
        if spec.check is None:
            assert getattr(s, spec.name) == spec.default, spec.name


def test_one_request_can_swap_frame_id_and_child_frame_id():
    s = validate_all(Settings(), {'frame_id': 'orientation', 'child_frame_id': 'world'})
    assert (s.frame_id, s.child_frame_id) == ('orientation', 'world')
    # the same values one at a time meet a half-applied state and are refused
    with pytest.raises(ValueError, match="frame_id 'orientation' must differ from "
                                         'child_frame_id'):
        validate(Settings(), 'frame_id', 'orientation')


def test_a_frame_clash_names_the_parameter_that_changed():
    with pytest.raises(ValueError) as caught:
        validate_all(Settings(), dict(DEFAULTS, frame_id='orientation'))
    assert str(caught.value) == ("frame_id 'orientation' must differ from child_frame_id (a "
                                 'transform from a frame to itself)')
    with pytest.raises(ValueError) as caught:
        validate_all(Settings(), dict(DEFAULTS, child_frame_id='world'))
    assert str(caught.value).startswith("child_frame_id 'world' must differ from frame_id")
    with pytest.raises(ValueError) as caught:
        validate_all(Settings(), {'frame_id': 'map', 'child_frame_id': 'map'})
    assert str(caught.value) == ("frame_id and child_frame_id are both 'map': they must differ "
                                 '(a transform from a frame to itself)')


@pytest.mark.parametrize('name', ['frame_id', 'child_frame_id'])
def test_a_leading_slash_is_refused_as_tf2_does(name):
    with pytest.raises(ValueError) as caught:
        validate(Settings(), name, '/base')
    assert str(caught.value) == (f"{name} '/base' must not start with '/' (tf2 refuses such "
                                 "frame ids; write 'base')")
    # tf2 would see '/map' and 'map' as one frame: refused before they are compared
    with pytest.raises(ValueError, match=f"{name} '/map' must not start with '/'"):
        validate_all(Settings(), {'frame_id': 'map', 'child_frame_id': 'map', name: '/map'})
    assert getattr(validate(Settings(), name, 'arm/base'), name) == 'arm/base'   # inner '/'


@pytest.mark.parametrize('name', ['frame_id', 'child_frame_id'])
@pytest.mark.parametrize('value', [' ', '\t', '  \t ', '\n'])
def test_a_frame_id_of_only_whitespace_is_refused_as_empty_to_the_eye(name, value):
    with pytest.raises(ValueError) as caught:
        validate(Settings(), name, value)
    assert str(caught.value) == f'{name} {value!r} is only whitespace: give a frame name'


@pytest.mark.parametrize('name', ['frame_id', 'child_frame_id'])
@pytest.mark.parametrize('value,meant', [(' map', 'map'), ('map ', 'map'), ('\tmap', 'map'),
                                         (' /map', 'map'), ('base link ', 'base link')])
def test_whitespace_at_either_end_of_a_frame_id_is_refused(name, value, meant):
    with pytest.raises(ValueError) as caught:
        validate(Settings(), name, value)
    assert str(caught.value) == (f'{name} {value!r} must not start or end with whitespace '
                                 f'(tf2 compares frame ids exactly; write {meant!r})')


@pytest.mark.parametrize('value', [' /map', '/ map', ' / /map ', '//\tmap', '/map ', ' map\n',
                                   'a b ', '/a/b', ' /a /b '])
def test_the_value_a_refusal_suggests_is_itself_accepted(value):
    with pytest.raises(ValueError) as caught:
        check_frame_id('frame_id', value)
    suggested = re.fullmatch(r".*; write ('.*')\)", str(caught.value))
    assert suggested, str(caught.value)
    meant = ast.literal_eval(suggested.group(1))
    assert check_frame_id('frame_id', meant) == meant


@pytest.mark.parametrize('value', ['/', ' /', '/ ', '// \t/'])
def test_a_frame_id_of_only_slashes_and_whitespace_gets_no_value_to_write(value):
    with pytest.raises(ValueError) as caught:
        check_frame_id('frame_id', value)
    assert str(caught.value).endswith('; give a frame name)'), str(caught.value)


@pytest.mark.parametrize('name', ['frame_id', 'child_frame_id'])
def test_spaces_inside_a_frame_id_are_kept_as_tf2_keeps_them(name):
    assert getattr(validate(Settings(), name, 'base link'), name) == 'base link'
    assert getattr(validate(Settings(), name, 'a\tb'), name) == 'a\tb'


@pytest.mark.parametrize('bad', [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize('index', [0, 1, 2])
def test_a_non_finite_initial_position_is_refused(bad, index):
    position = [0.0, 0.0, 0.0]
    position[index] = bad
    with pytest.raises(ValueError) as caught:
        validate(Settings(), 'initial_pose.position', position)
    assert str(caught.value) == (f'initial_pose.position {position} has a non-finite element '
                                 f'{bad!r}')
    assert validate(Settings(), 'initial_pose.position', [1e308, -1e308, 0.0]).initial_position \
        == (1e308, -1e308, 0.0)


@pytest.mark.parametrize('name,value,kind', [
    ('tf_rate', 20, 'a floating-point number (with a decimal point, e.g. 1.0)'),
    ('qos_depth', 2.5, 'an integer'),
    ('strict', 'yes', 'true or false'),
    ('frame_id', 5, 'a string'),
    ('initial_pose.position', [0, 0, 0],
     'a list of 3 floating-point numbers (each with a decimal point, e.g. 0.0)'),
    ('initial_pose.orientation', 'abcd',
     'a list of 4 floating-point numbers (each with a decimal point, e.g. 0.0)'),
    ('publish_tf', 1, 'true or false'),
])
def test_a_value_of_the_wrong_type_is_refused_in_the_users_terms(name, value, kind):
    with pytest.raises(ValueError) as caught:
        validate(Settings(), name, value)
    assert str(caught.value) == f'{name} must be {kind}, got {value!r}'


def test_the_wrong_type_wording_shows_an_array_from_a_request_as_a_list():
    with pytest.raises(ValueError) as caught:
        check_type('imu0.mount.rotation', array.array('d', [0.0, 1.0]), array.array('q', [0, 1]),
                   counted=False)
    assert str(caught.value) == ('imu0.mount.rotation must be a list of floating-point numbers '
                                 '(each with a decimal point, e.g. 0.0), got [0, 1]')


@pytest.mark.parametrize('value,expected,got', [
    (5, Parameter.Type.BOOL, 'true or false, got 5'),
    ('on', Parameter.Type.BOOL, "true or false, got 'on'"),
    ('5', Parameter.Type.BOOL, "true or false, got '5'"),    # a string stays a string
    (1.5, Parameter.Type.INTEGER, 'an integer, got 1.5'),
    ([1, 2], Parameter.Type.DOUBLE,
     'a floating-point number (with a decimal point, e.g. 1.0), got [1, 2]'),
    (True, Parameter.Type.STRING, 'a string, got True'),
])
def test_rclpys_type_refusal_reads_as_the_nodes_type_rule(value, expected, got):
    error = InvalidParameterTypeException(Parameter('use_sim_time', value=value), expected)
    assert rclpy_refusal(error) == f'use_sim_time must be {got}'


def test_an_rclpy_type_the_node_has_no_words_for_keeps_rclpys_text():
    error = InvalidParameterTypeException(Parameter('x', value=2), Parameter.Type.BYTE_ARRAY)
    assert rclpy_refusal(error) == str(error)


def test_other_rclpy_refusals_keep_rclpys_text():
    error = ParameterAlreadyDeclaredException(['qos_depth'])
    assert rclpy_refusal(error) == str(error)


def test_parameters_of_others_are_left_to_them():
    assert validate_all(Settings(), {'use_sim_time': 'not ours', 'tf_rate': 5.0}) == \
        Settings(tf_rate=5.0)


def test_a_zero_initial_orientation_is_quoted_as_given():
    # x, y, z, w as in the parameter, labelled (the messages' convention for quaternions)
    with pytest.raises(ValueError) as caught:
        validate(Settings(), 'initial_pose.orientation', [0.0, 0.0, 0.0, 0.0])
    assert str(caught.value) == (
        'initial_pose.orientation (x=0.0, y=0.0, z=0.0, w=0.0) is zero: not a rotation')


# ------------------------------------------------- found by make mutation (docs/mutation.md)
# NodeParameters on a real rclpy node in this process: the values
# given at start, every declaration, and changes through the node and through the
# set_parameters service's callback (no other process, no DDS traffic).

@pytest.fixture
def make_node(ros_context):
    from rclpy.node import Node
    made = []

    def make(*overrides):
        args = ['--ros-args'] + [a for o in overrides for a in ('-p', o)] if overrides else []
        node = Node(f'parameters_test_{len(made)}', start_parameter_services=False,
                    cli_args=args)
        node.argv = args   # what NodeParameters reads the given values from
        made.append(node)
        return node
    yield make
    for node in made:
        node.destroy_node()


def _set(node, **values):
    from rclpy.parameter import Parameter
    return node.set_parameters([Parameter(k, value=v) for k, v in values.items()])


def test_declare_checks_what_is_given_then_declares_every_parameter(make_node):
    from orientation_node.ros.parameters import NodeParameters
    node = make_node('tf_rate:=5.0', 'frame_id:=map')
    params = NodeParameters(node, node.argv)
    assert params.given == {'tf_rate': 5.0, 'frame_id': 'map'}
    settings = params.settings
    assert params.service is None            # no parameter services until watch()
    assert settings == validate_all(Settings(), {'tf_rate': 5.0, 'frame_id': 'map'})
    assert node.get_parameter('tf_rate').value == 5.0
    for spec in PARAMETERS:
        if spec.name not in ('tf_rate', 'frame_id'):
            assert node.get_parameter(spec.name).value == spec.default, spec.name
        described = node.describe_parameter(spec.name)
        expected = descriptor(spec)
        assert described.description == expected.description, spec.name
        assert described.additional_constraints == expected.additional_constraints
        assert described.read_only == expected.read_only
        assert list(described.floating_point_range) == list(expected.floating_point_range)
        assert list(described.integer_range) == list(expected.integer_range)


def test_declare_refuses_a_bad_given_value_with_the_reason_alone(make_node):
    from orientation_node.ros.parameters import NodeParameters
    from orientation_node.ros.startup import StartupError
    with pytest.raises(StartupError) as info:
        node = make_node('tf_rate:=-1.0')
        NodeParameters(node, node.argv)
    assert str(info.value) == 'tf_rate -1.0 is outside 0 <= value <= 10000 (or not finite)'


@pytest.fixture
def watched(make_node):
    from orientation_node.ros.parameters import NodeParameters
    node = make_node()
    params = NodeParameters(node, node.argv)
    changes = []
    params.watch(lambda old, new: changes.append((old, new)))
    return node, params, changes


def test_a_change_is_checked_then_reported_once(watched):
    node, params, changes = watched
    assert [r.successful for r in _set(node, tf_rate=2.0)] == [True]
    assert changes == [(Settings(), validate(Settings(), 'tf_rate', 2.0))]
    assert params.settings == changes[-1][1]
    _set(node, tf_rate=2.0)                       # the same value: the Settings do not change
    assert len(changes) == 1
    refused = _set(node, euler_sequence='xxy')[0]
    assert not refused.successful
    assert refused.reason.startswith("euler_sequence 'xxy' is not one of the 24 Euler sequences")
    assert node.get_parameter('euler_sequence').value == 'xyz' and len(changes) == 1
    # each change is judged on the current settings: frame_id is map now
    _set(node, frame_id='map')
    refused = _set(node, child_frame_id='map')[0]
    assert refused.reason == ("child_frame_id 'map' must differ from frame_id (a transform "
                              'from a frame to itself)')
    assert changes[-1][1].frame_id == 'map' and changes[-1][1].child_frame_id == 'orientation'
    assert params.settings == changes[-1][1] and changes[-1][0].frame_id == 'world'


def _request(**values):
    from rcl_interfaces.srv import SetParameters
    from rclpy.parameter import Parameter
    request = SetParameters.Request()
    request.parameters = [Parameter(k, value=v).to_parameter_msg() for k, v in values.items()]
    return request


def _call(service, **values):
    from rcl_interfaces.srv import SetParameters
    response = service._set_parameters_callback(_request(**values), SetParameters.Response())
    return [(r.successful, r.reason) for r in response.results]


def test_one_request_is_tried_as_a_whole_first(watched):
    node, params, changes = watched
    service = params.service
    # a swap: each value alone would clash with the other's old value
    assert [ok for ok, _ in _call(service, frame_id='orientation', child_frame_id='world')] \
        == [True, True]
    assert (node.get_parameter('frame_id').value,
            node.get_parameter('child_frame_id').value) == ('orientation', 'world')
    assert (params.settings.frame_id, params.settings.child_frame_id) == ('orientation', 'world')
    assert changes == [(Settings(), params.settings)]        # one change, reported once


def test_a_request_invalid_as_a_whole_keeps_its_valid_values(watched):
    node, params, _ = watched
    service = params.service
    assert _call(service, tf_rate=3.0, frame_id='') == [
        (True, ''), (False, 'frame_id must not be empty')]
    assert node.get_parameter('tf_rate').value == 3.0
    assert node.get_parameter('frame_id').value == 'world'
    # a name the node does not have: refused alone, the others applied
    results = _call(service, tf_rate=4.0, nope=1.0)
    assert results == [(True, ''), (False, "this node has no parameter 'nope'")]
    assert node.get_parameter('tf_rate').value == 4.0


def test_a_name_the_node_does_not_have_is_named_with_the_closest_one(watched):
    """As at start-up: ros2 param set of a typo names it (rclpy's own reason names none)."""
    node, params, changes = watched
    assert _call(params.service, compositon='moving') == [
        (False, "this node has no parameter 'compositon' (did you mean 'composition'?)")]
    assert _call(params.service, composition='moving', publish_tf_=False) == [
        (True, ''), (False, "this node has no parameter 'publish_tf_' (did you mean "
                            "'publish_tf'?)")]
    assert not node.has_parameter('compositon') and not node.has_parameter('publish_tf_')
    assert params.settings.composition == 'moving' and len(changes) == 1


@pytest.mark.parametrize('name,value,text', [
    ('initial_pose.position', [1.0, 2.0], 'initial_pose.position must have 3 elements, got 2'),
    ('frame_id', '', 'frame_id must not be empty'),
    ('frame_id', '//map',
     "frame_id '//map' must not start with '/' (tf2 refuses such frame ids; write 'map')"),
    ('child_frame_id', '/Xbase',
     "child_frame_id '/Xbase' must not start with '/' (tf2 refuses such frame ids; write "
     "'Xbase')"),
    ('initial_pose.orientation', [1.0, 2.0],
     'initial_pose.orientation must have 4 elements, got 2'),
    ('euler_sequence', 'xxy', "euler_sequence 'xxy' is not one of the 24 Euler sequences: "
     "three letters from 'xyz', no letter twice in a row, all lower case (extrinsic) or all "
     "upper case (intrinsic), e.g. 'xyz', 'ZYX', 'zxz'"),
])
def test_refusals_in_full(name, value, text):
    with pytest.raises(ValueError) as info:
        validate(Settings(), name, value)
    assert str(info.value) == text


def test_choices_are_listed_in_the_refusal_and_the_descriptor():
    spec = next(s for s in PARAMETERS if s.name == 'composition')
    choices = ', '.join(repr(c) for c in spec.choices)
    assert choices.startswith("'fixed', 'moving'")
    with pytest.raises(ValueError) as info:
        validate(Settings(), 'composition', 'diag')
    assert str(info.value) == f"composition 'diag' is not one of {choices}"
    assert descriptor(spec).additional_constraints == f'one of {choices}'


def test_descriptors_state_ranges_and_constraints():
    by_name = {s.name: s for s in PARAMETERS}
    tf_rate = descriptor(by_name['tf_rate'])
    assert tf_rate.description == by_name['tf_rate'].description + \
        ' Range: 0 <= value <= 10000.'
    assert tf_rate.additional_constraints == '0 <= value <= 10000'
    assert [(r.from_value, r.to_value, r.step) for r in tf_rate.floating_point_range] == [
        (0.0, 10000.0, 0.0)]
    depth = descriptor(by_name['qos_depth'])
    assert [(r.from_value, r.to_value, r.step) for r in depth.integer_range] == [(1, 10000, 1)]
    position = descriptor(by_name['initial_pose.position'])
    assert position.description == by_name['initial_pose.position'].description
    assert position.additional_constraints == '3 finite numbers [m]'
    assert range_text(by_name['frame_id']) == ''


@pytest.mark.parametrize('name, value, text', [
    ('tf_rate', 'fast',
     "tf_rate must be a floating-point number (with a decimal point, e.g. 1.0), got 'fast'"),
    ('publish_tf', 1, 'publish_tf must be true or false, got 1'),
    ('initial_pose.position', ['a', 'b', 'c'],
     'initial_pose.position must be a list of 3 floating-point numbers (each with a decimal '
     "point, e.g. 0.0), got ['a', 'b', 'c']"),
])
def test_a_set_request_of_the_wrong_type_reads_as_at_start(watched, name, value, text):
    node, params, changes = watched
    assert _call(params.service, **{name: value}) == [(False, text)]
    assert changes == [] and node.get_parameter(name).type_ != Parameter(name, value=value).type_


def test_an_empty_list_default_means_a_list_of_strings():
    with pytest.raises(ValueError) as info:
        check_type('streams', [], 5)
    assert str(info.value) == 'streams must be a list of strings (e.g. [a, b]), got 5'


# A stream's parameters are declared by the streams, not by NodeParameters; the same
# set_parameters service words their wrong types, from the type of their current value.

@pytest.mark.parametrize('name, current, value, text', [
    ('imu0.mount.rotation', [1.0, 0.0, 0.0, 0.0], ['a', 'b'],
     'imu0.mount.rotation must be a list of floating-point numbers (each with a decimal '
     "point, e.g. 0.0), got ['a', 'b']"),        # no length: a stream's lists vary
    ('imu0.names', ['imu'], [1, 2], 'imu0.names must be a list of strings (e.g. [a, b]), got '
                                    '[1, 2]'),
    ('imu0.frame_id', 'base_link', 3, 'imu0.frame_id must be a string, got 3'),
])
def test_a_streams_parameter_of_the_wrong_type_is_named(watched, name, current, value, text):
    node, params, _ = watched
    node.declare_parameter(name, current)
    assert _call_named(params.service, name, value) == [(False, text)]
    assert node.get_parameter(name).value == current


def _call_named(service, name, value):
    from rcl_interfaces.srv import SetParameters
    request = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
    response = service._set_parameters_callback(request, SetParameters.Response())
    return [(r.successful, r.reason) for r in response.results]


def test_refusals_that_are_not_about_the_type_keep_rclpys_reason(watched):
    from rcl_interfaces.msg import Parameter as ParameterMsg, ParameterValue
    from rcl_interfaces.srv import SetParameters
    node, params, _ = watched
    # read-only, and of the wrong type too: read-only is the reason
    assert _call_named(params.service, 'executor', 5) == [
        (False, 'Trying to set a read-only parameter: executor.')]
    # no value at all (PARAMETER_NOT_SET) asks rclpy to undeclare it
    request = SetParameters.Request(parameters=[ParameterMsg(name='tf_rate',
                                                             value=ParameterValue())])
    response = params.service._set_parameters_callback(request, SetParameters.Response())
    assert [(r.successful, r.reason) for r in response.results] == [
        (False, 'Static parameter cannot be undeclared')]
    assert node.get_parameter('tf_rate').value == 20.0


@pytest.mark.parametrize('value', [['a'], []])
def test_a_parameter_declared_without_a_value_keeps_rclpys_reason(watched, value):
    """The streams parameter with none configured: declared with a type, no value, read-only."""
    from rcl_interfaces.msg import ParameterDescriptor
    node, params, changes = watched
    node.declare_parameter('streams', Parameter.Type.STRING_ARRAY,
                           ParameterDescriptor(read_only=True))
    assert _call_named(params.service, 'streams', value) == [
        (False, 'Trying to set a read-only parameter: streams.')]
    assert changes == []


def test_an_unknown_dotted_name_gets_the_closest_dotted_parameter(watched):
    _, params, _ = watched
    assert _call_named(params.service, 'initial_pose.positon', [1.0, 2.0, 3.0]) == [
        (False, "this node has no parameter 'initial_pose.positon' (did you mean "
                "'initial_pose.position'?)")]


_EVERY_TYPE = [True, 5, 2.5, 'a', [b'\x01'], [True], [1, 2], [1.0], ['a'], ['a', 'b'],
               array.array('q', [1]), array.array('d', [1.0, 2.0])]


def _rclpy_type(value):
    return Parameter('x', value=list(value) if isinstance(value, array.array) else value).type_


@pytest.mark.parametrize('default', [v for v in _EVERY_TYPE if not isinstance(v, array.array)])
@pytest.mark.parametrize('counted', [True, False])
def test_check_type_refuses_every_non_empty_value_of_another_rclpy_type(default, counted):
    """A type rclpy refuses is one the node words (an empty list: see the next test)."""
    for value in _EVERY_TYPE + [[], array.array('d'), array.array('q')]:
        if isinstance(value, (list, array.array)) and len(value) == 0:
            if isinstance(default, list):
                check_type('x', default, value, counted)     # any empty list is a list
            else:
                with pytest.raises(ValueError):
                    check_type('x', default, value, counted)
        elif _rclpy_type(value) != _rclpy_type(default):
            with pytest.raises(ValueError):
                check_type('x', default, value, counted)
        else:
            check_type('x', default, value, False)


@pytest.mark.parametrize('field', ['string_array_value', 'bool_array_value',
                                   'integer_array_value'])
def test_an_empty_list_of_another_type_is_named_in_the_users_terms(watched, field):
    """check_type takes any empty list for a list; rclpy refuses its type: named anyway."""
    from rcl_interfaces.msg import Parameter as ParameterMsg, ParameterValue
    from rcl_interfaces.srv import SetParameters
    node, params, changes = watched
    kind = {'string_array_value': 9, 'bool_array_value': 6, 'integer_array_value': 7}[field]
    value = ParameterValue(type=kind)
    request = SetParameters.Request(parameters=[ParameterMsg(name='initial_pose.position',
                                                             value=value)])
    response = params.service._set_parameters_callback(request, SetParameters.Response())
    words = field.replace('_value', '').replace('_', ' ')
    assert [(r.successful, r.reason) for r in response.results] == [
        (False, 'initial_pose.position must be a list of 3 floating-point numbers (each with a '
                f'decimal point, e.g. 0.0), got an empty {words} []')]
    assert changes == [] and node.get_parameter('initial_pose.position').value == [0.0] * 3


def test_an_empty_list_of_another_type_for_a_streams_list_names_no_length(watched):
    from rcl_interfaces.msg import Parameter as ParameterMsg, ParameterValue
    from rcl_interfaces.srv import SetParameters
    node, params, _ = watched
    node.declare_parameter('imu0.mount.rotation', [1.0, 0.0, 0.0, 0.0])
    request = SetParameters.Request(parameters=[ParameterMsg(
        name='imu0.mount.rotation', value=ParameterValue(type=9))])     # an empty string array
    response = params.service._set_parameters_callback(request, SetParameters.Response())
    assert [(r.successful, r.reason) for r in response.results] == [
        (False, 'imu0.mount.rotation must be a list of floating-point numbers (each with a '
                'decimal point, e.g. 0.0), got an empty string array []')]


def test_a_one_element_list_default_names_its_element_type():
    with pytest.raises(ValueError) as info:
        check_type('streams', ['imu0'], 5)
    assert str(info.value) == 'streams must be a list of strings (e.g. [a, b]), got 5'


def test_an_rclpy_type_refusal_the_node_agrees_with_keeps_rclpys_text():
    # the value fits the type rclpy expects (only rclpy's own reason can explain it)
    error = InvalidParameterTypeException(Parameter('use_sim_time', value=True),
                                          Parameter.Type.BOOL)
    assert rclpy_refusal(error) == str(error)


def test_rclpys_type_wording_from_another_exception_keeps_its_text():
    from rclpy.exceptions import ParameterException
    error = ParameterException("Trying to set parameter 'use_sim_time' to '5' of type "
                               "'INTEGER', expecting type 'BOOL'", 'use_sim_time')
    assert rclpy_refusal(error) == str(error)


# ------------------------------------------- a value of no known type; an unexpected error
# rclpy's parameter services raise ValueError reading a value of a type outside
# rcl_interfaces/msg/ParameterType; the node's set services answer instead (the same
# requests go to a node process in test_node_startup.py).

def _typed(name, kind):
    """Return the rcl_interfaces/Parameter ``name`` with a value of type ``kind`` (no value)."""
    from rcl_interfaces.msg import Parameter as ParameterMsg, ParameterValue
    return ParameterMsg(name=name, value=ParameterValue(type=kind))


def _msg(name, value):
    return Parameter(name, value=value).to_parameter_msg()


def _no_type(name, kind):
    return (f'{name} has a value of type {kind}, which is not a parameter type '
            '(rcl_interfaces/msg/ParameterType: 0 to 9)')


def _set_each(service, *parameters):
    from rcl_interfaces.srv import SetParameters
    response = service._set_parameters_callback(
        SetParameters.Request(parameters=list(parameters)), SetParameters.Response())
    return [(r.successful, r.reason) for r in response.results]


def _set_whole(service, *parameters):
    from rcl_interfaces.srv import SetParametersAtomically
    response = service._set_parameters_atomically_callback(
        SetParametersAtomically.Request(parameters=list(parameters)),
        SetParametersAtomically.Response())
    return response.result.successful, response.result.reason


def _values(node, *names):
    return [node.get_parameter(name).value for name in names]


@pytest.mark.parametrize('kind', [10, 42, 255])
def test_set_parameters_refuses_a_value_of_no_known_type_naming_it(watched, kind):
    node, params, changes = watched
    assert _set_each(params.service, _typed('composition', kind)) == [
        (False, _no_type('composition', kind))]
    assert _values(node, 'composition') == ['fixed'] and changes == []


def test_the_other_parameters_of_the_request_are_set_in_order(watched):
    node, params, changes = watched
    results = _set_each(params.service, _typed('strict', 42), _msg('tf_rate', 3.0),
                        _typed('composition', 12), _msg('frame_id', ''),
                        _msg('euler_sequence', 'zyx'))
    assert results == [(False, _no_type('strict', 42)), (True, ''),
                       (False, _no_type('composition', 12)),
                       (False, 'frame_id must not be empty'), (True, '')]
    assert _values(node, 'tf_rate', 'frame_id', 'euler_sequence', 'strict', 'composition') == [
        3.0, 'world', 'zyx', False, 'fixed']
    assert params.settings == validate_all(Settings(), {'tf_rate': 3.0, 'euler_sequence': 'zyx'})
    assert changes[-1][1] == params.settings


def test_the_other_parameters_are_still_tried_as_a_whole(watched):
    # a swap: each value alone would clash with the other's old value
    node, params, changes = watched
    results = _set_each(params.service, _msg('frame_id', 'orientation'), _typed('tf_rate', 42),
                        _msg('child_frame_id', 'world'))
    assert results == [(True, ''), (False, _no_type('tf_rate', 42)), (True, '')]
    assert _values(node, 'frame_id', 'child_frame_id', 'tf_rate') == [
        'orientation', 'world', 20.0]
    assert changes == [(Settings(), params.settings)]        # one change, reported once


def test_every_value_of_no_known_type_sets_nothing(watched):
    node, params, changes = watched
    assert _set_each(params.service, _typed('tf_rate', 42), _typed('nope', 99)) == [
        (False, _no_type('tf_rate', 42)), (False, _no_type('nope', 99))]
    assert changes == [] and _values(node, 'tf_rate') == [20.0]


@pytest.mark.parametrize('kind', [0, 9])
def test_the_first_and_last_parameter_types_are_read_as_usual(watched, kind):
    # NOT_SET (0) asks rclpy to undeclare; an empty STRING_ARRAY (9) is a list of strings
    node, params, _ = watched
    node.declare_parameter('imu0.names', ['imu'])
    expected = {0: (False, 'Static parameter cannot be undeclared'), 9: (True, '')}[kind]
    assert _set_each(params.service, _typed('imu0.names', kind)) == [expected]
    assert _set_whole(params.service, _typed('imu0.names', kind)) == expected


def test_set_parameters_atomically_refuses_the_whole_request_naming_the_first(watched):
    node, params, changes = watched
    assert _set_whole(params.service, _msg('frame_id', 'map'), _typed('strict', 200),
                      _typed('composition', 42)) == (False, _no_type('strict', 200))
    assert _values(node, 'frame_id', 'strict') == ['world', False] and changes == []


def test_set_parameters_atomically_sets_a_readable_request_as_rclpy_does(watched):
    node, params, changes = watched
    assert _set_whole(params.service, _msg('frame_id', 'orientation'),
                      _msg('child_frame_id', 'world')) == (True, '')
    assert _values(node, 'frame_id', 'child_frame_id') == ['orientation', 'world']
    assert len(changes) == 1
    assert _set_whole(params.service, _msg('tf_rate', 3.0), _msg('frame_id', '')) == (
        False, 'frame_id must not be empty')
    assert _values(node, 'tf_rate') == [20.0] and len(changes) == 1


class _Bug(Exception):
    """An error no parameter service expects."""


@pytest.fixture
def failing(make_node):
    """Return a watched node whose change callback raises _Bug('on_change broke')."""
    from orientation_node.ros.parameters import NodeParameters
    node = make_node()
    params = NodeParameters(node, node.argv)

    def on_change(old, new):
        raise _Bug('on_change broke')
    params.watch(on_change)
    return node, params


_BUG = "_Bug('on_change broke')"


def _logged_error(capfd, service):
    """Return the error lines of the log, checking the one of ``service`` and its traceback."""
    err = capfd.readouterr().err
    assert f'{service} failed: {_BUG}\n' in err, err
    after = err.split(f'{service} failed: {_BUG}\n', 1)[1]
    assert after.startswith('Traceback (most recent call last):\n'), err
    assert 'in on_change\n' in after and f"{__name__}._Bug: on_change broke" in after, err
    return [line for line in err.splitlines() if 'failed:' in line]


@pytest.mark.parametrize('count', [1, 2])
def test_an_unexpected_error_in_set_parameters_is_answered_and_logged(failing, capfd, count):
    node, params = failing
    capfd.readouterr()
    parameters = [_msg('tf_rate', 3.0), _msg('frame_id', 'map')][:count]
    assert _set_each(params.service, *parameters) == [
        (False, f'internal error: {_BUG}')] * count
    lines = _logged_error(capfd, 'set_parameters')
    assert len(lines) == 1 and '[ERROR]' in lines[0], lines


def test_an_unexpected_error_in_set_parameters_atomically_is_answered_and_logged(
        failing, capfd):
    node, params = failing
    capfd.readouterr()
    assert _set_whole(params.service, _msg('tf_rate', 3.0)) == (
        False, f'internal error: {_BUG}')
    lines = _logged_error(capfd, 'set_parameters_atomically')
    assert len(lines) == 1 and '[ERROR]' in lines[0], lines


# ------------------------------------------- what was given at start, on a real rclpy node
# (the node process: test_node_startup.py; the reading itself: test_given_parameters.py)

def test_given_parameters_reads_files_and_rules_in_order(tmp_path):
    from orientation_node.ros.parameters import given_parameters
    from orientation_node.ros.startup import StartupError
    path = tmp_path / 'p.yaml'
    path.write_text('/**:\n  ros__parameters:\n    tf_rate: 5\n    frame_id: π\n',
                    encoding='utf-8')
    argv = ['--ros-args', '-p', 'strict:=true', '-p', 'tf_rate:=1.0', '--params-file',
            str(path), '-p', 'orientation_node:frame_id:=odom', '-p', 'other:frame_id:=x']
    assert given_parameters(argv, '/orientation_node') == {'strict': True, 'tf_rate': 5,
                                                           'frame_id': 'odom'}
    assert given_parameters(argv, '/robot/orientation_node') == {
        'strict': True, 'tf_rate': 5, 'frame_id': 'π'}
    path.write_text('/**:\n  ros__parameters:\n    frame_id: π\n', encoding='utf-16')
    assert given_parameters(['--ros-args', '--params-file', str(path)], '/a') == {
        'frame_id': 'π'}   # UTF-16 with its byte-order mark, as libyaml reads it for rcl
    path.write_bytes(b'/**:\n  ros__parameters:\n    frame_id: \xff\n')   # not UTF-8
    with pytest.raises(StartupError) as info:
        given_parameters(['--ros-args', '--params-file', str(path)], '/orientation_node')
    assert str(info.value).startswith(f'--params-file {str(path)!r} cannot be read: ')
    assert given_parameters([], '/orientation_node') == {}
    missing = str(tmp_path / 'gone.yaml')
    with pytest.raises(StartupError) as info:
        given_parameters(['--ros-args', '--params-file', missing], '/orientation_node')
    assert str(info.value).startswith(f'--params-file {missing!r} cannot be read: ')
    with pytest.raises(StartupError) as info:
        given_parameters(['--ros-args', '-p', 'a:={b: 1}'], '/orientation_node')
    assert str(info.value) == ("-p 'a:={b: 1}' cannot be read: a parameter value is a value "
                               'or a list of values, not a mapping')


def test_the_last_value_given_is_declared_whatever_rclpy_read(make_node):
    from orientation_node.ros.parameters import NodeParameters
    # rcl keeps the integer 5 beside the double 7.5, and rclpy reads the integer
    node = make_node('tf_rate:=5', 'tf_rate:=7.5', 'composition:=moving')
    params = NodeParameters(node, node.argv)
    assert params.given == {'tf_rate': 7.5, 'composition': 'moving'}
    assert node.get_parameter('tf_rate').value == 7.5
    assert params.settings.tf_rate == 7.5 and params.settings.composition == 'moving'


def test_rclpys_own_parameters_get_the_last_value_given_or_are_refused(make_node, tmp_path):
    from orientation_node.ros.parameters import NodeParameters
    from orientation_node.ros.startup import StartupError
    # one of the node's own first, and one of rclpy's that changes nothing: both passed over
    node = make_node('tf_rate:=1.0', 'compositon:=moving', 'start_type_description_service:=true',
                     'use_sim_time:=false', 'use_sim_time:=5')
    assert node.get_parameter('use_sim_time').value is False   # rclpy's bool first
    with pytest.raises(StartupError) as info:
        NodeParameters(node, node.argv)
    assert str(info.value) == 'use_sim_time must be true or false, got 5'
    # a -p rule (for /**) after a block for the node by name: rclpy reads the block
    from rclpy.node import Node
    path = tmp_path / 'named.yaml'
    path.write_text('rclpy_order_test:\n  ros__parameters:\n    use_sim_time: true\n'
                    '    start_type_description_service: false\n')
    argv = ['--ros-args', '-p', 'use_sim_time:=false', '--params-file', str(path),
            '-p', 'use_sim_time:=false']
    for later, refusal in (([], None), (['-p', 'start_type_description_service:=true'], (
            'start_type_description_service True is refused: Trying to set a read-only '
            'parameter: start_type_description_service.'))):
        node = Node('rclpy_order_test', start_parameter_services=False, cli_args=argv + later)
        try:
            assert node.get_parameter('use_sim_time').value is True
            if refusal:
                with pytest.raises(StartupError) as info:
                    NodeParameters(node, argv + later)
                assert str(info.value) == refusal
            else:
                NodeParameters(node, argv)
                assert node.get_parameter('use_sim_time').value is False
        finally:
            node.destroy_node()
    node = make_node()
    NodeParameters(node, ['--ros-args', '-p', 'use_sim_time:=true'])
    assert node.get_parameter('use_sim_time').value is True


def test_a_set_request_that_changes_nothing_is_accepted_also_when_read_only(watched):
    node, params, _ = watched
    assert _set_each(params.service, _msg('qos_depth', 10), _msg('qos_depth', 11),
                     _msg('frame_id', 'world')) == [
        (True, ''), (False, 'Trying to set a read-only parameter: qos_depth.'), (True, '')]
    assert _set_each(params.service, _msg('normalize_tolerance', '1e-06')) == [(True, '')]
    assert node.get_parameter('normalize_tolerance').value == 1e-06


def test_several_wrong_values_are_each_named_in_the_order_given():
    with pytest.raises(ValueError) as info:
        validate_all(Settings(), {'tf_rate': -5.0, 'frame_id': 'map',
                                  'composition': 'diagonal'})
    assert str(info.value) == (
        'tf_rate -5.0 is outside 0 <= value <= 10000 (or not finite); '
        "composition 'diagonal' is not one of 'fixed', 'moving', 'replace'")
    # the rule between values is judged only once each value is right
    with pytest.raises(ValueError, match='^tf_rate -5.0 is outside') as info:
        validate_all(Settings(), {'tf_rate': -5.0, 'frame_id': 'map',
                                  'child_frame_id': 'map'})
    assert 'child_frame_id' not in str(info.value)
