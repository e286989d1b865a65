"""
The README's ros2 CLI examples are right for the message definitions.

ros2cli is not installable here, so each ``ros2 topic pub`` / ``ros2 service call``
payload is parsed as YAML (as ros2cli does) and set field by field on the real
generated message class: every field must exist, nested fields must be mappings,
arrays lists, floats written with a decimal point. Names must be the node's.
"""

import math
from pathlib import Path
import re
import shlex

import pytest
import yaml

import pages
from ros_harness import message_class, SERVICES, TOPICS

TEXT = pages.everything()
COMMANDS = [line.strip() for line in TEXT.splitlines()
            if line.strip().startswith(('ros2 topic pub', 'ros2 service call', 'ros2 param',
                                        'ros2 topic echo', 'ros2 run', 'ros2 launch'))]


def element_class(field_type):
    inner = re.sub(r'^sequence<(.*?)(, \d+)?>$', r'\1', field_type)
    inner = re.sub(r'\[\d+\]$', '', inner)
    if '/' in inner:
        return message_class(inner.replace('/', '/msg/', 1))
    return None


def fill(msg, values, where):
    assert isinstance(values, dict), f'{where} must be a mapping'
    types = msg.get_fields_and_field_types()
    for key, value in values.items():
        assert key in types, f'{where}.{key} is not a field of {type(msg).__name__}'
        field_type = types[key]
        path = f'{where}.{key}'
        if isinstance(value, dict):
            fill(getattr(msg, key), value, path)
        elif isinstance(value, list):
            cls = element_class(field_type)
            items = []
            for i, item in enumerate(value):
                if cls is None:
                    assert isinstance(item, float), f'{path}[{i}] = {item!r}: write a float'
                    items.append(item)
                else:
                    element = cls()
                    fill(element, item, f'{path}[{i}]')
                    items.append(element)
            setattr(msg, key, items)
        else:
            if field_type in ('double', 'float'):
                assert isinstance(value, float), f'{path} = {value!r}: write a float'
            elif field_type == 'string':
                assert isinstance(value, str), f'{path} = {value!r}: not a string'
            setattr(msg, key, value)


def _stream_inputs():
    """Return ``{'/input': type}`` of the streams in the pages' params-file snippets."""
    from orientation_node.rules.stream_config import STREAM_TYPES
    inputs = {}
    for block in pages.code_blocks(TEXT, 'yaml'):
        node = yaml.safe_load(block).get('/**', {}).get('ros__parameters', {})
        inputs.update({'/' + node[n]['input']: 'sensor_msgs/msg/' + STREAM_TYPES[node[n]['type']]
                       for n in node.get('streams', [])})
    return inputs


STREAM_INPUTS = _stream_inputs()


def test_readme_stream_snippet_is_a_valid_configuration():
    from orientation_node.rules import stream_config
    block = next(b for b in re.findall(r'```yaml\n(.*?)```', TEXT, re.S) if 'streams:' in b)
    node = yaml.safe_load(block)['/**']['ros__parameters']
    assert node['streams'] == ['imu0', 'mag0']
    assert block == (Path(__file__).resolve().parents[1] / 'config'
                     / 'sensor_streams.yaml').read_text()
    for name in stream_config.check_names(node['streams']):
        values = {s.name: s.default for s in stream_config.STREAM_PARAMETERS}
        flat = dict(node[name])
        for key, value in flat.pop('mount', {}).items():
            flat['mount.' + key] = value
        assert set(flat) <= set(values), set(flat) - set(values)
        values.update(flat)
        stream = stream_config.parse_stream(name, values)
        assert stream.frame_id == 'base_link'


def test_the_ned_example_shows_the_shipped_config_and_starts_the_node_with_it():
    from orientation_node.rules import stream_config
    config = Path(__file__).resolve().parents[1] / 'config' / 'ned_imu.yaml'
    assert config.read_text() in pages.code_blocks(pages.text('docs/sensor-streams.md'), 'yaml')
    node = yaml.safe_load(config.read_text())['/**']['ros__parameters']
    (name,) = node['streams']
    values = {s.name: s.default for s in stream_config.STREAM_PARAMETERS}
    values.update(node[name])
    assert stream_config.parse_stream(name, values).frame_id == 'base_link'
    assert STREAM_INPUTS['/' + node[name]['input']] == 'sensor_msgs/msg/Imu'
    run = [c for c in COMMANDS if c.startswith('ros2 run') and c.endswith('/ned_imu.yaml')]
    assert run and '/share/orientation_node/config/ned_imu.yaml' in run[0]


