"""
What was given at start: the last value of each parameter, from any source, in any order.

rcl keeps one value per type for each parameter across all ``-p`` rules and params files,
and rclpy takes the first of bool, integer, double, string: ``--params-file f.yaml -p
tf_rate:=abc`` read 20.0 from the file. The node reads the command line itself
(orientation_node.rules.parameters): a later value replaces an earlier one whatever the
two types, and each value is typed as rcl types it, which the last test checks against
rcl itself.
"""

import math

import pytest

from orientation_node.rules.parameters import (file_entries, last_given,
                                               node_name_matches, parameter_sources,
                                               ros_arguments, rule_entries, unchanged)

FQN = '/orientation_node'
#: one value of each type rcl reads, as a -p rule writes it, and as Python reads it
TYPED = [('true', True), ('5', 5), ('2.5', 2.5), ('abc', 'abc')]


def given(*sources, fqn=FQN):
    """Return last_given of sources: -p rules, or params-file texts (several lines)."""
    entries = []
    for source in sources:
        entries += file_entries(source) if '\n' in source else rule_entries(source)
    return last_given(entries, fqn)


def params_file(body, node='/**'):
    return f'{node}:\n  ros__parameters:\n' + ''.join(f'    {line}\n' for line in body)


def test_sources_are_the_parameter_arguments_of_the_ros_args_sections_in_order():
    argv = ['prog', '-p', 'outside:=1', '--ros-args', '-p', 'a:=1', '-r', '-p:=q',
            '--params-file', 'f.yaml', '--log-file-name', '-p', '--log-config-file', 'x',
            '-e', '/e', '--', '-p', 'after:=2', '--ros-args', '--param', 'c:=3', '-p']
    assert parameter_sources(argv) == [('-p', 'a:=1'), ('--params-file', 'f.yaml'),
                                       ('--param', 'c:=3')]
    assert ros_arguments(argv) == [
        ('-p', 'a:=1'), ('-r', '-p:=q'), ('--params-file', 'f.yaml'), ('--log-file-name', '-p'),
        ('--log-config-file', 'x'), ('-e', '/e'), ('--param', 'c:=3'), ('-p', None)]


@pytest.mark.parametrize('first', TYPED, ids=lambda t: type(t[1]).__name__)
@pytest.mark.parametrize('second', TYPED, ids=lambda t: type(t[1]).__name__)
def test_a_later_rule_wins_in_every_pair_of_types(first, second):
    result = given(f'tf_rate:={first[0]}', f'tf_rate:={second[0]}')['tf_rate']
    assert type(result) is type(second[1]) and result == second[1]


@pytest.mark.parametrize('first', TYPED, ids=lambda t: type(t[1]).__name__)
@pytest.mark.parametrize('second', TYPED, ids=lambda t: type(t[1]).__name__)
def test_a_later_file_wins_over_an_earlier_one_in_every_pair_of_types(first, second):
    result = given(params_file([f'publish_tf: {first[0]}']),
                   params_file([f'publish_tf: {second[0]}']))['publish_tf']
    assert type(result) is type(second[1]) and result == second[1]


def test_a_rule_after_a_file_wins_and_a_file_after_a_rule_wins():
    defaults = params_file(['tf_rate: 20.0', 'publish_tf: true'])
    assert given(defaults, 'tf_rate:=abc') == {'tf_rate': 'abc', 'publish_tf': True}
    assert given('tf_rate:=abc', defaults) == {'tf_rate': 20.0, 'publish_tf': True}
    assert given(defaults, params_file(['publish_tf: "false"']))['publish_tf'] == 'false'


def test_a_named_block_after_a_wildcard_block_wins_and_the_reverse():
    wildcard = params_file(['tf_rate: 1.0'])
    named = params_file(['tf_rate: 2.0'], node='orientation_node')
    assert given(wildcard + named) == {'tf_rate': 2.0}
    assert given(named + wildcard) == {'tf_rate': 1.0}
    # a -p rule is for every node (/**) and counts where it stands
    assert given(wildcard + named, 'tf_rate:=3.0') == {'tf_rate': 3.0}


