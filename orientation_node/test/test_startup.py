"""
The start-up rules without DDS: the security decision, the reasons, the unknown names.

The node process itself (one line, exit 1, each case in its own process) is tested in
test_node_startup.py; here each rule is checked directly, on both sides.
"""

import os

import pytest

from orientation_node.ros import startup
from orientation_node.ros.startup import StartupError
import pages


@pytest.mark.parametrize('value', ['True', 'TRUE', '1', 'yes', 'on', ' true', 'Enabled'])
def test_values_meant_as_on_are_refused_naming_the_rcl_rule(value):
    with pytest.raises(StartupError) as caught:
        startup.security_enabled({'ROS_SECURITY_ENABLE': value})
    text = str(caught.value)
    assert text.startswith(f'ROS_SECURITY_ENABLE is {value!r}, but rcl enables DDS security '
                           "only when it is exactly 'true'"), text


def test_exactly_true_is_on_and_other_values_are_off():
    assert startup.security_enabled({'ROS_SECURITY_ENABLE': 'true'}) is True
    for value in ('', 'false', 'False', '0', 'no', 'off'):
        assert startup.security_enabled({'ROS_SECURITY_ENABLE': value}) is False, value
    assert startup.security_enabled({}) is False


def test_fail_closed_makes_rcl_enforce():
    environ = {'ROS_SECURITY_STRATEGY': 'Permissive'}
    startup.fail_closed(environ)
    assert environ == {'ROS_SECURITY_STRATEGY': 'Enforce'}


@pytest.mark.parametrize('value,secured,strategy', [
    ('true', True, 'Enforce'), ('', False, 'Permissive'), ('false', False, 'Permissive')])
def test_decide_security_is_on_exactly_as_rcl_and_then_fails_closed(value, secured, strategy):
    environ = {'ROS_SECURITY_ENABLE': value, 'ROS_SECURITY_STRATEGY': 'Permissive'}
    assert startup.decide_security(environ) is secured
    assert environ['ROS_SECURITY_STRATEGY'] == strategy


def test_decide_security_refuses_a_value_meant_as_on_and_changes_nothing():
    environ = {'ROS_SECURITY_ENABLE': 'True'}
    with pytest.raises(StartupError, match="ROS_SECURITY_ENABLE is 'True'"):
        startup.decide_security(environ)
    assert environ == {'ROS_SECURITY_ENABLE': 'True'}


def test_a_tool_is_told_the_nodes_reason_with_the_tools_way_to_its_enclave(tmp_path):
    keystore = tmp_path / 'keystore'
    (keystore / 'enclaves').mkdir(parents=True)
    environ = {'ROS_SECURITY_KEYSTORE': str(keystore)}
    rcl = RuntimeError(f"failed to initialize rcl: SECURITY ERROR: directory '{keystore}/"
                       "enclaves/arm' does not exist., at /p/src/rcl/security.c:202")
    assert startup.tool_failure(environ, True, rcl) == startup.security_failure(
        environ, rcl).replace('--ros-args --enclave <enclave>',
                              'ROS_SECURITY_ENCLAVE_OVERRIDE=<enclave>')
    dds = RuntimeError("error creating node: This Fast DDS version doesn't have the security "
                       'libraries')
    assert startup.tool_failure(environ, True, dds, created=True) == (
        startup.security_failure(environ, dds, middleware=True))
    domain = RuntimeError('failed to initialize rcl: ROS_DOMAIN_ID is not an integral number')
    assert startup.tool_failure({}, False, domain) == (
        'rcl refused the environment: ROS_DOMAIN_ID is not an integral number')
    assert startup.tool_failure({}, False, dds, created=True) == (
        "rcl could not create the node: error creating node: This Fast DDS version doesn't "
        'have the security libraries')


