"""
``make mutation``: mutation testing of the library modules with mutmut.

Each module is mutated against the tests that cover it (not the whole suite): the
module's files are copied with the package into ``build/mutation/<module>/`` and
mutmut (pinned in requirements-mutation.txt) runs there, so the work tree is never
touched. mutmut records which of the named tests reach each function and runs only
those for that function's mutants. The score is killed / (mutants - skipped): a
surviving mutant and one that no named test reaches both count against it.

The per-module scores and every surviving mutant (its diff, and for the ones that
are equivalent the reason, from tools/mutation_equivalents.py) go to
docs/mutation.md. Exit status 1 when a module scores below the threshold or a
survivor has no recorded reason; the report is written either way.

Run inside ``. ./env.sh`` (parameters.py and conversions.py import rclpy):

    python tools/mutation.py                  # every module, writes docs/mutation.md
    python tools/mutation.py policy.py        # just these (prints, docs untouched)
    python tools/mutation.py --merge policy.py   # just these, into docs/mutation.md
    python tools/mutation.py --merge --again policy.py   # its last run's survivors again
"""

import argparse
import ast
from concurrent.futures import ThreadPoolExecutor
from datetime import datetime
import json
import os
from pathlib import Path
import re
import shutil
import subprocess
import sys
import time

REPO = Path(__file__).resolve().parents[1]
PKG = REPO / 'orientation_node'
WORK = REPO / 'build' / 'mutation'
REPORT = REPO / 'docs' / 'mutation.md'
THRESHOLD = 95.0

sys.path.insert(0, str(REPO / 'tools'))
from mutation_equivalents import EQUIVALENT  # noqa: E402

# module: (the files mutmut mutates, relative to the package directory; the tests run),
# the largest last
MODULES = {
    'policy.py': (['orientation_node/rules/policy.py'],
                  ['test/test_policy.py', 'test/test_doctests.py']),
    'conversions.py': (['orientation_node/ros/conversions.py',
                        'orientation_node/rules/layouts.py'],
                       ['test/test_conversions.py']),
    'rclpy_private.py': (['orientation_node/ros/rclpy_private.py'],
                         ['test/test_rclpy_private.py']),
    'parameters.py': (['orientation_node/rules/parameters.py',
                       'orientation_node/ros/parameters.py'],
                      ['test/test_parameters.py', 'test/test_given_parameters.py']),
    'convert.py': (['orientation_node/cli/convert.py'], ['test/test_convert.py']),
    'reframe.py': (['orientation_node/rules/reframe.py'], ['test/test_reframe.py']),
    'cloud.py': (['orientation_node/rules/cloud.py'], ['test/test_cloud.py']),
    'stream_config.py': (['orientation_node/rules/stream_config.py'],
                         ['test/test_stream_config.py']),
    'transformations.py': (['orientation_node/transformations.py'],
                           ['test/test_transformations.py', 'test/test_doctests.py']),
    'rotation/': (['orientation_node/rotation/*.py'],
                  ['test/test_rotation.py', 'test/test_rotation_edges.py',
                   'test/test_rotation_properties.py', 'test/test_rotation_arguments.py',
                   'test/test_rotation_overflow.py', 'test/test_rotation_values.py',
                   'test/test_rotation_fast_paths.py', 'test/test_alignment.py',
                   'test/test_doctests.py']),
}
# Modules whose tests start rclpy in the test process: a process forked from one that
# already ran rclpy hangs in rclpy.init, so their mutants are forked from a server that
# only collected the tests (mutmut's forkserver isolation; slower, but each is real).
FORKSERVER = {'parameters.py', 'rclpy_private.py'}
# These run what a user's shell runs (a bare interpreter with no venv, `. ./env.sh` in the
# repository, the installed script): they cannot import mutmut's trampoline in a mutated
# module, or do not run the mutated copy at all. What they check is where the code runs,
# not what it computes.
OUTSIDE_TESTS = ['test/test_rotation.py::test_imports_without_ros_or_numpy',
                 'test/test_conversions.py::test_converter_runs_without_ros',
                 'test/test_convert.py::test_on_path_after_sourcing_env_sh',
                 'test/test_convert.py::test_ros2_run_location_still_installed']