def test_a_key_repeated_in_one_file_keeps_its_last_value_whatever_its_type():
    assert given(params_file(['tf_rate: 5.0', 'tf_rate: abc'])) == {'tf_rate': 'abc'}
    assert given(params_file(['tf_rate: abc', 'tf_rate: 5.0'])) == {'tf_rate': 5.0}
    # a nested name and a dotted one are the same parameter, in the order written
    nested = params_file(['initial_pose:', '  position: [1.0, 0.0, 0.0]',
                          'initial_pose.position: [2.0, 0.0, 0.0]',
                          'initial_pose: {position: [3.0, 0.0, 0.0]}'])
    assert given(nested) == {'initial_pose.position': [3.0, 0.0, 0.0]}


def test_blocks_and_rules_for_other_nodes_do_not_count():
    text = (params_file(['tf_rate: 1.0'], node='other_node')
            + params_file(['frame_id: map'], node='/robot/orientation_node')
            + '/robot:\n  orientation_node:\n    ros__parameters:\n      frame_id: odom\n')
    assert given(text, 'other_node:qos_depth:=3') == {}
    assert given(text, 'orientation_node:qos_depth:=3') == {'qos_depth': 3}
    assert given(text, fqn='/robot/orientation_node') == {'frame_id': 'odom'}


@pytest.mark.parametrize('pattern,fqn,matches', [
    ('/**', '/orientation_node', True), ('/**', '/a/b/orientation_node', True),
    ('/*', '/orientation_node', True), ('/*', '/robot/orientation_node', False),
    ('orientation_node', '/orientation_node', True),
    ('/orientation_node', '/orientation_node', True),
    ('orientation_node', '/robot/orientation_node', False),
    ('/robot/*', '/robot/orientation_node', True),
    ('/*/orientation_node', '/r/orientation_node', True),
    ('/robot/**', '/robot/orientation_node', True), ('other', '/orientation_node', False),
    ('/orientation', '/orientation_node', False),
    ('/orientation_node/x', '/orientation_node', False),
    ('/(', '/orientation_node', False),   # not a name rcl accepts: no match, no error
])
def test_node_names_match_as_rclpy_matches_them(pattern, fqn, matches):
    assert node_name_matches(pattern, fqn) is matches


def test_a_file_reads_lists_namespaces_and_empty_documents():
    assert file_entries('') == [] == file_entries(b'')
    utf16 = '/**:\n  ros__parameters:\n    frame_id: π\n'.encode('utf-16')
    assert file_entries(utf16) == [('/**', 'frame_id', 'π')]
    text = ('/robot:\n  orientation_node:\n    ros__parameters:\n      a: [1.0, 2.0]\n'
            '      b: []\n      c: {d: [x, "5"]}\n---\n/**:\n  ros__parameters:\n    e: 1\n')
    assert file_entries(text) == [('/robot/orientation_node', 'a', [1.0, 2.0]),
                                  ('/robot/orientation_node', 'b', []),
                                  ('/robot/orientation_node', 'c.d', ['x', '5']),
                                  ('/**', 'e', 1)]


def test_a_rule_reads_its_node_its_name_and_its_value():
    assert rule_entries('tf_rate:=5.0') == [('/**', 'tf_rate', 5.0)]
    assert rule_entries('orientation_node:frame_id:=a:=b') == [
        ('orientation_node', 'frame_id', 'a:=b')]
    assert rule_entries("frame_id:='5'") == [('/**', 'frame_id', '5')]
    assert rule_entries('p:=[1.0, 2.0]') == [('/**', 'p', [1.0, 2.0])]
    with pytest.raises(ValueError) as info:
        rule_entries('p:={a: 1}')
    assert str(info.value) == 'a parameter value is a value or a list of values, not a mapping'


