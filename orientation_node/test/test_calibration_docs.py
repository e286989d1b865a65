"""
docs/calibration.md as written: every ``$`` command it shows prints what the page says.

Each fenced block whose lines start with ``$ `` is a transcript: the commands run in
order, from a fresh folder that links the repository's tools/ (as the page runs them
from the repository root), and each one's output (stdout and stderr together) must be
the lines after it, literally. The validation table must be what
tools/calibration_table.py prints, the stream block must be a valid stream
configuration, and the other commands must name things that exist. No DDS.
"""

from pathlib import Path
import doctest
import re
import subprocess

import pytest
import yaml

from orientation_node.rules.stream_config import parse_stream, STREAM_PARAMETERS

REPO = Path(__file__).resolve().parents[2]
PAGE = REPO / 'docs' / 'calibration.md'
TEXT = PAGE.read_text()
BLOCKS = re.findall(r'^```\n(.*?)^```\n', TEXT, re.M | re.S)


def transcripts():
    """Return [(command, expected output lines)] of every block of ``$`` lines, in order."""
    steps = []
    for block in BLOCKS:
        if not block.startswith('$ '):
            continue
        for chunk in re.split(r'^\$ ', block, flags=re.M)[1:]:
            command, _, output = chunk.partition('\n')
            steps.append((command, output.rstrip('\n')))
    return steps


STEPS = transcripts()


def test_the_page_has_its_transcripts():
    commands = [c for c, _ in STEPS]
    assert 'python tools/synthetic_imu_bag.py demo_bag' in commands
    assert 'orientation-calibrate --bag demo_bag' in commands
    assert len(commands) >= 7


@pytest.fixture(scope='module')
def outputs(tmp_path_factory):
    folder = tmp_path_factory.mktemp('calibration_docs')
    (folder / 'tools').symlink_to(REPO / 'tools')
    done = []
    for command, _ in STEPS:
        out = subprocess.run(['bash', '-c', command], capture_output=True, text=True,
                             cwd=folder, timeout=300)
        done.append((out.stdout + out.stderr).rstrip('\n'))
    return done


# seconds: every command is a process of its own, as the user's shell runs it; and on one
# pytest-xdist worker, so that the commands run once
@pytest.mark.slow
@pytest.mark.xdist_group('calibration_docs')
@pytest.mark.parametrize('index', range(len(STEPS)), ids=[c for c, _ in STEPS])
def test_each_command_prints_what_the_page_shows(outputs, index):
    command, expected = STEPS[index]
    assert outputs[index] == expected, command


@pytest.mark.slow   # 18 bags written and read back through the installed script
def test_the_validation_table_is_what_the_tool_prints():
    start = TEXT.index('<!-- table: python tools/calibration_table.py -->\n')
    end = TEXT.index('<!-- end of table -->')
    shown = TEXT[start:end].split('\n', 1)[1].rstrip('\n')
    out = subprocess.run(['python', 'tools/calibration_table.py'], capture_output=True,
                         text=True, cwd=REPO, timeout=600, check=True)
    assert out.stdout.rstrip('\n') == shown
    assert '**outside**' not in shown


def test_the_stream_block_shown_is_a_valid_stream():
    _, output = next(step for step in STEPS if step[0] == 'orientation-calibrate --bag demo_bag')
    block = output[output.index('/**:'):output.index('URDF:')]
    params = yaml.safe_load(block)['/**']['ros__parameters']
    (name,) = params['streams']
    values = {spec.name: spec.default for spec in STREAM_PARAMETERS}
    for key, value in params[name].items():
        if key == 'mount':
            values.update({f'mount.{k}': v for k, v in value.items()})
        else:
            values[key] = value
    config = parse_stream(name, values)
    assert config.frame_id == 'base_link'


def test_the_node_command_names_the_installed_node():
    block = next(b for b in BLOCKS if '--params-file imu_mount.yaml' in b and 'install/' in b)
    # the start script runs in the environment env.sh sets (without it: ModuleNotFoundError)
    first, line = block.splitlines()
    assert first == '. ./env.sh' and line.startswith('install/')
    assert (REPO / line.split()[0]).exists()


def test_what_the_page_writes_in_the_repository_root_is_ignored_by_git():
    # the bags its commands write and the parameters file it has the user make
    # (each once: the page may name one twice)
    written = sorted({f'{bag}/' for bag in re.findall(r'synthetic_imu_bag\.py ([\w.]+)', TEXT)}
                     | {'imu_mount.yaml'})
    assert {'demo_bag/', 'still_bag/', 'long/'} <= set(written), written
    out = subprocess.run(['git', 'check-ignore', '--no-index', *written], capture_output=True,
                         text=True, cwd=REPO, timeout=60)
    assert sorted(out.stdout.split()) == written, out.stderr


def test_the_python_example_runs_as_shown():
    examples = doctest.DocTestParser().get_examples(TEXT)
    assert len(examples) >= 5
    result = doctest.testfile(str(PAGE), module_relative=False, verbose=False)
    assert result.failed == 0 and result.attempted == len(examples)