def test_security_failure_names_the_keystore_problem(tmp_path):
    error = RuntimeError('failed to initialize rcl: error not set, at /x/security.c:202')
    head = 'DDS security is on (ROS_SECURITY_ENABLE=true) but '
    assert startup.security_failure({}, error).startswith(
        head + 'ROS_SECURITY_KEYSTORE is not set')
    missing = str(tmp_path / 'missing')
    assert startup.security_failure({'ROS_SECURITY_KEYSTORE': missing}, error) == (
        head + f"ROS_SECURITY_KEYSTORE {missing!r} is not a directory (create one with "
        f"'ros2 security create_keystore {missing}')")
    keystore = tmp_path / 'keystore'
    keystore.mkdir()
    environ = {'ROS_SECURITY_KEYSTORE': str(keystore)}
    assert startup.security_failure(environ, error) == (
        head + f"the keystore {str(keystore)!r} has no enclaves/ folder, so it is not a "
        f"keystore (create one with 'ros2 security create_keystore {keystore}')")
    (keystore / 'enclaves').mkdir()
    rcl = RuntimeError(f"failed to initialize rcl: SECURITY ERROR: directory '{keystore}/"
                       "enclaves/orientation_node' does not exist., at /p/src/rcl/security.c:202")
    assert startup.security_failure(environ, rcl) == (
        head + f"rcl refused the keystore {str(keystore)!r}: SECURITY ERROR: directory "
        f"'{keystore}/enclaves/orientation_node' does not exist (an enclave is made with "
        f"'ros2 security create_enclave {keystore} <enclave>' and chosen with --ros-args "
        '--enclave <enclave>)')
    dds = RuntimeError("error creating node: This Fast DDS version doesn't have the security "
                       'libraries')
    assert startup.security_failure(environ, dds, middleware=True) == (
        head + f'the middleware could not create a secure participant with the keystore '
        f"{str(keystore)!r}: error creating node: This Fast DDS version doesn't have the "
        'security libraries')


def test_rcl_text_is_the_first_line_without_source_locations():
    error = RuntimeError("failed to initialize rcl: Couldn't parse params file: 'x'. Error: "
                         'bad\n, at /project/src/parse.c:841, at /project/src/rcl/arguments.c:415')
    assert startup.rcl_text(error) == "Couldn't parse params file: 'x'. Error: bad"
    assert startup.rcl_text(RuntimeError('')) == "RuntimeError('')"


RULES = [
    ('frame_id:=', '-p frame_id:= gives frame_id no value (a rule is name:=value; an empty '
                   "string is written -p frame_id:=\"''\")"),
    ('composition=moving', "-p composition=moving is not a parameter rule: it is name:=value, "
                           "with ':=' between the name and the value"),
    (':=3', '-p :=3 names no parameter (a rule is name:=value)'),
    ('a:=[1,', "-p a:=[1,: the value '[1,' is not YAML"),
]


@pytest.mark.parametrize('rule,reason', RULES)
def test_a_bad_p_rule_is_named(rule, reason):
    error = RuntimeError("failed to initialize rcl: Couldn't parse parameter override rule")
    args = ['prog', '--ros-args', '-p', 'qos_depth:=3', '-p', rule]
    assert startup.init_failure(args, {}, False, error) == reason
    # rcl reads the command line before the keystore: the rule is named, security or not
    assert startup.init_failure(args, {'ROS_SECURITY_ENABLE': 'true'}, True, error) == reason


def test_ros_arguments_rcl_does_not_know_are_named():
    error = RuntimeError("['--foo', 'bar']")   # rcl's UnknownROSArgsError: the list alone
    args = ['prog', '--ros-args', '--foo', 'bar', '-p', 'qos_depth:=3']
    reason = ("unknown ROS arguments '--foo', 'bar' after --ros-args (ROS arguments are -p "
              "name:=value, --params-file FILE, -r from:=to, --log-level LEVEL, --enclave "
              "ENCLAVE; '--' ends them)")
    assert startup.init_failure(args, {}, False, error) == reason
    # rcl reads the command line before the keystore
    assert startup.init_failure(args, {'ROS_SECURITY_ENABLE': 'true'}, True, error) == reason
    assert startup.init_failure(['prog', '--ros-args', '--foo'], {}, False,
                                RuntimeError("['--foo']")).startswith(
        "unknown ROS argument '--foo' after --ros-args (")
    # a list of what the user did not give is not taken for it
    assert startup.init_failure(['prog', '--ros-args'], {}, False, RuntimeError("['x']")) == (
        "rcl refused the command line: ['x']")