FRESH = 'killed in a fresh process'
KILLED = {'killed', 'timeout', 'caught by type check', 'segfault', FRESH}
# Read by the tests at the package's parent (README.md, docs/): copied next to it.
REPO_FILES = ['README.md', 'docs']
# tools/mutation_select.py (the pytest plugin that collects the named tests at once) goes here
PLUGINS = 'pytest_plugins'


def _deselect_args():
    return [arg for test in OUTSIDE_TESTS for arg in ('--deselect', test)]


def _ignore(directory, names):
    return [n for n in names if n in ('__pycache__', '.pytest_cache', '.hypothesis')
            or n.endswith('.egg-info')]


def _prepare(root, name, only, tests):
    """Copy the package into a fresh work directory with mutmut's configuration."""
    work = root / name.rstrip('/').replace('.py', '')
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(PKG, work, ignore=_ignore)
    for entry in REPO_FILES:
        source = REPO / entry
        if source.is_dir():
            shutil.copytree(source, work / entry, ignore=_ignore)
        else:
            shutil.copy2(source, work / entry)
    also = sorted(p.name for p in work.iterdir() if p.name not in ('orientation_node', 'test'))
    plugins = work / PLUGINS
    plugins.mkdir()
    shutil.copy2(REPO / 'tools' / 'mutation_select.py', plugins)

    def toml_list(values):
        return '[' + ', '.join(f'"{v}"' for v in values) + ']'
    # one order, the tests of where the code runs left out
    pytest_args = ['-p', 'no:randomly', '-p', 'no:cacheprovider', '-p', 'mutation_select', '-q',
                   *_deselect_args()]
    (work / 'pyproject.toml').write_text(
        '[tool.mutmut]\n'
        'source_paths = ["orientation_node"]\n'
        f'only_mutate = {toml_list(only)}\n'
        f'also_copy = {toml_list(also)}\n'
        f'pytest_add_cli_args_test_selection = {toml_list(tests)}\n'
        f'pytest_add_cli_args = {toml_list(pytest_args)}\n'
        + ('process_isolation = "forkserver"\n' if name in FORKSERVER else ''))
    return work


def _env(work, **more):
    """Return the environment of mutmut and its tests in ``work``."""
    path = os.pathsep.join(p for p in (str(work / PLUGINS), os.environ.get('PYTHONPATH')) if p)
    return dict(os.environ, PYTHONDONTWRITEBYTECODE='1', PYTHONPATH=path, **more)


def _functions_of(work, only):
    """Return {mutmut function name: its AST dump} for the files ``only`` names in ``work``."""
    found = {}
    for pattern in only:
        for path in sorted(work.glob(pattern)):
            for node in ast.parse(path.read_text()).body:
                inner = node.body if isinstance(node, ast.ClassDef) else [node]
                for f in inner:
                    if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef)):
                        name = (f'x\u01c1{node.name}\u01c1{f.name}' if node is not f
                                else f'x_{f.name}')
                        found[f'{path.relative_to(work)}:{name}'] = ast.dump(f)
    return found


def _refresh(work, only):
    """
    Bring the last run's copy in ``work`` up to date; return its survivors to test again.

    The package (sources and tests) and the repository files are copied over it with
    their times, so mutmut regenerates only the mutants of a source that changed since
    (those of a function whose code changed become untested). Returned: the mutants that
    survived in functions that did not change, to be run against the current tests; the
    rest keep their verdicts (killed mutants stay killed: tests were added or sharpened).
    """
    before = _functions_of(work, only)
    shutil.copytree(PKG, work, ignore=_ignore, dirs_exist_ok=True)
    for entry in REPO_FILES:
        source = REPO / entry
        if source.is_dir():
            shutil.copytree(source, work / entry, ignore=_ignore, dirs_exist_ok=True)
        else:
            shutil.copy2(source, work / entry)
    after = _functions_of(work, only)
    changed = {name for name in before if after.get(name) != before[name]}
    survivors = []
    for meta in (work / 'mutants').rglob('*.py.meta'):
        path = str(meta.relative_to(work / 'mutants'))[:-len('.meta')]
        codes = json.loads(meta.read_text())['exit_code_by_key']
        survivors += [key for key, code in codes.items()
                      if code is not None and _status(code) not in KILLED
                      and _status(code) not in UNTESTED
                      and f'{path}:{_function(key)}' not in changed]
    return survivors


