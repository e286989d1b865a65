"""The installed launch file, RViz config, systemd unit and cube picture (no ROS graph needed)."""

import os
import re
from pathlib import Path
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from orientation_node.cli import cube_svg
import pages

PKG = Path(__file__).resolve().parents[1]
REPO = PKG.parent
LAUNCH = PKG / 'launch' / 'orientation_node.launch.py'


def rviz_displays():
    """Return the displays of the RViz config by class."""
    import yaml
    config = yaml.safe_load((PKG / 'rviz' / 'orientation_node.rviz').read_text())
    manager = config['Visualization Manager']
    return manager, {d['Class']: d for d in manager['Displays']}


# the RViz display classes of the config and the node topic each one must read
RVIZ_TOPICS = {
    'rviz_default_plugins/MarkerArray': ('markers', 'visualization_msgs/msg/MarkerArray'),
    'rviz_default_plugins/Pose': ('pose', 'geometry_msgs/msg/PoseStamped'),
}


def test_rviz_config_shows_tf_markers_and_pose_in_world():
    from ros_harness import TOPICS
    manager, displays = rviz_displays()
    assert manager['Global Options']['Fixed Frame'] == 'world'
    assert displays['rviz_default_plugins/TF']['Enabled'] is True
    for cls, (topic, type_name) in RVIZ_TOPICS.items():
        # relative, as the node's own names: under namespace:=arm rviz2 (started in the
        # same namespace) reads /arm/markers and /arm/pose
        assert displays[cls]['Topic']['Value'] == topic
        assert TOPICS['/' + topic] == type_name
        # the node latches both: the displays must ask for transient local to see them
        assert displays[cls]['Topic']['Durability Policy'] == 'Transient Local'
        assert displays[cls]['Topic']['Reliability Policy'] == 'Reliable'
    topics = [d['Topic']['Value'] for d in displays.values() if 'Topic' in d]
    assert not [t for t in topics if t.startswith('/')], 'absolute names ignore namespace:='


SYSTEMD = PKG / 'systemd'
ENV_FILE = '/etc/orientation_node/orientation_node.env'
WORKSPACE = '/home/ros/orientation_ws'      # the env file's example workspace


def systemd_unit():
    import configparser
    unit = configparser.ConfigParser(strict=True, interpolation=None)
    unit.optionxform = str
    unit.read_string((SYSTEMD / 'orientation_node.service').read_text())
    return unit


def env_file():
    """Return the KEY=value assignments of the installed environment file, in order."""
    values = {}
    for line in (SYSTEMD / 'orientation_node.env').read_text().splitlines():
        if line.strip() and not line.startswith('#'):
            key, sep, value = line.partition('=')
            assert sep and key.isidentifier() and value == value.strip(), line
            values[key] = value
    return values


def exec_start_argv(unit):
    """Return ExecStart as the argv systemd runs ($$ is systemd's escape for $)."""
    import shlex
    return shlex.split(unit['Service']['ExecStart'].replace('$$', '$'))


def test_systemd_unit_is_valid_and_installed():
    from ament_index_python.packages import get_package_share_directory
    unit = systemd_unit()
    assert set(unit.sections()) == {'Unit', 'Service', 'Install'}
    assert unit['Unit']['After'] == 'network-online.target'
    assert unit['Unit']['Wants'] == 'network-online.target'
    assert unit['Service']['Restart'] == 'on-failure'
    # a refused configuration stops being restarted: 5 failed starts, 2 s apart, fit in
    # the interval (with systemd's default interval of 10 s they never would)
    burst = int(unit['Unit']['StartLimitBurst'])
    assert burst * float(unit['Service']['RestartSec']) < float(
        unit['Unit']['StartLimitIntervalSec']) and burst > 1
    assert unit['Service']['KillSignal'] == 'SIGINT'
    # ros2 run does not forward SIGINT: the node must get it from systemd itself
    assert unit['Service']['KillMode'] == 'control-group'
    assert 'ros2 run orientation_node orientation_node --ros-args --params-file' in (
        unit['Service']['ExecStart'])
    assert unit['Install']['WantedBy'] == 'multi-user.target'
    share = Path(get_package_share_directory('orientation_node'))
    # both files are installed (share/orientation_node/systemd/), as the README copies them
    for name in ('orientation_node.service', 'orientation_node.env'):
        assert (share / 'systemd' / name).read_text() == (SYSTEMD / name).read_text()
    assert (share / 'rviz' / 'orientation_node.rviz').is_file()


