"""
What one `make bench` run prints and writes (no measuring here, so tests import it).

The verdict lines come from bench/targets.py. The report always goes to
bench/results/benchmarks.md (not tracked); docs/benchmarks.md and the README headline
are rewritten only with ``--write-docs`` (``make bench-docs``).
"""

import argparse
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
SECTIONS = ('math', 'node', 'cpu', 'soak', 'stall', 'sensors', 'startup')
RESULTS = os.path.join(HERE, 'results', 'benchmarks.md')
DOCS = os.path.join(REPO, 'docs', 'benchmarks.md')
README = os.path.join(REPO, 'README.md')
#: The hand-written analysis every report ends with.
NOTES = os.path.join(REPO, 'docs', 'design', 'where-the-time-goes.md')
# the targets the README headline quotes, in this order
HEADLINE = ('math_floor', 'math_transforms3d', 'topic', 'service', 'batch_10k', 'batch_100k')


def headline_line(stamp, targets):
    """Return the README headline: what the last run measured, against which target."""
    return (f'Headline of the last full `make bench-docs` run ({stamp}): {targets.summary()}. '
            f'The headline figures: {targets.headline(HEADLINE)}. Every target and verdict: '
            '[docs/benchmarks.md](docs/benchmarks.md).\n')


def write_report(text, path):
    """Write the report ``text`` to ``path`` (its folder is made if needed)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as handle:
        handle.write('# Benchmarks\n\n' + text)


def write_headline(line, readme):
    """Replace the README's headline between its bench markers with ``line``."""
    with open(readme) as handle:
        content = handle.read()
    new, count = re.subn(r'<!-- bench:start -->.*<!-- bench:end -->',
                         lambda _: '<!-- bench:start -->\n' + line + '<!-- bench:end -->',
                         content, flags=re.S)
    if count != 1:
        raise SystemExit(f'run_bench: {readme} has no <!-- bench:start --> ... '
                         '<!-- bench:end --> block')
    with open(readme, 'w') as handle:
        handle.write(new)


def parse_args(argv=None):
    """Return the command-line options; a usage error is one line and exit code 2."""
    parser = argparse.ArgumentParser(
        prog='run_bench.py', description='Benchmark the product against its peers in one run.')
    parser.add_argument('--write-docs', action='store_true',
                        help='also rewrite docs/benchmarks.md and the README headline')
    parser.add_argument('--only', default=','.join(SECTIONS),
                        help=f'comma-separated sections to run (default all: '
                             f'{",".join(SECTIONS)})')
    args = parser.parse_args(argv)
    args.only = [s for s in args.only.split(',') if s]
    unknown = [s for s in args.only if s not in SECTIONS]
    if unknown or not args.only:
        parser.error(f'--only {",".join(unknown) or "(empty)"}: sections are '
                     f'{", ".join(SECTIONS)}')
    if args.write_docs and set(args.only) != set(SECTIONS):
        parser.error('--write-docs needs a full run (no --only): the docs show every section')
    return args


def notes(path=NOTES):
    """Return the hand-written analysis (docs/design/where-the-time-goes.md) without its end."""
    with open(path) as handle:
        return handle.read().rstrip('\n')


def finish(sections, targets, stamp, write_docs, results=RESULTS, docs=DOCS, readme=README):
    """Print the verdicts; write the report (ending with :func:`notes`), docs only if asked."""
    sections.insert(1, '### Targets\n\n' + targets.table() + f'\n\n{targets.summary()}.')
    sections = sections + [notes()]
    text = '\n\n'.join(sections) + '\n'
    print(text)
    print('\n'.join(targets.report()))
    write_report(text, results)
    print(f'wrote {os.path.relpath(results, REPO)}')
    if write_docs:
        write_report(text, docs)
        write_headline(headline_line(stamp, targets), readme)
        print(f'wrote {os.path.relpath(docs, REPO)} and the README headline')
    else:
        print(f'{os.path.relpath(docs, REPO)} and the README are unchanged '
              '(make bench-docs rewrites them)')