def test_the_contract_examples_are_shown_with_what_they_print():
    """
    API.md's examples, each in the README directly followed by its output block.

    The node tests run them and compare that output: test_node_cli_examples.py the topic
    and service examples (through tools/cli_examples.py), test_node_param_examples.py the
    ``ros2 param set``. ``ros2 topic echo /quaternion`` prints what the publication after it
    gives, which the first of those also checks.
    """
    readme = pages.text('README.md')
    assert '```\nros2 topic echo /quaternion\n```\n' in readme
    for expected in [
        'ros2 topic pub --once /axis_angle orientation_interfaces/msg/AxisAngle "{axis: {x: 1.0, '
        'y: 1.0, z: 1.0}, angle: 2.0943951}"',
        'ros2 service call /orientation_node/convert_axis_angle orientation_interfaces/srv/'
        'ConvertAxisAngle "{axis_angle: {axis: {x: 1.0, y: 1.0, z: 1.0}, angle: 0.785398163}}"',
        'ros2 service call /orientation_node/rotate_points orientation_interfaces/srv/'
        'RotatePoints "{rotation: {x: 0.5, y: 0.5, z: 0.5, w: 0.5}, points: [{x: 1.0, y: 0.0, '
        'z: 0.0}]}"',
        'ros2 param set /orientation_node composition moving',
    ]:
        assert f'```\n{expected}\n```\n```\n' in readme, expected


@pytest.mark.parametrize('command', [c for c in COMMANDS
                                     if c.startswith(('ros2 topic pub', 'ros2 service call'))])
def test_payload_fits_the_message(command):
    words = shlex.split(command)
    if words[1] == 'topic':
        args = [w for w in words[3:] if not w.startswith('--')]
        name, type_name = args[0], args[1]
        assert TOPICS.get(name, STREAM_INPUTS.get(name)) == type_name, name
    else:
        name, type_name = words[3], words[4]
        service = name.rsplit('/', 1)[1]
        assert name == f'/orientation_node/{service}' and SERVICES[service] == type_name
        args = words[3:]
    payload = args[2] if len(args) > 2 else None
    msg = message_class(type_name)()
    if payload is not None:
        fill(msg, yaml.safe_load(payload), type_name)


def test_every_param_set_and_load_is_shown_with_its_output():
    """test_node_param_examples.py runs each of them and compares the output shown."""
    from test_node_param_examples import transcripts
    shown = [command for command, _, _ in transcripts()]
    commands = [c for c in COMMANDS if c.startswith(('ros2 param set', 'ros2 param load'))]
    assert commands and sorted(set(commands)) == sorted(set(shown))


def test_run_and_launch_commands_name_installed_things():
    from orientation_node.rules.parameters import DEFAULTS
    for command in COMMANDS:
        words = shlex.split(command, comments=True)   # as a shell reads it: '# ...' is not
        if words[1:4] == ['run', 'tf2_ros', 'static_transform_publisher']:
            # orientation-calibrate's line: tf2_ros jazzy's named options, each given once
            options = words[4::2]
            assert set(options) <= {'--x', '--y', '--z', '--qx', '--qy', '--qz', '--qw',
                                    '--frame-id', '--child-frame-id'}, command
            assert len(set(options)) == len(options) and len(words[4:]) % 2 == 0, command
            assert all(float(v) == float(v) for o, v in zip(words[4::2], words[5::2])
                       if o.startswith('--q')), command
        elif words[1] == 'run' and words[2] == 'tf2_ros':
            # the tf walkthrough: tf2_echo of the node's two frames (their defaults)
            assert words[3:] == ['tf2_echo', DEFAULTS['frame_id'], DEFAULTS['child_frame_id']]
        elif words[1] == 'run':
            assert words[2] == 'orientation_node'
            assert words[3] in ('orientation_node', 'orientation-convert', 'orientation-echo',
                                'orientation-calibrate'), command
        if words[1] == 'launch':
            assert words[2:4] == ['orientation_node', 'orientation_node.launch.py']
            for arg in words[4:]:
                assert arg.split(':=')[0] in ('rviz', 'namespace', 'params_file', 'enclave')