def test_p_rules_outside_ros_args_are_not_rcls():
    error = RuntimeError('failed to initialize rcl: something else')
    args = ['prog', '-p', 'a=b', '--ros-args', '--', '-p', 'c=d']
    assert startup.init_failure(args, {}, False, error) == (
        'rcl refused the command line: something else')
    # with security on and a sound command line, the keystore is what rcl refused
    assert startup.init_failure(args, {}, True, error) == startup.security_failure({}, error)
    assert startup.init_failure(['prog', '--ros-args', '-p'], {}, False, error) == (
        '-p is not followed by a name:=value rule')


def test_the_word_after_a_log_file_flag_is_its_value():
    # rcl takes the word after --log-file-name as the file name, even one reading as a flag
    error = RuntimeError('failed to initialize rcl: something else')
    args = ['prog', '--ros-args', '--log-file-name', '-p', '-p', 'a:=1']
    assert startup.init_failure(args, {}, False, error) == (
        'rcl refused the command line: something else')
    for flag in ('--log-file-name', '--log-config-file'):
        assert startup.init_failure(['prog', '--ros-args', flag], {}, False, error) == (
            f'{flag} is not followed by a file name')


def test_an_environment_rcl_refuses_is_named_as_such():
    error = RuntimeError('failed to initialize rcl: ROS_DOMAIN_ID is not an integral number, '
                         'at /project/src/rcl/domain_id.c:49')
    args = ['prog', '--ros-args', '-p', 'qos_depth:=3']
    assert startup.init_failure(args, {}, False, error, environment=True) == (
        'rcl refused the environment: ROS_DOMAIN_ID is not an integral number')
    # a bad rule is still named first: rcl reads the command line first
    assert startup.init_failure(args + ['-p', 'a=b'], {}, False, error, environment=True) == (
        "-p a=b is not a parameter rule: it is name:=value, with ':=' between the name and "
        'the value')


def test_a_bad_params_file_is_named(tmp_path):
    error = RuntimeError("failed to initialize rcl: Couldn't parse params file")

    def reason(path):
        return startup.init_failure(['prog', '--ros-args', '--params-file', str(path)], {},
                                    False, error)

    assert reason(tmp_path / 'none.yaml') == (
        f"--params-file {str(tmp_path / 'none.yaml')!r} does not exist")
    assert reason(tmp_path) == f'--params-file {str(tmp_path)!r} is not a file'
    bad = tmp_path / 'bad.yaml'
    bad.write_text('/**:\n  ros__parameters:\n    a: [1\n')
    assert reason(bad) == (f"--params-file {str(bad)!r} is not YAML: expected ',' or ']', but "
                           "got '<stream end>' (line 4)")
    flat = tmp_path / 'flat.yaml'
    flat.write_text('composition: moving\n')
    assert reason(flat) == (f'--params-file {str(flat)!r} is not a ROS parameters file: it must '
                            "map node names (or '/**') to 'ros__parameters:'")
    binary = tmp_path / 'binary.yaml'
    binary.write_bytes(b'\xff\xfe\x00')
    assert reason(binary).startswith(f'--params-file {str(binary)!r} cannot be read: ')
    good = tmp_path / 'good.yaml'
    good.write_text('/**:\n  ros__parameters:\n    a: 1\n')
    assert reason(good) == "rcl refused the command line: Couldn't parse params file"
    # files rcl accepts too: node names under namespaces (arm: orientation_node:), empty
    nested = tmp_path / 'nested.yaml'
    nested.write_text('arm:\n  orientation_node:\n    ros__parameters:\n      a: 1\n'
                      '/**:\n  ros__parameters:\n    b: 2\n')
    assert reason(nested) == "rcl refused the command line: Couldn't parse params file"
    empty = tmp_path / 'empty.yaml'
    empty.write_text('')
    assert reason(empty) == "rcl refused the command line: Couldn't parse params file"
    deep = tmp_path / 'deep.yaml'
    deep.write_text('arm:\n  orientation_node:\n    composition: moving\n')
    assert reason(deep) == (f'--params-file {str(deep)!r} is not a ROS parameters file: it must '
                            "map node names (or '/**') to 'ros__parameters:'")
    assert startup.init_failure(['prog', '--ros-args', '--params-file'], {}, False,
                                error) == '--params-file is not followed by a file'


