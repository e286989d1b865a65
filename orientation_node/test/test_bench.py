"""
`make bench`'s verdicts and what it writes, without measuring anything.

The bench itself is never run by the tests (timing is for `make bench`); these check
the mechanism every section reports through: bench/targets.py (met or MISSED per
stated target) and bench/report.py (printed lines, the untracked report, and the
tracked docs and README headline only when asked), and that the math section's floor
(bench/floor.py) computes the library's very floats.
"""

import math
from pathlib import Path
import random
import re
import sys

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / 'bench'))

import floor  # noqa: E402
import report  # noqa: E402
from targets import Target, Targets  # noqa: E402
import pages  # noqa: E402

import orientation_node.rotation as rot  # noqa: E402


def sample_targets():
    targets = Targets()
    targets.check('topic', 'a topic round trip against a bare relay\'s', 1.24, '<=', 1.10,
                  unit='x')
    targets.check('math_floor', 'every library op within', 1.29, '<=', 1.5, unit='x')
    targets.check('math_transforms3d', 'faster than transforms3d by', 1.6, '>', 1.0, unit='x')
    targets.check('service', 'a service call against a bare server\'s', 1.05, '<=', 1.05,
                  unit='x')
    targets.check('throughput', 'zero-loss rate', 2000, '>=', 3000, unit='msg/s')
    targets.check('batch_10k', 'rotate_points, 10 000 points, against a bare echo', 0.95, '<=',
                  1.10, unit='x')
    targets.check('batch_100k', 'rotate_points, 100 000 points, against a bare echo', 1.02,
                  '<=', 1.10, unit='x')
    return targets


#: The summary of sample_targets(): the missed ones by their words, value and target.
MISSED_SUMMARY = ("5 of 7 targets met; missed: a topic round trip against a bare relay's "
                  '1.24x (target <= 1.10x); zero-loss rate 2000 msg/s (target >= 3000 msg/s)')


def test_each_target_is_met_or_missed_as_its_relation_says():
    targets = sample_targets()
    assert [t.verdict for t in targets.items] == ['MISSED', 'met', 'met', 'met', 'MISSED',
                                                  'met', 'met']
    assert targets.summary() == MISSED_SUMMARY
    assert Target('x', 'x', 1.0, '<', 1.0).met is False          # the boundary of <
    assert Target('x', 'x', 1.0, '<=', 1.0).met is True
    assert Target('x', 'x', math.nan, '<=', 1.0).met is False     # a failed measurement


def test_the_printed_lines_say_met_or_missed_with_value_and_target():
    lines = sample_targets().report()
    assert lines[0] == ("MISSED a topic round trip against a bare relay's: 1.24x "
                        '(target <= 1.10x)')
    assert lines[1] == 'met    every library op within: 1.29x (target <= 1.50x)'
    assert lines[4] == 'MISSED zero-loss rate: 2000 msg/s (target >= 3000 msg/s)'
    assert lines[-1] == MISSED_SUMMARY


def test_targets_are_checked_once_with_a_known_relation_and_unit():
    targets = sample_targets()
    with pytest.raises(ValueError, match="target 'topic' is checked twice"):
        targets.check('topic', 'again', 1.0, '<=', 1.1)
    with pytest.raises(ValueError, match="relation '=<' is not one of"):
        Target('x', 'x', 1.0, '=<', 1.0)
    with pytest.raises(ValueError, match="unit 'us' is not one of"):
        Target('x', 'x', 1.0, '<', 1.0, unit='us')


def test_headline_says_what_was_measured_against_which_target():
    line = report.headline_line('2026-12-15 21:00', sample_targets())
    assert line.startswith('Headline of the last full `make bench-docs` run (2026-12-15 21:00): '
                           + MISSED_SUMMARY + '. The headline figures: ')
    assert ("a topic round trip against a bare relay's 1.24x (target <= 1.10x: MISSED)"
            in line)
    assert "a service call against a bare server's 1.05x (target <= 1.05x: met)" in line
    assert line.endswith('[docs/benchmarks.md](docs/benchmarks.md).\n')


def _tracked_copies(tmp_path):
    docs, readme = tmp_path / 'benchmarks.md', tmp_path / 'README.md'
    docs.write_text('old docs\n')
    readme.write_text('intro\n<!-- bench:start -->\nold headline\n<!-- bench:end -->\nrest\n')
    return docs, readme