_AGAIN = ' (its survivors rerun; the whole run: '


def _status(code):
    from mutmut.stats import status_by_exit_code
    return status_by_exit_code[code]


def _run(work, jobs, names=()):
    """Run mutmut in ``work`` (on the mutants ``names`` only, if any): its exit code, output."""
    out = subprocess.run([sys.executable, '-m', 'mutmut', 'run', '--max-children', str(jobs),
                          *names],
                         cwd=work, capture_output=True, text=True,
                         env=_env(work))
    return out.returncode, out.stdout + out.stderr


_IMPORT_TIME = r"""
import importlib, json, os, sys
os.environ['MUTANT_UNDER_TEST'] = 'stats'
sys.path.insert(0, 'mutants')
from mutmut.state import state
for name in sys.argv[1:]:
    importlib.import_module(name)
print(json.dumps(sorted(state()._stats)))
"""


def _import_time_functions(work, modules):
    """Return the functions of ``modules`` that run while they are imported (mutmut names)."""
    out = subprocess.run([sys.executable, '-c', _IMPORT_TIME, *modules], cwd=work,
                         capture_output=True, text=True, check=True)
    return set(json.loads(out.stdout))


def _recheck(work, names, tests, jobs):
    """
    Run each mutant in ``names`` in a fresh process against all of ``tests``.

    mutmut forks each mutant from a process that has already imported the module, so a
    mutant of a function that runs only at import (a table built once) is never
    executed there; a fresh process imports the mutated module with the mutant active.
    Return {name: True if a test failed}.
    """
    args = [sys.executable, '-m', 'pytest', '-x', '-q', '-p', 'no:randomly',
            '-p', 'no:cacheprovider', *_deselect_args(), *tests]

    def one(name):
        env = _env(work, MUTANT_UNDER_TEST=name)
        out = subprocess.run(args, cwd=work / 'mutants', env=env, capture_output=True)
        return name, out.returncode != 0

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return dict(pool.map(one, names))


def _results(work):
    """Return [(file, mutant name, status, diff)] read from mutmut's records in ``work``."""
    here = os.getcwd()
    os.chdir(work)
    try:
        from mutmut.configuration import reset_config
        from mutmut.mutation.data import SourceFileMutationData
        from mutmut.mutation.diff_apply import get_diff_for_mutant
        from mutmut.stats import status_by_exit_code
        from mutmut.utils.file_utils import walk_mutatable_files
        reset_config()
        rows = []
        for path in sorted(walk_mutatable_files()):
            data = SourceFileMutationData(path=path)
            data.load()
            for key, code in sorted(data.exit_code_by_key.items(), key=_natural):
                status = status_by_exit_code[code]
                diff = '' if status in KILLED or status in UNTESTED else \
                    get_diff_for_mutant(key, path=path)
                rows.append((str(path), key, status, diff))
        return rows
    finally:
        os.chdir(here)


def _rechecked(work, rows, tests, jobs):
    """Return ``rows`` with the import-time survivors rerun in a fresh process (_recheck)."""
    modules = sorted({path[:-3].replace('/', '.').removesuffix('.__init__')
                      for path, *_ in rows})
    at_import = _import_time_functions(work, modules)
    again = [key for _, key, status, _ in rows
             if status not in KILLED and status not in UNTESTED
             and key.rpartition('__mutmut_')[0] in at_import]
    verdict = _recheck(work, again, tests, jobs) if again else {}
    return [(path, key, FRESH if verdict.get(key) else status, '' if verdict.get(key) else diff)
            for path, key, status, diff in rows]