def test_unknown_parameters_are_named_with_the_closest_known_name():
    known = ['composition', 'frame_id', 'child_frame_id', 'use_sim_time', 'tf_rate']
    assert startup.unknown_parameters(['composition', 'use_sim_time'], known) == ''
    assert startup.unknown_parameters(['tf_rat', 'compositon', 'zzzz', 'frame_id'], known) == (
        "ignored parameters this node does not have: 'compositon' (did you mean "
        "'composition'?), 'tf_rat' (did you mean 'tf_rate'?), 'zzzz'")


def test_held_stderr_writes_out_what_was_held(capfd):
    with startup.held_stderr():
        os.write(2, b'from rcl\n')
        assert capfd.readouterr().err == ''
    assert capfd.readouterr().err == 'from rcl\n'


def test_held_stderr_drops_rcls_lines_when_the_start_is_refused(capfd):
    with pytest.raises(StartupError):
        with startup.held_stderr():
            os.write(2, b'[ERROR] [rcl]: Failed to parse global arguments\n')
            raise StartupError('reason')
    assert capfd.readouterr().err == ''
    os.write(2, b'after\n')     # fd 2 is back
    assert capfd.readouterr().err == 'after\n'


def test_held_stderr_writes_out_before_any_other_error(capfd):
    with pytest.raises(KeyError):
        with startup.held_stderr():
            os.write(2, b'context\n')
            raise KeyError('bug')
    assert capfd.readouterr().err == 'context\n'


_RANGE = ('but DDS maps a domain to UDP ports only up to 232: choose a domain from 0 to 232 '
          '(0 to 101 keeps clear of the ephemeral ports on Linux)')


@pytest.mark.parametrize('value, domain, text', [
    ('233', 233, 'ROS_DOMAIN_ID is 233, '),
    (' 300', 300, 'ROS_DOMAIN_ID is 300, '),
    ('18446744073709551614', 2 ** 64 - 2, 'ROS_DOMAIN_ID is 18446744073709551614, '),
    # rcl reads it as C's strtoul does: the domain it read is named beside the value
    ('0x100', 256, 'ROS_DOMAIN_ID is 0x100 (rcl reads domain 256), '),
    ('300abc', 300, 'ROS_DOMAIN_ID is 300abc (rcl reads domain 300), '),
    ('-5', 2 ** 64 - 5, 'ROS_DOMAIN_ID is -5 (rcl reads domain 18446744073709551611), '),
])
def test_a_domain_dds_cannot_map_to_ports_is_refused(value, domain, text):
    with pytest.raises(startup.StartupError) as caught:
        startup.check_domain({'ROS_DOMAIN_ID': value}, domain)
    assert str(caught.value) == text + _RANGE


@pytest.mark.parametrize('environ, domain', [
    ({}, 0), ({'ROS_DOMAIN_ID': '232'}, 232), ({'ROS_DOMAIN_ID': '0300'}, 192),
    # what rcl reads as "no domain given" is the default domain
    ({'ROS_DOMAIN_ID': '-1'}, 2 ** 64 - 1),
    # a middleware without DDS ports
    ({'ROS_DOMAIN_ID': '300', 'RMW_IMPLEMENTATION': 'rmw_zenoh_cpp'}, 300),
])
def test_a_domain_dds_can_use_or_that_is_not_dds_is_left_alone(environ, domain):
    assert startup.check_domain(environ, domain) is None


_REMAP = '(e.g. -r imu:=imu/data, or -r __ns:=/robot for the namespace)'
_LEVELS = 'one of debug, info, warn, error, fatal, unset, or logger:=level'