#: (text, what rcl reads) — rcl_yaml_param_parser's rules, not YAML 1.1's
SPELLINGS = [
    ('y', True), ('n', False), ('Yes', True), ('OFF', False), ('tRue', 'tRue'),
    ('null', 'null'), ('~', '~'), ('5', 5), ('+5', 5), ('-0', 0), ('010', 8), ('08', 8.0),
    ('0x10', 16), ('-0x10', -16), ('0X1F', 31), ('-19', -19), ('! 5', 5), ('! y', True),
    ('!!int y', True), ('|2-\n   7', 7),
    ('|2-\n   7.5', 7.5), ('9223372036854775807', 2 ** 63 - 1),
    ('-9223372036854775808', -2 ** 63), ('9223372036854775808', 2.0 ** 63),
    ('-9223372036854775809', -2.0 ** 63), ('0o17', '0o17'), ('0b1', '0b1'), ('1_000', '1_000'),
    ('1:30', '1:30'), ('99999999999999999999', 1e20), ('1e5', 1e5), ('1E+5', 1e5),
    ('1.', 1.0), ('.5', 0.5), ('12e', '12e'), ('0x', '0x'), ('0x1p3', 8.0), ('0x.8', 0.5),
    ('0x1p99999', '0x1p99999'), ('0x1p-1074', 5e-324), ('1e999', '1e999'),
    ('1e-400', '1e-400'), ('4e-320', '4e-320'), ('0e5', 0.0), ('-0.0', -0.0),
    ('2.2250738585072014e-308', 2.2250738585072014e-308),
    ('inf', math.inf), ('Infinity', math.inf), ('-.inf', -math.inf), ('.Inf', math.inf),
    ('.NaN', math.nan), ('nan(1)', math.nan), ('abc', 'abc'), ("'5'", '5'),
    ('"true"', 'true'), ('!!str 5', '5'), ('!!float 5', 5), ('|-\n 5', 5),
    ('[y, n]', [True, False]), ('[1, 2]', [1, 2]), ("['a', b]", ['a', 'b']),
]


def same(a, b):
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(map(same, a, b))
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return type(a) is type(b) and a == b and str(a) == str(b)   # -0.0 is not 0.0


@pytest.mark.parametrize('text,value', SPELLINGS, ids=[t for t, _ in SPELLINGS])
def test_a_value_is_typed_as_rcl_types_it(text, value):
    (_, _, read), = rule_entries(f'p:={text}')
    assert same(read, value), read
    (_, _, read), = file_entries(params_file([f'p: {text}'.replace('\n', '\n    ')]))
    assert same(read, value), read


def test_the_typing_is_rcls_own(ros_context):
    """Each spelling through rcl itself: rclpy declares what rcl read (one source, one type)."""
    import rclpy
    from rclpy.node import Node
    nodes = []
    try:
        for i, (text, value) in enumerate(SPELLINGS):
            node = Node(f'typing_{i}', cli_args=['--ros-args', '-p', f'p:={text}'],
                        automatically_declare_parameters_from_overrides=True,
                        start_parameter_services=False)
            nodes.append(node)
            read = node.get_parameter('p').value
            read = read.tolist() if hasattr(read, 'tolist') else read
            assert same(read, value), (text, read)
    finally:
        for node in nodes:
            node.destroy_node()
    assert rclpy.ok()


def test_an_empty_list_is_an_empty_list_where_rcl_gives_no_value():
    # rcl leaves a parameter given as [] without any value (rclpy: NOT_SET), so a later
    # -p streams:=[] did not undo an earlier streams: [imu0]; here it does
    assert given(params_file(['streams: [imu0]']), 'streams:=[]') == {'streams': []}


def test_text_a_file_cannot_hold_is_refused():
    import yaml
    with pytest.raises(yaml.YAMLError):
        file_entries('/**: [unclosed\n')
    with pytest.raises(ValueError, match='^a parameter value is a value or a list of values'):
        file_entries(params_file(['p: [{a: 1}]']))


@pytest.mark.parametrize('current,value,result', [
    (5.0, 5.0, True), (5.0, 5, False), (5, 5.0, False), (True, 1, False), ('a', 'a', True),
    ([], [], True), ([], (), True), (['a'], ['a'], True), (['a'], ['b'], False),
    ([0.0, 1.0], (0.0, 1.0), True), ([0.0, 1.0], [0, 1], False), ([0.0], [0.0, 0.0], False),
    ([], 'a', False), ('a', ['a'], False), ([True], [1], False),
    # ros2 param load reads 1e-06 back as the string '1e-06'
    (1e-06, '1e-06', True), (1e-06, '1e-05', False), (1e-06, '1.0e-06', False),
    ('1e-06', 1e-06, False),
])
def test_unchanged_is_same_type_and_value_and_any_empty_list(current, value, result):
    import array
    assert unchanged(current, value) is result
    if isinstance(value, list) and value and all(isinstance(v, float) for v in value):
        assert unchanged(current, array.array('d', value)) is result