def test_make_bench_writes_only_its_untracked_report(tmp_path, capsys):
    docs, readme = _tracked_copies(tmp_path)
    results = tmp_path / 'results' / 'benchmarks.md'
    report.finish(['Measured now.', '### A\n\ntable'], sample_targets(), 'now', False,
                  results=str(results), docs=str(docs), readme=str(readme))
    assert docs.read_text() == 'old docs\n'
    assert 'old headline' in readme.read_text()
    text = results.read_text()
    assert text.startswith('# Benchmarks\n\nMeasured now.\n\n### Targets\n\n| target |')
    assert '| zero-loss rate | 2000 msg/s | >= 3000 msg/s | MISSED |' in text
    out = capsys.readouterr().out
    assert 'MISSED zero-loss rate: 2000 msg/s (target >= 3000 msg/s)' in out
    assert 'are unchanged (make bench-docs rewrites them)' in out


def test_write_docs_rewrites_docs_and_headline(tmp_path):
    docs, readme = _tracked_copies(tmp_path)
    results = tmp_path / 'results' / 'benchmarks.md'
    report.finish(['Measured now.'], sample_targets(), 'now', True,
                  results=str(results), docs=str(docs), readme=str(readme))
    assert docs.read_text() == results.read_text()
    text = readme.read_text()
    assert text.startswith('intro\n<!-- bench:start -->\nHeadline of the last')
    assert text.endswith('<!-- bench:end -->\nrest\n') and 'old headline' not in text


def test_every_report_ends_with_the_hand_written_analysis(tmp_path):
    docs, readme = _tracked_copies(tmp_path)
    results = tmp_path / 'results' / 'benchmarks.md'
    report.finish(['Measured now.'], sample_targets(), 'now', True,
                  results=str(results), docs=str(docs), readme=str(readme))
    analysis = (REPO / 'docs' / 'design' / 'where-the-time-goes.md').read_text()
    assert analysis.startswith('### Where the time goes\n')
    assert results.read_text().endswith('\n\n' + analysis)
    assert docs.read_text() == results.read_text()


@pytest.mark.parametrize('argv,error', [
    (['--only', 'lidar'],
     '--only lidar: sections are math, node, cpu, soak, stall, sensors, startup'),
    (['--only', ','], '--only (empty): sections are'),
    (['--write-docs', '--only', 'node'], '--write-docs needs a full run'),
])
def test_bench_usage_errors_are_one_line(argv, error, capsys):
    with pytest.raises(SystemExit) as exit_info:
        report.parse_args(argv)
    assert exit_info.value.code == 2
    assert error in capsys.readouterr().err


def test_bench_options():
    assert report.parse_args([]).only == list(report.SECTIONS)
    assert report.parse_args(['--only', 'node,startup']).only == ['node', 'startup']
    assert report.parse_args(['--write-docs']).write_docs is True


def test_make_bench_leaves_tracked_files_and_bench_docs_writes_them():
    makefile = (REPO / 'Makefile').read_text()
    bench = re.search(r'^bench: .*\n\t(.*)$', makefile, re.M).group(1)
    docs = re.search(r'^bench-docs: .*\n\t(.*)$', makefile, re.M).group(1)
    assert bench.endswith('python bench/run_bench.py $(BENCH_ARGS)')
    assert '--write-docs' not in bench
    assert docs.endswith('python bench/run_bench.py --write-docs')
    assert 'bench/results/' in (REPO / '.gitignore').read_text().split()
    assert report.RESULTS == str(REPO / 'bench' / 'results' / 'benchmarks.md')


README = pages.text('README.md')
BENCH = pages.section(pages.text('docs/development.md'), '## make bench')


def test_the_example_verdict_line_is_what_make_bench_prints():
    (example,) = [b for b in pages.code_blocks(BENCH) if b.startswith(('MISSED ', 'met '))]
    target = Target('topic', 'a node topic round trip (default executor) against a bare '
                    "rclpy relay's", 1.24, '<=', 1.10, unit='x')
    assert example == target.line() + '\n'