@pytest.mark.parametrize('ros_args,reason', [
    (['-r'], f'-r is not followed by a from:=to rule {_REMAP}'),
    (['--remap', 'imu'], "--remap imu is not a remap rule: it is from:=to, with ':=' between "
                         f'the name and its new name {_REMAP}'),
    (['-r', 'imu:='], f'-r imu:= gives imu no new name {_REMAP}'),
    (['-r', ':=imu'], f'-r :=imu names nothing to remap {_REMAP}'),
    (['-r', 'orientation_node::=imu'], f'-r orientation_node::=imu names nothing to remap '
                                       f'{_REMAP}'),
    (['--log-level'], f'--log-level is not followed by a level ({_LEVELS})'),
    (['--log-level', 'loud'], f'--log-level loud is not a log level: {_LEVELS}'),
    (['--log-level', 'rcl:=loud'], f"--log-level rcl:=loud: 'loud' is not a log level: "
                                   f'{_LEVELS}'),
    (['-e'], '-e is not followed by an enclave path (e.g. /orientation_node)'),
    (['--log-level', 'WARN', '--enclave'],
     '--enclave is not followed by an enclave path (e.g. /orientation_node)'),
])
def test_remap_log_level_and_enclave_arguments_are_named(ros_args, reason):
    error = RuntimeError("failed to initialize rcl: Couldn't parse it")
    assert startup.init_failure(['prog', '--ros-args', *ros_args], {}, False, error) == reason


#: What rcl says of each (rcl_validate_enclave_name, with security on or off).
_ENCLAVES = [
    ('bad', "--enclave bad: an enclave path must be absolute, it must lead with a '/' "
     '(--enclave /bad)', "context name must be absolute, it must lead with a '/'", 0),
    ('robot/arm', "--enclave robot/arm: an enclave path must be absolute, it must lead with "
     "a '/' (--enclave /robot/arm)", "context name must be absolute, it must lead with a '/'",
     0),
    ('/bad/', "--enclave /bad/: an enclave path must not end with a '/', unless only a '/' "
     '(--enclave /bad)', "context name must not end with a '/', unless only a '/'", 4),
    ('//x', "--enclave //x: an enclave path must not contain repeated '/' (--enclave /x)",
     "context name must not contain repeated '/'", 1),
    ('/a b', "--enclave '/a b': an enclave path must not contain characters other than "
     "alphanumerics, '_', or '/' (e.g. /orientation_node)",
     "context name must not contain characters other than alphanumerics, '_', or '/'", 2),
    ('/9a', '--enclave /9a: an enclave path must not have a token that starts with a number '
     '(e.g. /orientation_node)', 'context name must not have a token that starts with a number',
     1),
]


@pytest.mark.parametrize('enclave, reason, rcl, index', _ENCLAVES, ids=[e[0] for e in _ENCLAVES])
@pytest.mark.parametrize('flag', ['--enclave', '-e'])
@pytest.mark.parametrize('secured', [False, True])
def test_an_enclave_path_rcl_refuses_is_named(tmp_path, enclave, reason, rcl, index, flag,
                                              secured):
    # with security on rcl's refusal read as the keystore's ("rcl refused the keystore")
    error = RuntimeError(f"failed to initialize rcl: Enclave name is not valid: '{rcl}'. "
                         f'Invalid index: {index}, at /p/src/rcl/arguments.c:1')
    (tmp_path / 'enclaves').mkdir()
    environ = {'ROS_SECURITY_KEYSTORE': str(tmp_path)} if secured else {}
    assert startup.init_failure(['prog', '--ros-args', flag, enclave], environ, secured,
                                error) == reason.replace('--enclave', flag)


@pytest.mark.parametrize('ros_args', [
    ['-r', 'imu:=imu/data'], ['-r', 'orientation_node:imu:=data'], ['-r', '__ns:=/robot'],
    ['--log-level', 'debug'], ['--log-level', 'WARN'], ['--log-level', 'rcl:=Unset'],
    ['--enclave', '/orientation_node'], ['--enclave', '/'], ['-e', '/robot_1/arm_2'],
    ['--enclave', '/' + 'a' * 250],   # longer than a namespace may be: rcl decides
])
def test_arguments_rcl_accepts_leave_rcls_reason(ros_args):
    error = RuntimeError('failed to initialize rcl: something else')
    assert startup.init_failure(['prog', '--ros-args', *ros_args], {}, False, error) == (
        'rcl refused the command line: something else')