def _natural(item):
    name = item[0]
    base, _, number = name.rpartition('__mutmut_')
    return (base, int(number) if number.isdigit() else 0)


def _changed_lines(diff):
    """Return the (removed, added) source lines of a unified diff, stripped."""
    lines = [line for line in diff.splitlines() if not line.startswith(('---', '+++', '@@'))]
    removed = tuple(line[1:].strip() for line in lines if line.startswith('-'))
    added = tuple(line[1:].strip() for line in lines if line.startswith('+'))
    return removed, added


def _function(key):
    """Return the function a mutant belongs to, as mutmut names it (x_name, xǁClassǁname)."""
    return key.rpartition('.')[2].rpartition('__mutmut_')[0]


def _entry(path, key, diff):
    """Return the recorded reason (an EQUIVALENT entry) that matches a survivor, or None."""
    removed, added = _changed_lines(diff)
    for entry in EQUIVALENT:
        if (entry['file'] == path and entry['function'] == _function(key)
                and tuple(entry['before']) == removed and tuple(entry['after']) == added):
            return entry
    return None


def _reason(path, key, diff):
    entry = _entry(path, key, diff)
    return entry['why'] if entry else None


def _stale(rows):
    """
    Return the recorded reasons for the files of ``rows`` that match none of its survivors.

    Only functions whose mutants were all tested are judged (a stopped run leaves some).
    """
    files = {path for path, *_ in rows}
    untested = {(path, _function(key)) for path, key, status, _ in rows if status in UNTESTED}
    used = [_entry(path, key, diff) for path, key, status, diff in rows
            if status not in KILLED and status not in UNTESTED]
    return [e for e in EQUIVALENT if e['file'] in files
            and (e['file'], e['function']) not in untested and not any(e is u for u in used)]


UNTESTED = ('skipped', 'not checked')   # 'not checked': a run stopped before it got there


def _score(rows):
    counted = [r for r in rows if r[2] not in UNTESTED]
    killed = sum(1 for r in counted if r[2] in KILLED)
    return killed, len(counted), (100.0 * killed / len(counted) if counted else 100.0)


def _commit():
    """Return the short hash of the work tree's HEAD ('+ changes' when it has any)."""
    def git(*args):
        return subprocess.run(['git', *args], cwd=REPO, capture_output=True,
                              text=True).stdout.strip()
    head = git('rev-parse', '--short', 'HEAD') or 'unknown'
    dirty = git('status', '--porcelain', '--', 'orientation_node')
    return head + (' + uncommitted changes' if dirty else '')


_HEAD = """# Mutation testing

Written by `make mutation` (tools/mutation.py, mutmut {version}); do not edit by hand.
`python tools/mutation.py --merge MODULE...` (inside `. ./env.sh`) reruns some modules and
replaces just their rows and sections; each row says when and on which commit it ran.
With `--again` only the survivors of a module's last run (its copy in build/mutation/) are
tested again, against the current tests; its row then names the whole run it continues.

Each module is mutated against the tests that cover it (listed below); a mutant counts as
killed when one of those tests fails. Score = killed / mutants; a surviving mutant and one
that no listed test reaches both count against it. The bar is {threshold:g} % per module.
Every survivor is listed with its diff; the ones that change no observable result within
the documented accuracy say why (reasons are kept in tools/mutation_equivalents.py,
matched by function and changed lines).

| module | tests | mutants | killed | survived | score | run |
|---|---|---|---|---|---|---|
"""


def _row(name, rows, tests, stamp):
    """Return the module's table row."""
    tests_text = ', '.join(f'`{t[5:]}`' for t in tests)
    if rows is None:
        return (f'| `{name}` | {tests_text} | mutmut failed (a selected test fails '
                f'unmutated) | | | | {stamp} |')
    killed, total, score = _score(rows)
    unchecked = sum(1 for r in rows if r[2] == 'not checked')
    partial = (f' over the {total} tested; {unchecked} not tested (the run was stopped; '
               'mutmut tests the quickest first)') if unchecked else ''
    return (f'| `{name}` | {tests_text} | {total} | {killed} | {total - killed} | '
            f'{score:.1f} %{partial} | {stamp} |')


