"""
The targets `make bench` states, and whether one run met each of them.

Every figure with a target is registered once, where it is measured::

    targets.check('topic', 'topic round trip, node / bare relay (median)',
                  ratio, '<=', 1.10, unit='x')

``run_bench.py`` then prints one ``met`` / ``MISSED`` line per target, writes the
table into the report and builds the README headline from the same records, so the
figure, its target and the verdict cannot disagree. A section added to the bench
(e.g. sensor streams) adds its targets the same way; nothing else needs changing.
"""

import math
import operator

RELATIONS = {'<=': operator.le, '<': operator.lt, '>=': operator.ge, '>': operator.gt}
UNIT_FORMATS = {'x': '{:.2f}x', 'ms': '{:.1f} ms', 'msg/s': '{:.0f} msg/s', '': '{:.3g}'}


class Target:
    """One stated target and what one run measured against it."""

    def __init__(self, key, what, measured, relation, limit, unit=''):
        if relation not in RELATIONS:
            raise ValueError(f'relation {relation!r} is not one of {", ".join(RELATIONS)}')
        if unit not in UNIT_FORMATS:
            raise ValueError(f'unit {unit!r} is not one of {", ".join(map(repr, UNIT_FORMATS))}')
        self.key = key
        self.what = what
        self.measured = float(measured)
        self.relation = relation
        self.limit = limit
        self.unit = unit

    @property
    def met(self):
        """Return True if the measured value satisfies the target (NaN never does)."""
        return math.isfinite(self.measured) and RELATIONS[self.relation](self.measured,
                                                                         self.limit)

    @property
    def verdict(self):
        """Return 'met' or 'MISSED'."""
        return 'met' if self.met else 'MISSED'

    def value(self):
        """Return the measured value with its unit."""
        return UNIT_FORMATS[self.unit].format(self.measured)

    def goal(self):
        """Return the target, e.g. '<= 1.10x'."""
        limit = UNIT_FORMATS[self.unit].format(self.limit)
        return f'{self.relation} {limit}'

    def line(self):
        """Return the one line `make bench` prints for this target."""
        return f'{self.verdict:6} {self.what}: {self.value()} (target {self.goal()})'


class Targets:
    """The targets of one run, in the order they were checked."""

    def __init__(self):
        self.items = []

    def check(self, key, what, measured, relation, limit, unit=''):
        """Record a measured figure against its target; return the :class:`Target`."""
        if any(t.key == key for t in self.items):
            raise ValueError(f'target {key!r} is checked twice')
        target = Target(key, what, measured, relation, limit, unit)
        self.items.append(target)
        return target

    def __getitem__(self, key):
        for target in self.items:
            if target.key == key:
                return target
        raise KeyError(key)

    def missed(self):
        """Return the targets this run missed."""
        return [t for t in self.items if not t.met]

    def summary(self):
        """Return e.g. '8 of 9 targets met; missed: a service call 1.24x (target <= 1.05x)'."""
        missed = self.missed()
        text = f'{len(self.items) - len(missed)} of {len(self.items)} targets met'
        return text + ('; missed: ' + '; '.join(
            f'{t.what} {t.value()} (target {t.goal()})' for t in missed) if missed else '')

    def report(self):
        """Return the lines `make bench` prints at the end: one per target, then the summary."""
        return [t.line() for t in self.items] + [self.summary()]

    def table(self):
        """Return the Markdown table of every target for docs/benchmarks.md."""
        rows = ['| target | measured | stated target | verdict |', '|---|---:|---:|---|']
        rows += [f'| {t.what} | {t.value()} | {t.goal()} | {t.verdict} |' for t in self.items]
        return '\n'.join(rows)

    def headline(self, keys):
        """Return the README headline's clauses for ``keys``: what was measured against what."""
        return '; '.join(f'{self[k].what} {self[k].value()} (target {self[k].goal()}: '
                         f'{self[k].verdict})' for k in keys)