@pytest.mark.parametrize('rule,example', [
    ('__ns:=arm', '-r __ns:=/arm'),
    ('orientation_node:__ns:=arm', '-r orientation_node:__ns:=/arm'),   # the node's rule
    ('__ns:=arm/', '-r __ns:=/arm'),                # not /arm/, which ROS refuses
    ('__ns:=~/arm', 'e.g. -r __ns:=/robot'),        # /~/arm is no namespace either
    ('__ns:=ar#m', 'e.g. -r __ns:=/robot'),
])
def test_a_relative_namespace_is_named(rule, example):
    # rcl's error is only "Expected lexeme type 19, got 18": the letters are all allowed
    error = RuntimeError(f"failed to initialize rcl: Couldn't parse remap rule: '-r {rule}'. "
                         'Error: Expected lexeme type 19, got 18 at index 6')
    assert startup.init_failure(['prog', '--ros-args', '-r', rule], {}, False, error) == (
        f"-r {rule} is not a remap rule rcl can read: a namespace starts with '/' "
        f'({example})')


@pytest.mark.parametrize('rule,reason', [
    ('__ns:=/arm/', "a namespace ROS accepts: namespace must not end with a '/', unless only "
                    "a '/'"),
    ('wrist:__ns:=/1arm', 'a namespace ROS accepts: namespace must not have a token that '
                          'starts with a number'),
    ('__node:=1x', 'a node name ROS accepts: node name must not start with a number'),
    ('--remap', None),
])
def test_a_namespace_or_name_rclpy_refuses_is_named(rule, reason):
    args = ['prog', '--ros-args', '-r', 'imu:=x', '-r', rule]
    if reason is None:     # a flag without a rule names nothing
        assert startup.node_name_failure(args) == ''
        return
    assert startup.node_name_failure(args) == f'-r {rule} is not {reason}'
    # rcl reads /arm/ and refuses 1x before the node exists: named the same way
    error = RuntimeError(f"failed to initialize rcl: Couldn't parse remap rule: '-r {rule}'.")
    assert startup.init_failure(args, {}, False, error) == f'-r {rule} is not {reason}'


@pytest.mark.parametrize('rule', ['__ns:=/arm', '__node:=wrist', 'imu:=1imu', '__ns:=arm'])
def test_a_namespace_and_name_ros_accepts_are_not_named(rule):
    # (a relative namespace is rcl's to refuse, when it reads the command line)
    assert startup.node_name_failure(['prog', '--ros-args', '-r', rule]) == ''


def test_a_name_too_long_for_a_service_is_one_line():
    from rclpy.exceptions import InvalidServiceNameException
    error = InvalidServiceNameException('/' + 'a' * 250 + '/reset', "topic length should not "
                                        "exceed '255U - 8U'", 0)
    assert startup.name_refusal(error) == (
        "Invalid service name: topic length should not exceed '255U - 8U', made from the "
        "node's namespace and name (shorten -r __ns:= or -r __node:=)")


def test_a_remap_rule_rcl_cannot_read_is_named():
    error = RuntimeError("failed to initialize rcl: Couldn't parse remap rule: '-r foo:=ba#r'. "
                         'Error: Expected lexeme type (19) not found, search ended at index 7')
    assert startup.init_failure(['prog', '--ros-args', '-r', 'foo:=ba#r'], {}, False, error) == (
        "-r foo:=ba#r is not a remap rule rcl can read: a name is made of letters, digits, "
        f"'_', '/', '~' and '{{}}' {_REMAP}")


def test_readme_quotes_the_relative_enclave_reason():
    readme = pages.everything()
    enclave, reason, rcl, index = _ENCLAVES[0]
    error = RuntimeError(f"Enclave name is not valid: '{rcl}'. Invalid index: {index}")
    assert startup.init_failure(['--ros-args', '--enclave', enclave], {}, False, error) == reason
    assert f'`{reason}`' in ' '.join(readme.split())


def test_the_enclave_reasons_the_pages_show_are_the_nodes():
    # deployment.md's block: one `cannot start` line per kind of bad path, each rclpy's words
    shown = [line for line in pages.everything().splitlines()
             if line.startswith('[orientation_node] cannot start: --enclave ')]
    reasons = {}
    for enclave, reason, rcl, index in _ENCLAVES:
        error = RuntimeError(f"Enclave name is not valid: '{rcl}'. Invalid index: {index}")
        assert startup.init_failure(['--ros-args', '--enclave', enclave], {}, False,
                                    error) == reason
        reasons[reason] = enclave
    assert len(shown) >= 5
    for line in shown:
        assert line.removeprefix('[orientation_node] cannot start: ') in reasons, line