PYTHON_BLOCKS = re.findall(r'```python\n(.*?)```', TEXT, re.S)


def test_readme_has_python_examples():
    assert len(PYTHON_BLOCKS) >= 2


def _flat(value):
    if isinstance(value, (tuple, list)) or hasattr(value, 'tolist'):
        value = value.tolist() if hasattr(value, 'tolist') else value
        return [x for item in value for x in _flat(item)]
    return [value]


@pytest.mark.parametrize('index', range(len(PYTHON_BLOCKS)))
def test_python_example_runs_and_shows_its_results(index):
    """Each block runs as written; each ``# -> result`` is what its line gives (6 digits)."""
    import ast
    block = PYTHON_BLOCKS[index]
    exec(compile(block, f'README python block {index}', 'exec'), {})
    namespace = {}
    checked = 0
    for number, line in enumerate(block.splitlines(), 1):
        code, arrow, shown = line.partition('  # -> ')
        if not arrow:
            exec(line, namespace)
            continue
        statement = ast.parse(code).body[0]
        if isinstance(statement, ast.Assign):
            exec(code, namespace)
            value = eval(ast.unparse(statement.targets[0]), namespace)
        else:
            value = eval(code, namespace)
        expected = ast.literal_eval(shown)
        assert _flat(value) == pytest.approx(_flat(expected), abs=5e-7), (number, line)
        checked += 1
    code_lines = [ln for ln in block.splitlines()
                  if ln and not ln.startswith(('#', 'import ', 'from '))]
    assert checked == len(code_lines), 'every example line shows its result'


def test_no_ros_example_runs_as_written_in_a_plain_python():
    import subprocess
    blocks = re.findall(r'```\n(PYTHONPATH=orientation_node python3 .*?)\n```\n```\n(.*?)\n```',
                        TEXT, re.S)
    assert len(blocks) == 1
    command, shown = blocks[0]
    # a Python with no ROS and no venv, from the repository root
    out = subprocess.run(['bash', '-c', command], cwd=pages.REPO, capture_output=True,
                         text=True, timeout=60, env={'PATH': '/usr/bin:/bin'})
    assert out.returncode == 0, out.stderr
    assert out.stdout == shown + '\n'


def test_worked_examples_are_explained_and_hold():
    import orientation_node.rotation as rot
    words = TEXT
    for name in ('seed_cube.svg', 'randomly-seed', 'seed is printed', 'seeded', 'seedable'):
        words = words.replace(name, '')
    assert 'seed' not in words.lower(), 'the seed: a word a newcomer cannot know'
    m = rot.axis_angle_to_matrix((1, 1, 1), math.pi / 4)
    assert ('[[0.804738, -0.310617, 0.505879], [0.505879, 0.804738, -0.310617], '
            '[-0.310617, 0.505879, 0.804738]]') in TEXT
    assert _flat(m) == pytest.approx([0.804738, -0.310617, 0.505879, 0.505879, 0.804738,
                                      -0.310617, -0.310617, 0.505879, 0.804738], abs=5e-7)
    g, f = (1.0, 1.0, 1.0), (1.0, 0.0, 1.0)
    q = rot.axis_angle_to_quaternion((1, 1, 1), math.pi / 4)
    assert rot.rotate(q, g) == pytest.approx(g)
    assert 'F = (1, 0, 1) goes to (1.310617, 0.195262, 0.494121)' in ' '.join(TEXT.split())
    assert rot.rotate(q, f) == pytest.approx((1.310617, 0.195262, 0.494121), abs=5e-7)
    assert 'p = (1, 0, 0) rotated by 2π/3 about the axis (1, 1, 1) goes to (0, 1, 0)' in (
        ' '.join(TEXT.split()))
    p = rot.rotate(rot.axis_angle_to_quaternion((1, 1, 1), 2 * math.pi / 3), (1, 0, 0))
    assert p == pytest.approx((0, 1, 0), abs=1e-12)