def _section(name, rows):
    """Return the module's section: every survivor with its diff and reason."""
    if rows is None:
        return f'<!-- module {name} -->\n## `{name}`: mutmut failed\n<!-- end {name} -->'
    survivors = [r for r in rows if r[2] not in KILLED and r[2] not in UNTESTED]
    lines = [f'<!-- module {name} -->', f'## `{name}`: {len(survivors)} surviving', '']
    if not survivors:
        lines.append('No survivors.')
    for path, key, status, diff in survivors:
        why = _reason(path, key, diff)
        lines += [f'### `{key.rpartition(".")[2]}` ({path}, {status})', '',
                  '```diff', diff.strip('\n'), '```', '',
                  f'Equivalent: {why}' if why else 'NOT EXPLAINED: a test should kill it.', '']
    return '\n'.join(lines).rstrip('\n') + f'\n<!-- end {name} -->'


def _old_parts(text):
    """Return ({module: row}, {module: section}) of an earlier report."""
    rows = {}
    for line in text.splitlines():
        found = re.match(r'\| `([^`]+)` \|', line)
        if found and found.group(1) in MODULES:
            rows[found.group(1)] = line
    sections = {m.group(1): m.group(0) for m in
                re.finditer(r'<!-- module (\S+) -->\n.*?<!-- end \1 -->', text, re.S)}
    return rows, sections


_TOTAL = re.compile(r'^The last full run .*$', re.M)


def _report(done, old_text='', total=None):
    """
    Return docs/mutation.md's text: ``done`` maps module -> (row, section).

    Modules not in ``done`` keep their row and section from ``old_text``; so does the line
    with the time of the last full run unless ``total`` gives a new one.
    """
    old_rows, old_sections = _old_parts(old_text)
    names = [n for n in MODULES if n in done or n in old_rows]
    head = _HEAD.format(version=_mutmut_version(), threshold=THRESHOLD)
    table = '\n'.join(done[n][0] if n in done else old_rows[n] for n in names)
    found = _TOTAL.search(old_text)
    total = total or (found.group(0) if found else '')
    sections = '\n\n'.join(done[n][1] if n in done else old_sections.get(n, '') for n in names)
    return head + table + '\n\n' + (total + '\n\n' if total else '') + sections + '\n'


def _mutmut_version():
    from importlib.metadata import version
    return version('mutmut')