def test_readme_headline_matches_the_committed_docs():
    headline = re.search(r'<!-- bench:start -->\n(.*)\n<!-- bench:end -->', README).group(1)
    # the stamp of the full run, then perhaps which sections a later partial run gave
    stamp = re.match(r'Headline of the last full `make bench-docs` run \(([\d-]+ [\d:]+)'
                     r'(?:; [^()]+)?\): (\d+) of (\d+) targets met', headline)
    assert stamp, headline
    # written by report.headline_line: the summary, then the headline figures
    assert '. The headline figures: ' in headline, headline
    docs = (REPO / 'docs' / 'benchmarks.md').read_text()
    summary = headline.split('): ', 1)[1].split('. The headline figures: ')[0]
    assert f'\n\n{summary}.\n' in docs, summary     # the same run's verdicts, word for word
    assert f'Measured {stamp.group(1)} on ' in docs
    clauses = re.findall(r'(\d+(?:\.\d+)?)x \(target (<=|>) (\d+\.\d+)x: (met|MISSED)\)',
                         headline)
    assert len(clauses) == len(report.HEADLINE)
    for value, relation, limit, verdict in clauses:
        assert Target('k', 'w', float(value), relation, float(limit)).verdict == verdict
        # the figure is the committed run's (its tables round to 2 or fewer decimals)
        figures = [float(n) for n in re.findall(r'\d+\.\d+', docs)]
        assert any(abs(f - float(value)) < 0.006 for f in figures), value


def test_the_section_table_is_every_section_of_only():
    assert 'make bench BENCH_ARGS="--only node"\n' in pages.code_blocks(BENCH)
    rows = re.findall(r'^\| `(\w+)` \|', BENCH, re.M)
    assert rows == list(report.SECTIONS)


def _floor_cases(rng):
    """Yield (floor function, its arguments, the library call it stands for) at random."""
    def q():
        return tuple(rng.uniform(-1.0, 1.0) for _ in range(4))

    def v():
        return tuple(rng.uniform(-3.0, 3.0) for _ in range(3))
    a, b, p, angle, t = q(), q(), v(), rng.uniform(-7.0, 7.0), rng.random()
    m = rot.quaternion_to_matrix(a)
    ua, ub = rot.normalize(a), rot.normalize(b)
    yield floor.axis_angle_to_matrix, (p, angle), lambda: rot.axis_angle_to_matrix(p, angle)
    yield floor.axis_angle_to_quaternion, (p, angle), lambda: rot.axis_angle_to_quaternion(
        p, angle)
    yield floor.quaternion_to_axis_angle, (a,), lambda: rot.quaternion_to_axis_angle(a)
    yield floor.quaternion_to_matrix, (a,), lambda: rot.quaternion_to_matrix(a)
    yield floor.matrix_to_quaternion, (m,), lambda: rot.matrix_to_quaternion(m)
    yield floor.matrix_to_axis_angle, (m,), lambda: rot.matrix_to_axis_angle(m)
    for seq in ('xyz', 'ZYX', 'zxz', 'ZXZ'):
        yield (getattr(floor, f'euler_to_quaternion_{seq}'), (p,),
               lambda seq=seq: rot.euler_to_quaternion(p, seq))
        yield (getattr(floor, f'quaternion_to_euler_{seq}'), (a,),
               lambda seq=seq: rot.quaternion_to_euler(a, seq))
    yield floor.multiply, (a, b), lambda: rot.multiply(a, b)
    yield floor.conjugate, (a,), lambda: rot.conjugate(a)
    yield floor.inverse, (a,), lambda: rot.inverse(a)
    yield floor.normalize, (a,), lambda: rot.normalize(a)
    yield floor.rotate, (a, p), lambda: rot.rotate(a, p)
    yield floor.compose, (a, b), lambda: rot.compose(a, b, 'moving')
    yield floor.compose, (ua, ub), lambda: rot.compose(ua, ub, 'moving')
    yield floor.slerp, (a, b, t), lambda: rot.slerp(a, b, t)
    yield floor.rotation_vector_to_quaternion, (p,), lambda: rot.rotation_vector_to_quaternion(p)
    yield floor.quaternion_to_rotation_vector, (a,), lambda: rot.quaternion_to_rotation_vector(a)


def test_the_floor_computes_the_librarys_floats():
    # bench/floor.py: each op's formula without checks, in the library's operations, so on
    # ordinary inputs the same floats (what makes ours / floor the cost of the checks alone)
    rng = random.Random('floor')
    names = set()
    for _ in range(2000):
        for func, args, ours in _floor_cases(rng):
            assert repr(func(*args)) == repr(ours()), (func.__name__, args)   # bit for bit
            names.add(func.__name__)
    public = {n for n in dir(floor) if not n.startswith('_') and callable(getattr(floor, n))}
    assert names == public