def test_systemd_install_commands_copy_installed_files_where_the_unit_reads_them():
    from test_ecosystem import ENV_FILE, systemd_unit, workspace_root
    repo = workspace_root()
    lines = [line.split() for line in TEXT.splitlines() if line.startswith('sudo install ')]
    assert len(lines) == 2
    destinations = {}
    for words in lines:
        source, destination = words[-2], words[-1]
        # run from the workspace root, as the README's `cd ~/orientation_ws`: the file is
        # what a colcon build installs (this repository is such a workspace)
        assert (repo / source).is_file(), source
        destinations[Path(source).name] = destination
    assert destinations['orientation_node.service'] == '/etc/systemd/system/'
    assert destinations['orientation_node.env'] == ENV_FILE
    assert systemd_unit()['Service']['EnvironmentFile'] == ENV_FILE


def test_fresh_machine_prerequisites_are_what_the_build_uses():
    import shutil
    import sys
    import sysconfig
    (apt,) = [line for line in TEXT.splitlines() if line.startswith('sudo apt install ')]
    packages = apt.split()[3:]
    assert packages == ['python3', 'python3-venv', 'python3-dev', 'make', 'cmake', 'g++', 'git']
    # what each one provides is here and is used: this test runs in the venv that
    # bootstrap.sh made from a CPython 3.11 with venv, and against the headers it compiled
    bootstrap = (pages.REPO / 'tools' / 'bootstrap.sh').read_text()
    assert sys.version_info[:2] == (3, 11)
    assert 'sys.version_info[:2] != (3, 11)' in bootstrap
    assert (Path(sysconfig.get_paths()['include']) / 'Python.h').is_file()
    for tool in ('make', 'cmake', 'g++', 'git'):
        assert shutil.which(tool), tool
    from test_ecosystem import workspace_root
    cache = (workspace_root() / 'build' / 'orientation_interfaces' / 'CMakeCache.txt').read_text()
    assert re.search(r'^CMAKE_CXX_COMPILER:\w+=.*\+\+$', cache, re.M)
    assert 'PYTHON=python3.11 make test' in TEXT and 'PYTHON=${PYTHON:-python3}' in bootstrap


def layout_paths():
    """Return the repository paths the README's layout block lists (folders end in /)."""
    block = re.search(r'## Repository layout\n\n```\n(.*?)```', TEXT, re.S).group(1)
    parents, paths = {}, []
    for line in block.splitlines():
        indent = len(line) - len(line.lstrip(' '))
        spec = re.match(r'(?:\S+, )*\S+', line.strip()).group(0)
        if indent >= 26 or spec.startswith('('):     # a continued description
            continue
        level = indent // 2
        base = parents[level - 1] if level else ''
        for name in spec.split(', '):
            paths.append(base + name)
            if name.endswith('/'):
                parents[level] = base + name
    return paths


def test_layout_block_lists_what_exists_where_it_is():
    repo = pages.REPO
    paths = layout_paths()
    for path in paths:
        assert (repo / path).exists(), f'the layout lists {path}, which does not exist'
    assert 'orientation_node/test/' in paths and 'docs/test/' not in paths
    listed = {p.rstrip('/') for p in paths}
    wanted = {'Makefile', 'env.sh', '.ci/run', 'LICENSE'}
    wanted |= {p.name for p in repo.glob('requirements*.txt')}
    for folder, pattern in (('tools', '*'), ('bench', '*.py'), ('docs', '*'),
                            ('orientation_node/orientation_node', '*.py'),
                            ('orientation_node/orientation_node/rules', '*.py'),
                            ('orientation_node/orientation_node/ros', '*.py'),
                            ('orientation_node/orientation_node/cli', '*.py'),
                            ('orientation_node/bin', '*'), ('orientation_node/scripts', '*')):
        wanted |= {f'{folder}/{p.name}' for p in (repo / folder).glob(pattern)
                   if p.is_file() and p.name != '__init__.py'}
    assert not sorted(wanted - listed), 'missing from the README layout'


_LINES = TEXT.splitlines()
# every command but the usage error the README shows on purpose (test_echo.py runs that one)
ECHO_COMMANDS = [line.strip().removeprefix('$ ') for line, after in zip(_LINES, _LINES[1:] + [''])
                 if line.strip().removeprefix('$ ').startswith('orientation-echo /')
                 and not after.endswith('(see --help)')]


