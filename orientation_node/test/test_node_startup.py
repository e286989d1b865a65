"""
Start-up of the real node process: one line and exit 1 when it cannot go on, never a traceback.

Each refused start runs the installed executable in its own process (as
test_node_graph.py does) with stderr apart from stdout, and checks that stderr is
exactly ``[orientation_node] cannot start: <reason>``. The security cases are real
here although this Fast DDS has no DDS Security: rcl checks the keystore and the
enclave before the middleware. (That exactly ``true`` starts the node secured where
the middleware supports it is not tested: no security-capable middleware is installed
here; see docs/deployment.md, "Security (SROS2)".)
Then what a start accepts: unknown parameters are named in one warning, and the
rules refused at start are refused at run time too.
"""

import inspect
import os
import signal
import subprocess

import pytest
from tf2_msgs.msg import TFMessage

from ros_harness import default_params_file, executable, NodeProcess
import pages

PREFIX = '[orientation_node] cannot start: '
FILES = ('identity_ca.cert.pem', 'cert.pem', 'key.pem', 'permissions_ca.cert.pem',
         'governance.p7s', 'permissions.p7s')


def start(*ros_args, env=None, params_file=None):
    """Run the node with ``ros_args`` and return (exit code, stdout, stderr)."""
    proc = subprocess.Popen([executable(), '--ros-args', '--params-file',
                             params_file or default_params_file(), *ros_args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            stdin=subprocess.DEVNULL, env=env)
    try:
        out, err = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate(5)
        raise AssertionError(f'the node did not stop:\n{out}\n{err}')
    return proc.returncode, out, err


def assert_refused(result, reason):
    """Exit 1 and exactly one line on stderr, the reason given; nothing else anywhere."""
    code, out, err = result
    assert code == 1, (out, err)
    assert err == f'{PREFIX}{reason}\n', (out, err)
    assert out == ''


def security_env(keystore, **values):
    """Return the environment with DDS security on and ``keystore``."""
    env = dict(os.environ, ROS_SECURITY_ENABLE='true', ROS_SECURITY_KEYSTORE=str(keystore))
    env.pop('ROS_SECURITY_STRATEGY', None)
    env.update(values)
    return env


@pytest.fixture
def keystore(tmp_path):
    """Return a keystore with the enclave /orientation_node (files, not real certificates)."""
    enclave = tmp_path / 'keystore' / 'enclaves' / 'orientation_node'
    enclave.mkdir(parents=True)
    for name in FILES:
        (enclave / name).write_text('not a certificate\n')
    return tmp_path / 'keystore'


# ---------------------------------------------------------------- the command line

def test_missing_params_file(tmp_path):
    path = str(tmp_path / 'nowhere.yaml')
    assert_refused(start(params_file=path), f'--params-file {path!r} does not exist')


def test_params_file_that_is_not_yaml(tmp_path):
    path = tmp_path / 'broken.yaml'
    path.write_text('/**:\n  ros__parameters:\n    composition: [fixed\n')
    assert_refused(start(params_file=str(path)),
                   f"--params-file {str(path)!r} is not YAML: expected ',' or ']', but got "
                   "'<stream end>' (line 4)")


def test_p_rule_without_a_value():
    assert_refused(start('-p', 'frame_id:='),
                   '-p frame_id:= gives frame_id no value (a rule is name:=value; an empty '
                   "string is written -p frame_id:=\"''\")")


def test_p_rule_with_equals_instead_of_colon_equals():
    assert_refused(start('-p', 'composition=moving'),
                   "-p composition=moving is not a parameter rule: it is name:=value, with "
                   "':=' between the name and the value")


def test_a_ros_argument_rcl_does_not_know():
    assert_refused(start('--foo'),
                   "unknown ROS argument '--foo' after --ros-args (ROS arguments are -p "
                   "name:=value, --params-file FILE, -r from:=to, --log-level LEVEL, --enclave "
                   "ENCLAVE; '--' ends them)")


@pytest.mark.parametrize('ros_args,reason', [
    (['-r', 'imu'], "-r imu is not a remap rule: it is from:=to, with ':=' between the name and "
                    'its new name (e.g. -r imu:=imu/data, or -r __ns:=/robot for the namespace)'),
    (['-r', 'imu:=im#u'], "-r imu:=im#u is not a remap rule rcl can read: a name is made of "
                          "letters, digits, '_', '/', '~' and '{}' (e.g. -r imu:=imu/data, or "
                          '-r __ns:=/robot for the namespace)'),
    (['-r', '__ns:=arm'], "-r __ns:=arm is not a remap rule rcl can read: a namespace starts "
                          "with '/' (-r __ns:=/arm)"),
    (['-r', '__ns:=/arm/'], "-r __ns:=/arm/ is not a namespace ROS accepts: namespace must "
                            "not end with a '/', unless only a '/'"),    # rcl reads it
    (['-r', '__node:=' + 'a' * 222], "Invalid service name: topic length should not exceed "
                                     "'255U - 8U', made from the node's namespace and name "
                                     '(shorten -r __ns:= or -r __node:=)'),
    (['-r', '__node:=' + 'a' * 230], 'rcl could not create the node: Failed to initialize type '
                                     'description service: Failed to construct '
                                     '~/get_type_description service name'),
    (['--log-level', 'loud'], '--log-level loud is not a log level: one of debug, info, warn, '
                              'error, fatal, unset, or logger:=level'),
    (['--enclave'], '--enclave is not followed by an enclave path (e.g. /orientation_node)'),
    (['--enclave', 'bad'], "--enclave bad: an enclave path must be absolute, it must lead with "
                           "a '/' (--enclave /bad)"),
])
def test_remap_log_level_and_enclave_arguments_rcl_refuses(ros_args, reason):
    assert_refused(start(*ros_args), reason)


def test_an_environment_rcl_refuses_is_not_blamed_on_the_command_line():
    env = dict(os.environ, ROS_DOMAIN_ID='abc')
    assert_refused(start('-p', 'composition:=moving', env=env),
                   'rcl refused the environment: ROS_DOMAIN_ID is not an integral number')


def test_a_domain_dds_cannot_map_to_ports_is_one_line():
    # Fast DDS ends the process with its own lines when it creates the participant
    env = dict(os.environ, ROS_DOMAIN_ID='300')
    assert_refused(start(env=env),
                   'ROS_DOMAIN_ID is 300, but DDS maps a domain to UDP ports only up to 232: '
                   'choose a domain from 0 to 232 (0 to 101 keeps clear of the ephemeral ports '
                   'on Linux)')


# ---------------------------------------------------------------- the values

@pytest.mark.parametrize('rules,reason', [
    (['composition:=diagonal'],
     "composition 'diagonal' is not one of 'fixed', 'moving', 'replace'"),
    (['frame_id:=orientation'],
     "frame_id 'orientation' must differ from child_frame_id (a transform from a frame to "
     'itself)'),
    (['frame_id:=/map', 'child_frame_id:=map'],
     "frame_id '/map' must not start with '/' (tf2 refuses such frame ids; write 'map')"),
    (['child_frame_id:=/base'],
     "child_frame_id '/base' must not start with '/' (tf2 refuses such frame ids; write "
     "'base')"),
    (['initial_pose.position:=[.nan,0.0,0.0]'],
     'initial_pose.position [nan, 0.0, 0.0] has a non-finite element nan'),
    (['initial_pose.position:=[0.0,-.inf,0.0]'],
     'initial_pose.position [0.0, -inf, 0.0] has a non-finite element -inf'),
    (['tf_rate:=20'],
     'tf_rate must be a floating-point number (with a decimal point, e.g. 1.0), got 20'),
    # declared by rclpy's Node, which refuses it in its own words
    (['use_sim_time:=5'], 'use_sim_time must be true or false, got 5'),
    (['use_sim_time:=yes please'], "use_sim_time must be true or false, got 'yes please'"),
], ids=lambda v: v if isinstance(v, str) else None)
def test_invalid_value_reads_as_the_reason_alone(rules, reason):
    args = [a for rule in rules for a in ('-p', rule)]
    assert_refused(start(*args), reason)


FLOATS = 'floating-point numbers (each with a decimal point, e.g. 0.0)'


@pytest.mark.parametrize('rules,reason', [
    (['streams:=imu0'], "streams must be a list of strings (e.g. [a, b]), got 'imu0'"),
    (['streams:=[imu0]', 'imu0.mount.rotation:=[1,0,0,0]'],
     f'imu0.mount.rotation must be a list of {FLOATS}, got [1, 0, 0, 0]'),
    (['streams:=[imu0]', 'imu0.mount.translation:=[0,0,1]'],
     f'imu0.mount.translation must be a list of 3 {FLOATS}, got [0, 0, 1]'),
    (['streams:=[imu0]', 'imu0.frame_id:=5'], 'imu0.frame_id must be a string, got 5'),
], ids=lambda v: v if isinstance(v, str) else None)
def test_stream_value_of_the_wrong_type_reads_as_the_node_parameters_do(rules, reason):
    args = [a for rule in rules for a in ('-p', rule)]
    assert_refused(start(*args), reason)


@pytest.mark.parametrize('rules,reason', [
    # a stream named and nothing else: what it needs, not that '' is no type
    (['streams:=[imu0]'], 'imu0.type, imu0.input, imu0.output and imu0.frame_id are required '
     "(not set, or empty); imu0.type is one of 'imu', 'magnetic_field', 'point_cloud2'"),
    (['streams:=[imu0]', 'imu0.type:=imu', 'imu0.input:=a', 'imu0.output:=b'],
     'imu0.frame_id is required (not set, or empty)'),
], ids=lambda v: v if isinstance(v, str) else None)
def test_a_stream_without_its_required_parameters_names_them(rules, reason):
    args = [a for rule in rules for a in ('-p', rule)]
    assert_refused(start(*args), reason)


def test_invalid_value_in_a_params_file(tmp_path):
    path = tmp_path / 'typo.yaml'
    path.write_text('/**:\n  ros__parameters:\n    frame_id: orientation\n')
    assert_refused(start(params_file=str(path)),
                   "frame_id 'orientation' must differ from child_frame_id (a transform from a "
                   'frame to itself)')


def test_streams_that_are_not_names_or_share_an_output_are_refused(tmp_path):
    assert_refused(start('-p', "streams:=['']"),
                   "streams entry '' is not a name (a letter, then letters, digits or _)")
    path = tmp_path / 'two.yaml'
    block = '{{type: imu, input: {}, output: {}, frame_id: base_link, preset: frd_to_flu}}'
    path.write_text('/**:\n  ros__parameters:\n    streams: [imu0, imu1]\n'
                    '    imu0: ' + block.format('a', 'imu/data') + '\n'
                    '    imu1: ' + block.format('b', '/imu/data') + '\n')
    assert_refused(start('--params-file', str(path)),
                   "imu1.output '/imu/data' and imu0.output 'imu/data' are the same topic, "
                   '/imu/data: each stream needs an output of its own')
    # a topic of the node's own, with another type (rcl refused it in its words)
    assert_refused(start('-p', 'streams:=[imu0]', '-p', 'imu0.type:=imu', '-p', 'imu0.input:=a',
                         '-p', 'imu0.output:=quaternion', '-p', 'imu0.frame_id:=base_link'),
                   "imu0.output 'quaternion' is the node's own topic /quaternion "
                   '(geometry_msgs/msg/Quaternion): a stream needs topics of its own')
    # and the ones it makes after its streams: the inputs' Euler angles, another Imu
    # stream's Euler angles, /diagnostics
    two = tmp_path / 'euler.yaml'
    two.write_text('/**:\n  ros__parameters:\n    streams: [imu0, imu1]\n'
                   '    imu0: ' + block.format('a', 'imu/data') + '\n'
                   '    imu1: ' + block.format('imu/data/euler', 'b') + '\n')
    assert_refused(start('--params-file', str(two)),
                   "imu1.input 'imu/data/euler' is the node's own topic /imu/data/euler "
                   '(geometry_msgs/msg/Vector3Stamped): a stream needs topics of its own')
    for topic, kind in (('euler', 'geometry_msgs/msg/Vector3Stamped'),
                        ('/diagnostics', 'diagnostic_msgs/msg/DiagnosticArray')):
        assert_refused(start('-p', 'streams:=[imu0]', '-p', 'imu0.type:=imu', '-p',
                             'imu0.input:=a', '-p', f'imu0.output:={topic}', '-p',
                             'imu0.frame_id:=base_link'),
                       f"imu0.output {topic!r} is the node's own topic /{topic.lstrip('/')} "
                       f'({kind}): a stream needs topics of its own')
    # sensor-streams.md shows both lines
    shown = pages.text('docs/sensor-streams.md').splitlines()
    assert (PREFIX + "streams entry '' is not a name (a letter, then letters, digits or _)"
            in shown)
    assert (PREFIX + "imu1.output '/imu/data' and imu0.output 'imu/data' are the same topic, "
            '/imu/data: each stream needs an output of its own') in shown


DOUBLE = 'a floating-point number (with a decimal point, e.g. 1.0)'


@pytest.mark.parametrize('later,reason', [
    # after the defaults file (as make run passes it), each of these was ignored: rcl
    # keeps one value per type and rclpy took the file's earlier bool, integer or double
    (['-p', 'tf_rate:=abc'], f"tf_rate must be {DOUBLE}, got 'abc'"),
    (['-p', 'publish_tf:=abc'], "publish_tf must be true or false, got 'abc'"),
    (['-p', 'publish_tf:=0.0'], 'publish_tf must be true or false, got 0.0'),
    (['-p', 'qos_depth:=abc'], "qos_depth must be an integer, got 'abc'"),
    ('publish_tf: "false"', "publish_tf must be true or false, got 'false'"),
    ('tf_rate: "5.0"', f"tf_rate must be {DOUBLE}, got '5.0'"),
    # declared by rclpy's Node from its own reading (the file's bool first)
    ('use_sim_time: false\n    use_sim_time: 5', 'use_sim_time must be true or false, got 5'),
], ids=lambda v: v if isinstance(v, str) else None)
def test_a_later_value_of_another_type_is_refused_naming_it(tmp_path, later, reason):
    if isinstance(later, str):   # a second params file after the defaults
        path = tmp_path / 'later.yaml'
        path.write_text(f'/**:\n  ros__parameters:\n    {later}\n')
        later = ['--params-file', str(path)]
    assert_refused(start(*later), reason)


def test_a_later_valid_value_of_another_type_is_applied(harness, tmp_path):
    from pathlib import Path
    earlier = tmp_path / 'earlier.yaml'
    earlier.write_text('/**:\n  ros__parameters:\n    tf_rate: 5\n')   # an integer: invalid
    streams = Path(default_params_file()).with_name('sensor_streams.yaml')
    assert 'streams: [imu0, mag0]' in streams.read_text()
    assert harness.wait_gone()
    # rcl kept the integer 5 beside the double 7.5 and rclpy took the integer; a later
    # [] left the file's streams (rcl gives [] no value at all)
    proc = NodeProcess('--params-file', str(earlier), '-p', 'tf_rate:=7.5',
                       '--params-file', str(streams), '-p', 'streams:=[]')
    try:
        assert harness.wait_for_graph(30.0), proc.output()
        assert harness.get_parameters('tf_rate', 'streams') == [7.5, []]
        assert harness.get_parameters('imu0.type') == []   # not declared: no stream
    finally:
        code = proc.stop(signal.SIGINT)
        harness.wait_gone()
    assert code == 0, proc.output()
    assert 'Traceback' not in proc.output()


# ---------------------------------------------------------------- security

def test_keystore_without_enclaves_folder(tmp_path):
    # the default strategy (Permissive) would let rcl run the node unsecured: fail closed
    assert_refused(start(env=security_env(tmp_path)),
                   f'DDS security is on (ROS_SECURITY_ENABLE=true) but the keystore '
                   f"{str(tmp_path)!r} has no enclaves/ folder, so it is not a keystore (create "
                   f"one with 'ros2 security create_keystore {tmp_path}')")


@pytest.mark.parametrize('strategy', ['Enforce', 'Permissive'])
def test_enclave_missing_from_the_keystore(keystore, strategy):
    env = security_env(keystore, ROS_SECURITY_STRATEGY=strategy)
    assert_refused(start('--enclave', '/arm/orientation_node', env=env),
                   f"DDS security is on (ROS_SECURITY_ENABLE=true) but rcl refused the keystore "
                   f"{str(keystore)!r}: SECURITY ERROR: directory '{keystore}/enclaves/arm/"
                   "orientation_node' does not exist (an enclave is made with 'ros2 security "
                   f"create_enclave {keystore} <enclave>' and chosen with --ros-args --enclave "
                   '<enclave>)')


def test_keystore_that_does_not_exist(tmp_path):
    missing = tmp_path / 'missing'
    assert_refused(start(env=security_env(missing)),
                   f'DDS security is on (ROS_SECURITY_ENABLE=true) but ROS_SECURITY_KEYSTORE '
                   f"{str(missing)!r} is not a directory (create one with 'ros2 security "
                   f"create_keystore {missing}')")


@pytest.mark.parametrize('strategy', ['Enforce', 'Permissive'])
def test_exactly_true_reaches_the_middleware(keystore, strategy):
    # rcl found the enclave; this Fast DDS has no DDS Security, so the participant
    # cannot be created. On a middleware with security the same start runs secured.
    env = security_env(keystore, ROS_SECURITY_STRATEGY=strategy)
    assert_refused(start('--enclave', '/orientation_node', env=env),
                   'DDS security is on (ROS_SECURITY_ENABLE=true) but the middleware could not '
                   f'create a secure participant with the keystore {str(keystore)!r}: error '
                   "creating node: This Fast DDS version doesn't have the security libraries")


def test_with_security_on_a_relative_enclave_is_not_blamed_on_the_keystore(keystore):
    # it read "rcl refused the keystore '...': Enclave name is not valid: ..."
    assert_refused(start('--enclave', 'orientation_node', env=security_env(keystore)),
                   "--enclave orientation_node: an enclave path must be absolute, it must "
                   "lead with a '/' (--enclave /orientation_node)")


def test_with_security_on_a_bad_rule_is_still_named(keystore):
    # rcl reads the command line before the keystore
    env = security_env(keystore)
    assert_refused(start('--enclave', '/orientation_node', '-p', 'composition=moving', env=env),
                   "-p composition=moving is not a parameter rule: it is name:=value, with "
                   "':=' between the name and the value")


def test_a_namespaced_params_file_is_not_blamed_for_the_keystore(tmp_path):
    # rcl accepts node names under namespaces; what it refused here is the keystore
    path = tmp_path / 'arm.yaml'
    path.write_text('arm:\n  orientation_node:\n    ros__parameters:\n      composition: moving\n')
    assert_refused(start('-r', '__ns:=/arm', params_file=str(path), env=security_env(tmp_path)),
                   f'DDS security is on (ROS_SECURITY_ENABLE=true) but the keystore '
                   f"{str(tmp_path)!r} has no enclaves/ folder, so it is not a keystore (create "
                   f"one with 'ros2 security create_keystore {tmp_path}')")


@pytest.mark.parametrize('value', ['True', 'TRUE', '1', 'yes', 'on'])
def test_security_values_meant_as_on_are_refused(keystore, value):
    env = security_env(keystore, ROS_SECURITY_ENABLE=value)
    assert_refused(start('--enclave', '/orientation_node', env=env),
                   f"ROS_SECURITY_ENABLE is {value!r}, but rcl enables DDS security only when it "
                   "is exactly 'true' (lower case), so it would run unsecured: set "
                   'ROS_SECURITY_ENABLE=true, or unset it to run without security')


def _tools():
    """Return the command lines of the tools that start rclpy, as a user runs them."""
    import shutil
    import sys
    from pathlib import Path
    tool = Path(__file__).resolve().parents[2] / 'tools' / 'cli_examples.py'
    return {'orientation-echo: error: ': [shutil.which('orientation-echo'), '/pose'],
            'cli_examples: ': [sys.executable, str(tool), '--timeout', '5'],
            'orientation-calibrate: error: ': [shutil.which('orientation-calibrate'), '--live',
                                               '/imu', '--wait', '5']}


def run_with(command, env):
    """Run ``command`` in ``env``; return (exit code, stdout, stderr)."""
    out = subprocess.run(command, capture_output=True, text=True, timeout=60,
                         stdin=subprocess.DEVNULL, env=env)
    return out.returncode, out.stdout, out.stderr


@pytest.mark.parametrize('case', ['keystore missing', 'True', 'no keystore', 'no enclaves/',
                                  'enclave missing', 'no secure middleware'])
def test_the_tools_decide_security_as_the_node_does(tmp_path, keystore, case):
    """
    orientation-echo, cli_examples.py and orientation-calibrate --live refuse as the node does.

    One line, with the same reason as the node's line, except that a tool, which takes no
    ROS arguments, is given its enclave by ROS_SECURITY_ENCLAVE_OVERRIDE.
    """
    from orientation_node.ros.startup import NODE_ENCLAVE, TOOL_ENCLAVE
    env = {'keystore missing': security_env(tmp_path / 'missing'),
           'True': security_env(keystore, ROS_SECURITY_ENABLE='True'),
           'no keystore': security_env(''),
           'no enclaves/': security_env(tmp_path),
           'enclave missing': security_env(keystore, ROS_SECURITY_ENCLAVE_OVERRIDE='/arm'),
           'no secure middleware': security_env(keystore)}[case]
    if case == 'no keystore':
        del env['ROS_SECURITY_KEYSTORE']
    code, out, err = start(env=env)
    assert (code, out) == (1, ''), err
    assert err.startswith(PREFIX) and err.count('\n') == 1, err
    reason = err[len(PREFIX):].replace(NODE_ENCLAVE, TOOL_ENCLAVE)
    for prefix, command in _tools().items():
        assert run_with(command, env) == (1, '', f'{prefix}{reason}'), command


def test_the_tools_page_security_transcript_is_what_the_echo_prints(tmp_path, keystore):
    # tools.md's orientation-echo lines, with its /tmp/sig-ks (a keystore holding
    # enclaves/orientation_node) and /tmp/nowhere made here
    import shlex
    import shutil
    section = pages.section(pages.text('docs/tools.md'), '## orientation-echo')
    (block,) = [b for b in pages.code_blocks(section) if b.startswith('$ ROS_SECURITY_')]
    lines = block.splitlines()
    assert len(lines) >= 10
    paths = {'/tmp/sig-ks': str(keystore), '/tmp/nowhere': str(tmp_path / 'nowhere')}

    def here(text):
        for shown, real in paths.items():
            text = text.replace(shown, real)
        return text
    for command, expected in zip(lines[::2], lines[1::2]):
        words = shlex.split(command.removeprefix('$ '))
        assert words[-2:] == ['orientation-echo', '/pose'], command
        env = {k: v for k, v in os.environ.items() if not k.startswith('ROS_SECURITY_')}
        env.update(here(w).split('=', 1) for w in words[:-2])
        out = run_with([shutil.which('orientation-echo'), '/pose'], env)
        assert out == (1, '', here(expected) + '\n'), command


# ---------------------------------------------------------------- what a start accepts

def test_unknown_parameters_are_named_once_and_the_node_runs(harness, tmp_path):
    path = tmp_path / 'typos.yaml'
    path.write_text('/**:\n  ros__parameters:\n    compositon: moving\n'
                    '    initial_pose:\n      orientaton: [0.0, 0.0, 0.0, 1.0]\n')
    assert harness.wait_gone()
    # use_sim_time is declared by rclpy's Node, the others by the node: all known
    proc = NodeProcess('--params-file', str(path), '-p', 'tf_rat:=5.0', '-p',
                       'use_sim_time:=false', '-p', 'composition:=moving')
    try:
        assert harness.wait_for_graph(30.0), proc.output()
        assert harness.get_parameters('composition') == ['moving']
    finally:
        code = proc.stop(signal.SIGINT)
    out = proc.output()
    assert code == 0, out
    warnings = [line for line in out.splitlines() if 'ignored parameters' in line]
    assert len(warnings) == 1, out
    assert warnings[0].startswith('[WARN]')
    assert warnings[0].endswith(
        "[orientation_node]: ignored parameters this node does not have: 'compositon' (did you "
        "mean 'composition'?), 'initial_pose.orientaton' (did you mean "
        "'initial_pose.orientation'?), 'tf_rat' (did you mean 'tf_rate'?)"), warnings[0]
    assert 'Traceback' not in out
    harness.wait_gone()


def test_no_warning_without_unknown_parameters(harness):
    assert harness.wait_gone()
    proc = NodeProcess()
    try:
        assert harness.wait_for_graph(30.0), proc.output()
    finally:
        code = proc.stop(signal.SIGINT)
    assert code == 0, proc.output()
    assert 'ignored parameters' not in proc.output()
    assert 'ready:' in proc.output()
    harness.wait_gone()


def _stop(harness, started):
    """Stop the module's node if it runs; assert it exited 0 and left the graph."""
    while started:
        proc = started.pop()
        code = proc.stop(signal.SIGINT)
        assert harness.wait_gone(), 'the node did not leave the graph'
        assert code == 0, proc.output()


#: The node the run-time tests of this module share while it runs (started by ``running``).
_MODULE_NODE = []


@pytest.fixture(scope='module')
def module_node(harness):
    """Hold the node the run-time tests of this module share, and stop it at the end."""
    yield _MODULE_NODE
    _stop(harness, _MODULE_NODE)


@pytest.fixture(autouse=True)
def graph_to_itself(request):
    """
    Stop the module's node before a test that starts its own (uses harness, not running).

    Without asking for module_node: a test that does not share the node then needs no
    module-scoped fixture, and the workers of `make test` may run it anywhere (conftest.py).
    """
    asks_for = inspect.signature(request.function).parameters
    if 'harness' in asks_for and 'running' not in asks_for:
        _stop(request.getfixturevalue('harness'), _MODULE_NODE)


@pytest.fixture
def running(harness, module_node):
    """
    Give the test the module's node, started as `make run` does; restore what it set.

    The node is started by the first test that asks for it and kept for the next ones;
    after each test every parameter the test changed is set back, and all must then be
    as they were before it, else the node is stopped so the next test gets a fresh one.
    """
    if not module_node:
        assert harness.wait_gone(), 'a node of an earlier test is still on the graph'
        module_node.append(NodeProcess())
        assert harness.wait_for_graph(30.0), module_node[0].output()
    proc = module_node[0]
    assert proc.alive(), proc.output()
    before = harness.parameter_values()
    yield proc
    try:
        assert proc.alive(), proc.output()
        changed = {name.replace('.', '__'): before[name][0]
                   for name, value in harness.parameter_values().items()
                   if value != before[name]}
        if changed:
            assert all(r.successful for r in harness.set_parameters(**changed))
        assert harness.parameter_values() == before
    except BaseException:
        _stop(harness, module_node)
        raise


@pytest.mark.parametrize('name,value,reason', [
    ('frame_id', '/world',
     "frame_id '/world' must not start with '/' (tf2 refuses such frame ids; write 'world')"),
    ('child_frame_id', '/orientation', "child_frame_id '/orientation' must not start with '/'"),
    ('initial_pose__position', [float('nan'), 0.0, 0.0],
     'initial_pose.position [nan, 0.0, 0.0] has a non-finite element nan'),
    ('initial_pose__position', [0.0, 0.0, float('inf')],
     'initial_pose.position [0.0, 0.0, inf] has a non-finite element inf'),
    # rclpy refused these as "Wrong parameter type, expected 'Type.DOUBLE' got
    # 'Type.INTEGER'", naming no parameter
    ('tf_rate', 20, 'tf_rate must be a floating-point number (with a decimal point, e.g. 1.0), '
     'got 20'),
    ('initial_pose__position', [0, 0, 1], 'initial_pose.position must be a list of 3 '
     'floating-point numbers (each with a decimal point, e.g. 0.0), got [0, 0, 1]'),
    ('strict', 'yes', "strict must be true or false, got 'yes'"),
])
def test_refused_at_start_is_refused_at_run_time(running, harness, name, value, reason):
    before = harness.get_parameters(name.replace('__', '.'))
    (result,) = harness.set_parameters(**{name: value})
    assert not result.successful
    assert result.reason.startswith(reason), result.reason
    assert harness.get_parameters(name.replace('__', '.')) == before


def test_setting_streams_is_refused_unless_it_changes_nothing(running, harness):
    # streams was once declared without a value when no streams were configured; a set
    # request ended the node ("cannot start: The parameter 'streams' is not initialized")
    assert harness.get_parameters('streams') == [[]]
    (result,) = harness.set_parameters(streams=['imu0'])
    assert not result.successful
    assert 'read-only' in result.reason, result.reason
    # an empty list of any type is the empty list it is (rclpy makes [] a byte array)
    assert [r.successful for r in harness.set_parameters(streams=[])] == [True]
    assert running.alive(), running.output()
    assert harness.get_parameters('streams', 'composition') == [[], 'fixed']


def _typed(name, kind):
    from rcl_interfaces.msg import Parameter, ParameterValue
    return Parameter(name=name, value=ParameterValue(type=kind))


def test_a_value_of_no_known_type_is_refused_and_the_node_runs(running, harness):
    # rclpy's parameter service raised ValueError('42 is not a valid Parameter.Type')
    # inside the executor, and the node ended with a traceback
    from rcl_interfaces.srv import SetParameters, SetParametersAtomically
    reason = ('has a value of type 42, which is not a parameter type '
              '(rcl_interfaces/msg/ParameterType: 0 to 9)')
    frame = rclpy_parameter('frame_id', 'map')
    results = harness.call(SetParameters, 'set_parameters', SetParameters.Request(
        parameters=[_typed('composition', 42), frame])).results
    assert [(r.successful, r.reason) for r in results] == [
        (False, f'composition {reason}'), (True, '')], running.output()
    result = harness.call(SetParametersAtomically, 'set_parameters_atomically',
                          SetParametersAtomically.Request(
                              parameters=[frame, _typed('strict', 200)])).result
    assert (result.successful, result.reason) == (False, f'strict {reason.replace("42", "200")}')
    assert running.alive(), running.output()
    assert harness.get_parameters('frame_id', 'composition') == ['map', 'fixed']
    assert 'Traceback' not in running.output()


def rclpy_parameter(name, value):
    """Return the rcl_interfaces/Parameter message of ``name`` set to ``value``."""
    import rclpy
    return rclpy.Parameter(name, value=value).to_parameter_msg()


def test_one_request_swaps_frame_id_and_child_frame_id(running, harness):
    got = harness.collector(TFMessage, '/tf', 100)
    results = harness.set_parameters(frame_id='orientation', child_frame_id='world')
    assert [r.successful for r in results] == [True, True], [r.reason for r in results]
    assert harness.get_parameters('frame_id', 'child_frame_id') == ['orientation', 'world']

    def swapped():
        return any((t.header.frame_id, t.child_frame_id) == ('orientation', 'world')
                   for m in got for t in m.transforms)
    assert harness.spin_until(swapped, 10.0)


def test_a_wrong_type_in_a_request_of_several_is_named(running, harness):
    results = harness.set_parameters(frame_id='map', tf_rate=20)
    assert [r.successful for r in results] == [True, False], [r.reason for r in results]
    assert results[1].reason == ('tf_rate must be a floating-point number (with a decimal '
                                 'point, e.g. 1.0), got 20')
    assert harness.get_parameters('frame_id', 'tf_rate') == ['map', 20.0]


def test_a_request_invalid_as_a_whole_keeps_its_valid_values(running, harness):
    # the whole is refused (composition), so each value is tried alone: frame_id is kept
    results = harness.set_parameters(frame_id='map', composition='diagonal')
    assert [r.successful for r in results] == [True, False], [r.reason for r in results]
    assert results[1].reason == "composition 'diagonal' is not one of 'fixed', 'moving', 'replace'"
    assert harness.get_parameters('frame_id', 'composition') == ['map', 'fixed']


def test_readme_start_up_lines_are_what_the_node_prints(tmp_path):
    from orientation_node.rules.parameters import PARAMETERS
    from orientation_node.ros.startup import unknown_parameters
    text = pages.everything()
    readme = text.splitlines()
    command = 'ros2 run orientation_node orientation_node --ros-args -p composition:=diagonal'
    # the transcript whole: the node's one line, then the line ros2run adds for exit code 1
    shown = text.split(f'```\n{command}\n```\n```\n', 1)[1].split('```', 1)[0]
    code, out, err = start('-p', 'composition:=diagonal')
    assert code == 1 and out == '', (out, err)
    assert shown == err + f'[ros2run]: Process exited with failure {code}\n'
    env = security_env(tmp_path, ROS_SECURITY_ENABLE='True')
    code, out, err = start(env=env)
    assert code == 1 and err.rstrip('\n') in readme, err
    warning = unknown_parameters(['compositon'], [s.name for s in PARAMETERS])
    assert f'[WARN] [...] [orientation_node]: {warning}' in readme


def test_the_make_run_transcript_is_the_nodes_line_then_makes(tmp_path):
    # node.md: what `make run` prints on stderr for a later -p of the wrong type
    from pathlib import Path
    text = pages.text('docs/node.md')
    command = 'make run ARGS="--ros-args -p tf_rate:=abc"'
    shown = text.split(f'```\n{command}\n```\n```\n', 1)[1].split('```', 1)[0]
    code, out, err = start('-p', 'tf_rate:=abc')   # after the defaults, as make run passes it
    assert code == 1 and out == '', (out, err)
    makefile = (Path(__file__).resolve().parents[2] / 'Makefile').read_text().splitlines()
    recipe = makefile.index('run: build') + 2    # make names the recipe's line
    assert shown == err + f'make: *** [Makefile:{recipe}: run] Error 1\n'
    path = tmp_path / 'later.yaml'
    path.write_text('/**:\n  ros__parameters:\n    publish_tf: "false"\n')
    code, out, err = start('--params-file', str(path))
    assert code == 1 and f'`{err.rstrip()}`' in ' '.join(text.split()), err