def test_systemd_unit_runs_as_a_user_with_its_environment_from_a_file():
    service = systemd_unit()['Service']
    assert service['User'] not in ('', 'root', '0')
    assert service['EnvironmentFile'] == ENV_FILE
    # nothing robot-specific written into the unit itself: no Environment= line at all
    assert 'Environment' not in service
    env = env_file()
    assert {'ROS_SETUP', 'ORIENTATION_NODE_PARAMS', 'ROS_DOMAIN_ID',
            'ROS_AUTOMATIC_DISCOVERY_RANGE'} <= set(env)
    assert 0 <= int(env['ROS_DOMAIN_ID']) <= 101
    # every variable ExecStart uses comes from the file
    import re
    used = set(re.findall(r'\$\{(\w+)\}', ' '.join(exec_start_argv(systemd_unit()))))
    assert used == {'ROS_SETUP', 'ORIENTATION_NODE_PARAMS'}


def workspace_root():
    """Return the colcon workspace the tests run from (this repository under `make test`)."""
    from ament_index_python.packages import get_package_prefix
    prefix = Path(get_package_prefix('orientation_node'))   # <ws>/install/orientation_node
    assert prefix.parent.name == 'install', f'{prefix}: not an isolated colcon install'
    return prefix.parent.parent


def test_systemd_env_file_paths_fit_a_colcon_workspace():
    """The defaults name a workspace's files: here (a colcon install too) they exist."""
    env = env_file()
    for key in ('ROS_SETUP', 'ORIENTATION_NODE_PARAMS'):
        assert env[key].startswith(WORKSPACE + '/install/'), key
        here = workspace_root() / env[key][len(WORKSPACE) + 1:]
        assert here.is_file(), f'{key}: {here} is not what a colcon build installs'


def test_systemd_exec_start_without_setup_script_is_one_line(tmp_path):
    argv = exec_start_argv(systemd_unit())
    env = dict(os.environ, ROS_SETUP=str(tmp_path / 'missing' / 'setup.bash'),
               ORIENTATION_NODE_PARAMS=str(tmp_path / 'params.yaml'))
    out = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 1
    assert out.stdout == ''
    assert out.stderr == (f'orientation_node.service: cannot read ROS_SETUP={env["ROS_SETUP"]} '
                          f'(set it in {ENV_FILE})\n')


def test_systemd_env_file_security_lines_give_the_enclave_the_readme_creates():
    """Uncommented, the SROS2 lines secure the node in its enclave: the unit has no --enclave."""
    import re
    assert '--enclave' not in systemd_unit()['Service']['ExecStart']
    commented = {}
    for line in (SYSTEMD / 'orientation_node.env').read_text().splitlines():
        if line.startswith('#ROS_SECURITY_'):
            key, _, value = line[1:].partition('=')
            commented[key] = value
    assert commented['ROS_SECURITY_ENABLE'] == 'true'
    assert commented['ROS_SECURITY_STRATEGY'] == 'Enforce'
    readme = pages.everything()
    created = re.findall(r'^ros2 security create_enclave \S+ (\S+)$', readme, re.M)
    assert created == [commented['ROS_SECURITY_ENCLAVE_OVERRIDE']]
    # the enclave the launch example uses is the same one
    assert f'enclave:={created[0]}\n' in readme