def test_readme_shows_orientation_echo():
    assert len(ECHO_COMMANDS) >= 4


@pytest.mark.parametrize('command', ECHO_COMMANDS)
def test_orientation_echo_commands_are_valid(command):
    from orientation_node.cli import echo
    args = echo.parser().parse_args(shlex.split(command)[1:])
    echo.style_of(args)
    assert args.topic.startswith('/')


def test_the_make_target_table_is_every_target_of_the_makefile():
    makefile = (pages.REPO / 'Makefile').read_text()
    phony = re.search(r'^\.PHONY: (.*)$', makefile, re.M).group(1).split()
    for target in phony:
        assert re.search(rf'^{re.escape(target)}:', makefile, re.M), target
    table = pages.section(pages.text('docs/development.md'), '## Make targets')
    assert re.findall(r'^\| `make ([\w-]+)` \|', table, re.M) == phony


# ------------------------------------------------ issue 19's features: README outputs hold

def _section(page, heading):
    return pages.section(pages.text(page), heading)


def _unstamped(line):
    """Return an echo line with its stamp written as for a type without a header."""
    return re.sub(r'^stamp \d+\.\d{9}  ', 'stamp -  ', line)


def _echo_lines(section):
    """Return the README's orientation-echo output lines of ``section``, unstamped."""
    return [_unstamped(line) for line in section.splitlines() if line.startswith('stamp ')]


def _poses_after_inputs(section, composition):
    """
    Return the node's pose before and after each ``/axis_angle`` input ``section`` publishes.

    Computed with the node's own rules (policy.follow), from the default initial pose.
    """
    from orientation_node.rules import layouts, policy
    from orientation_node.rules.parameters import DEFAULTS
    pose = (tuple(DEFAULTS['initial_pose.position']),
            layouts.quaternion_from_xyzw(DEFAULTS['initial_pose.orientation']))
    poses = [pose]
    for line in section.splitlines():
        if line.startswith('ros2 topic pub --once /axis_angle '):
            payload = yaml.safe_load(shlex.split(line)[-1])
            axis = tuple(payload['axis'][c] for c in 'xyz')
            pose = policy.follow(pose, policy.from_axis_angle(axis, payload['angle'], ''),
                                 composition)
            poses.append(pose)
    return poses


def _echo_line(pose, args=(), child=''):
    """Return what orientation-echo prints (unstamped) for ``pose`` with ``args``."""
    from orientation_node.cli import echo, echo_format
    from orientation_node.rules.parameters import DEFAULTS
    style = echo.style_of(echo.parser().parse_args(['/topic', *args]))
    record = echo_format.Record('-', DEFAULTS['frame_id'], child, 'orientation', pose[1])
    return echo_format.line(record, style)


def test_readme_orientation_echo_transcript_is_what_the_echo_prints():
    from orientation_node.rules.parameters import DEFAULTS
    section = _section('docs/tools.md', '## orientation-echo')
    poses = _poses_after_inputs(section, DEFAULTS['composition'])
    assert len(poses) == 3
    shown = _echo_lines(section)
    # the latched pose and one line per input, then the two one-shot commands on the last pose
    assert shown[:3] == [_echo_line(p) for p in poses]
    commands = [shlex.split(line[2:]) for line in section.splitlines()
                if line.startswith('$ orientation-echo ') and '--once' in line
                and '--wait' not in line]
    assert [c[1] for c in commands] == ['/tf', '/pose']
    tf_args = [a for a in commands[0][2:] if a not in ('--child', 'orientation')]
    assert shown[3:] == [_echo_line(poses[-1], tf_args, child=DEFAULTS['child_frame_id']),
                         _echo_line(poses[-1], commands[1][2:])]


def test_the_tour_echo_output_is_the_one_tools_md_derives():
    """The README tour's orientation-echo lines are tools.md's, checked by the test above."""
    readme = pages.text('README.md')
    shown = readme.split('```\norientation-echo /pose\n```\n```\n', 1)[1].split('```', 1)[0]
    lines = _echo_lines(_section('docs/tools.md', '## orientation-echo'))
    assert [_unstamped(line) for line in shown.splitlines()] == lines[:3]