def main(argv=None):
    parser = argparse.ArgumentParser(prog='tools/mutation.py', description=__doc__.split('\n')[1])
    parser.add_argument('modules', nargs='*', metavar='MODULE',
                        help=f'subset of {", ".join(MODULES)} (then docs/mutation.md is kept)')
    parser.add_argument('--jobs', type=int, default=2, help='mutants tested at once')
    parser.add_argument('--merge', action='store_true',
                        help='write the modules run into docs/mutation.md, keeping the others')
    parser.add_argument('--rerender', action='store_true',
                        help='no new run: rewrite the sections of the last run (e.g. with new '
                             'reasons in tools/mutation_equivalents.py)')
    parser.add_argument('--again', action='store_true',
                        help='no new copy: rerun only the survivors of the last run (and the '
                             'mutants of functions changed since) against the current tests')
    parser.add_argument('--deselect', action='append', default=[], metavar='NODEID',
                        help='leave this test out too (a test failing on main blocks mutmut)')
    parser.add_argument('--work', type=Path, default=WORK,
                        help=f'where the copies are made (default {WORK.relative_to(REPO)})')
    args = parser.parse_args(argv)
    OUTSIDE_TESTS.extend(args.deselect)
    unknown = [m for m in args.modules if m not in MODULES]
    if unknown:
        parser.error(f'unknown module {unknown[0]!r}; choose from {", ".join(MODULES)}')
    chosen = args.modules or list(MODULES)
    commit = _commit()     # of the sources the copies are made from (taken before the first)
    started, load = datetime.now(), os.getloadavg()[0]
    began_all = time.monotonic()
    done = {}
    failed = []
    old_rows, _ = _old_parts(REPORT.read_text() if REPORT.exists() else '')
    for name in chosen:
        only, tests = MODULES[name]
        began = time.monotonic()
        if args.rerender:
            # the copy and mutmut's verdicts of the last run stay; only the reasons are new
            work = args.work / name.rstrip('/').replace('.py', '')
            code, output = (0, '') if (work / 'mutants').is_dir() else (1, f'no {work}')
            saved = work / 'run.txt'
            stamp = saved.read_text().strip() if saved.is_file() else \
                old_rows.get(name, '|  |').rstrip(' |').rpartition('| ')[2]
        else:
            work = args.work / name.rstrip('/').replace('.py', '')
            again = args.again and (work / 'mutants').is_dir()
            if again:   # a run stopped before its end has no run.txt
                saved = work / 'run.txt'
                last = saved.read_text().strip() if saved.is_file() else 'stopped before its end'
                last = last.partition(_AGAIN)[2].removesuffix(')') or last   # the first run's
                names = _refresh(work, only)
                # functions that run at import are rechecked in a fresh process below
                at_import = _import_time_functions(work, sorted({k.rpartition('.')[0]
                                                                 for k in names}))
                names = [k for k in names if k.rpartition('__mutmut_')[0] not in at_import]
                code, output = _run(work, args.jobs, names) if names else (0, '')
            else:
                work = _prepare(args.work, name, only, tests)
                code, output = _run(work, args.jobs)
            stamp = f'{datetime.now():%Y-%m-%d %H:%M}, {commit}, {args.jobs} workers, ' \
                    f'{(time.monotonic() - began) / 60:.1f} min'
            if again:
                stamp += f'{_AGAIN}{last})'
            (work / 'run.txt').write_text(stamp + '\n')
        if code != 0:   # e.g. a selected test fails without any mutant: go on with the rest
            print(output[-4000:], file=sys.stderr)
            print(f'mutation: mutmut failed on {name} (exit {code}); output above',
                  file=sys.stderr)
            done[name] = (_row(name, None, tests, stamp), _section(name, None))
            failed.append(name)
            continue
        rows = _rechecked(work, _results(work), tests, args.jobs)
        done[name] = (_row(name, rows, tests, stamp), _section(name, rows))
        killed, total, score = _score(rows)
        unexplained = [r for r in rows if r[2] not in KILLED and r[2] not in UNTESTED
                       and _reason(r[0], r[1], r[3]) is None]
        print(f'{name:20} {killed:5}/{total:<5} killed  {score:5.1f} %  '
              f'{len(unexplained)} unexplained  ({time.monotonic() - began:.0f} s)', flush=True)
        for entry in _stale(rows):   # a test kills it now, or the code it quoted changed
            print(f'mutation: {name}: a recorded reason matches no survivor: '
                  f'{entry["function"]}: {" / ".join(entry["after"])}', file=sys.stderr)
        if score < THRESHOLD or unexplained:
            failed.append(name)
    if args.modules and not (args.merge or args.rerender):
        print(_report(done))
    else:
        old = REPORT.read_text() if (args.merge or args.rerender) and REPORT.exists() else ''
        full = None
        if not args.modules and not args.rerender:
            full = (f'The last full run (every module, {args.jobs} workers) took '
                    f'{(time.monotonic() - began_all) / 60:.1f} min: started '
                    f'{started:%Y-%m-%d %H:%M} on {commit}, load average {load:.2f} at the '
                    f'start and {os.getloadavg()[0]:.2f} at the end '
                    f'({os.cpu_count()} cores).')
        REPORT.write_text(_report(done, old, full))
        print(f'mutation: wrote {REPORT.relative_to(REPO)}')
    if failed:
        print(f'mutation: below {THRESHOLD:g} % or with unexplained survivors: '
              f'{", ".join(failed)} (see the report)', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