@pytest.mark.skipif(not shutil.which('systemd-analyze'), reason='needs systemd-analyze')
def test_systemd_analyze_accepts_the_unit(tmp_path):
    unit = tmp_path / 'orientation_node.service'
    unit.write_text((SYSTEMD / 'orientation_node.service').read_text())
    out = subprocess.run(['systemd-analyze', 'verify', str(unit)], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0 and out.stderr == '', out.stderr


def test_launch_and_config_are_installed():
    from ament_index_python.packages import get_package_share_directory
    share = Path(get_package_share_directory('orientation_node'))
    assert (share / 'launch' / 'orientation_node.launch.py').read_text() == LAUNCH.read_text()
    assert (share / 'config' / 'orientation_node.yaml').is_file()


def test_cube_svg_is_committed_current_and_valid():
    svg = cube_svg.render()
    assert (REPO / 'docs' / 'seed_cube.svg').read_text() == svg
    root = ET.fromstring(svg)
    assert root.tag.endswith('svg')
    texts = ' '.join(t.text or '' for t in root.iter() if t.tag.endswith('text'))
    assert 'F′ (1.310617, 0.195262, 0.494121)' in texts
    assert '0.804738 -0.310617  0.505879' in texts
    polygons = [e for e in root.iter() if e.tag.endswith('polygon')]
    assert len(polygons) == 6


def test_cube_svg_to_a_path_it_cannot_write_is_one_line(tmp_path, capsys):
    missing = tmp_path / 'no_such_folder' / 'cube.svg'
    assert cube_svg.main([str(missing)]) == 1
    out = capsys.readouterr()
    assert out.out == ''
    assert out.err == f"cube_svg: cannot write {str(missing)!r}: No such file or directory\n"
    assert not missing.parent.exists()


def makefile_colcon_env():
    """Return the environment the Makefile's build recipe gives colcon (COLCON_ENV)."""
    text = (REPO / 'Makefile').read_text()
    assert '$(COLCON_ENV) colcon build' in text
    (line,) = [line for line in text.splitlines() if line.startswith('COLCON_ENV :=')]
    return dict(word.split('=', 1) for word in line.split(':=', 1)[1].split())


def _colcon_build_tiny_package(tmp_path, extra_env):
    pkg = tmp_path / 'src' / 'tiny_pkg'
    (pkg / 'tiny_pkg').mkdir(parents=True)
    (pkg / 'tiny_pkg' / '__init__.py').write_text('')
    (pkg / 'resource').mkdir()
    (pkg / 'resource' / 'tiny_pkg').write_text('')
    (pkg / 'package.xml').write_text(
        '<?xml version="1.0"?>\n<package format="3"><name>tiny_pkg</name>'
        '<version>0.0.0</version><description>tiny</description>'
        '<maintainer email="a@b.invalid">a</maintainer><license>Apache-2.0</license>'
        '<export><build_type>ament_python</build_type></export></package>\n')
    (pkg / 'setup.py').write_text(
        'from setuptools import setup\n'
        "setup(name='tiny_pkg', version='0.0.0', packages=['tiny_pkg'], data_files=[\n"
        "    ('share/ament_index/resource_index/packages', ['resource/tiny_pkg']),\n"
        "    ('share/tiny_pkg', ['package.xml'])])\n")
    venv = Path(sys.prefix)
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE='1',
               AMENT_PREFIX_PATH=f'{venv}:{os.environ.get("AMENT_PREFIX_PATH", "")}')
    env.update(extra_env)
    out = subprocess.run(
        [str(venv / 'bin' / 'colcon'), '--log-base', str(tmp_path / 'log'), 'build',
         '--base-paths', str(tmp_path / 'src'), '--build-base', str(tmp_path / 'build'),
         '--install-base', str(tmp_path / 'install')],
        cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout + out.stderr


@pytest.mark.skipif(Path(sys.prefix) != REPO / '.venv',
                    reason="about the Makefile's build over .venv (not a ROS install)")
def test_first_build_prints_no_colcon_noise(tmp_path):
    """With the Makefile's COLCON_ENV, colcon over .venv prints neither warning."""
    quiet = _colcon_build_tiny_package(tmp_path / 'quiet', makefile_colcon_env())
    assert 'WARNING' not in quiet and 'stderr output' not in quiet, quiet
    assert 'byte-compiling' not in quiet
    # without it, the two messages the README used to leave unexplained
    noisy = _colcon_build_tiny_package(tmp_path / 'noisy', {})
    assert "AMENT_PREFIX_PATH doesn't contain any 'local_setup.*' files" in noisy
    assert 'byte-compiling is disabled' in noisy


def test_the_installed_files_point_to_pages_and_headings_that_exist():
    # a user reading a config, the unit or its env file is sent to a page of docs/: the
    # page exists and the quoted heading is one of its headings
    pointers = []
    for directory in ('config', 'systemd', 'launch', 'rviz'):
        for path in sorted((PKG / directory).iterdir()):
            text = ' '.join(line.lstrip('# ') for line in path.read_text().splitlines())
            pointers += [(path.name, page, heading) for page, heading in re.findall(
                r'(docs/[\w./-]+\.md)(?:, "([^"]+)")?', text)]
            assert 'README, "' not in text and 'the README, "' not in text, path.name
    assert len(pointers) >= 3, pointers
    for name, page, heading in pointers:
        assert (pages.REPO / page).is_file(), (name, page)
        if heading:
            assert f'## {heading}\n' in pages.text(page), (name, page, heading)


@pytest.mark.parametrize('option', ['-m', '-mdds', '-n', '-n4', '--numprocesses=2', '--dist=load'])
def test_make_test_refuses_markers_and_workers_in_pytest_args(option):
    # tools/run_tests.sh chooses them (the alone part must run with nothing beside it)
    out = subprocess.run([str(REPO / 'tools' / 'run_tests.sh'), '2', '', '-q', option, 'x'],
                         capture_output=True, text=True, timeout=30)
    assert out.returncode == 2 and out.stdout == ''
    assert out.stderr == (
        f'make test: PYTEST_ARGS must not choose markers or workers ({option}): the make '
        'targets choose them (TEST_JOBS=N, FAST_JOBS=N); for your own selection run '
        'python -m pytest test ... from orientation_node/ inside . ./env.sh\n')


def test_the_alone_part_of_make_test_finds_every_module_marked_alone():
    # run_tests.sh finds the second part's files by their text; the marker set any other
    # way (a conftest, a plugin) would leave a module out of both parts
    script = (REPO / 'tools' / 'run_tests.sh').read_text()
    assert "grep -l 'mark\\.alone' test/test_*.py" in script
    marked = {p.name for p in (PKG / 'test').glob('test_*.py') if 'mark.alone' in p.read_text()}
    assert marked >= {'test_node_load.py', 'test_node_signals.py', 'test_node_dead_clients.py',
                      'test_node_refused_starts.py'}
    assert 'alone' not in (PKG / 'test' / 'conftest.py').read_text()