def test_readme_orientation_echo_error_lines_are_what_the_echo_prints():
    from nav_msgs.msg import Odometry
    from orientation_node.cli import echo_format
    section = _section('docs/tools.md', '## orientation-echo')
    msg = Odometry()
    msg.header.stamp.sec, msg.header.stamp.nanosec = 13, 500_000_000
    msg.header.frame_id, msg.child_frame_id = 'odom', 'base_link'
    msg.pose.pose.orientation.w = 0.0
    lines, problems = echo_format.message_lines(msg, 'nav_msgs/msg/Odometry', echo_format.Style())
    assert lines == [] and f'orientation-echo: {problems[0]}' in section.splitlines()
    with pytest.raises(echo_format.EchoError) as info:
        echo_format.check_type('/markers', ['visualization_msgs/msg/MarkerArray'], None)
    assert f'orientation-echo: error: {info.value}' in section.splitlines()
    no_child = echo_format.no_transform('/tf', 'nosuch', 3.0, {'orientation'})
    assert f'`orientation-echo: error: {no_child}`' in ' '.join(section.split())


def test_readme_follow_mode_transcript_is_what_the_echo_prints():
    from orientation_node.rules import policy
    section = _section('docs/node.md', '## Follow mode: `composition: replace`')
    assert 'ros2 param set /orientation_node composition replace' in section
    shown = _echo_lines(section)
    # the same input is published twice, each command shown as it is run
    poses = _poses_after_inputs(section, policy.REPLACE)
    assert len(poses) == 3
    assert shown == [_echo_line(p) for p in poses]
    assert shown[1] == shown[2] != shown[0]


def test_readme_euler_echo_is_what_the_node_publishes_for_its_input():
    from orientation_node.rules import policy
    from orientation_node import rotation as rot
    from orientation_node.rules.parameters import DEFAULTS, Settings
    section = _section('docs/node.md', '## Euler angles for plotting')
    (pub,) = [line for line in section.splitlines()
              if line.startswith('ros2 topic pub --once /euler_angles ')]
    payload = yaml.safe_load(shlex.split(pub)[-1])
    q = policy.from_euler_angles(payload['sequence'], payload['angles'], 'euler_angles',
                                 Settings())
    angles, _ = rot.quaternion_to_euler(q, DEFAULTS['euler_sequence'])
    echoed = next(yaml.safe_load_all(
        section[section.index('The echo prints:'):].split('```')[1]))
    assert echoed['header']['frame_id'] == DEFAULTS['frame_id']
    assert [echoed['vector'][c] for c in 'xyz'] == list(angles)


def readme_diagnostics_status():
    """Return the status the README's ``ros2 topic echo /diagnostics`` output shows."""
    section = _section('docs/node.md', '## Health on /diagnostics')
    block = section[section.index('ros2 topic echo /diagnostics\n```\n```'):].split('```')[2]
    (status,) = next(yaml.safe_load_all(block))['status']
    return status


def test_readme_diagnostics_status_is_what_the_health_reports():
    from orientation_node.rules import layouts, policy
    from orientation_node.ros.diagnostics import Health
    from orientation_node.rules.parameters import Settings
    status = readme_diagnostics_status()
    values = {v['key']: v['value'] for v in status['values']}
    # one zero-axis input in the second shown, two in all, and one refused zero quaternion
    clock = iter([0.0, 1.0, 2.0])
    health = Health(clock=lambda: next(clock))
    for topic in ('axis_angle', 'euler_parameters', 'euler_angles'):
        health.input(topic)
    with pytest.raises(policy.InputError) as axis:
        policy.from_axis_angle((0.0, 0.0, 0.0), 1.0, 'axis_angle')
    with pytest.raises(policy.InputError) as zero:
        policy.unit(layouts.quaternion_from_xyzw((0.0, 0.0, 0.0, 0.0)), 'quaternion', Settings())
    health.drop('axis_angle', str(axis.value))
    health.refuse('convert_quaternion', str(zero.value))
    health.report()
    health.receive('axis_angle')
    health.drop('axis_angle', str(axis.value))
    report = health.report()
    assert (status['level'], status['message']) == ('\x01', report.message)
    assert status['name'] == 'orientation_node'
    mine = dict(report.values)
    for key in ('in axis_angle [Hz]', 'dropped inputs', 'refused calls', 'last drop',
                'last refusal'):
        assert values[key] == mine[key], key
