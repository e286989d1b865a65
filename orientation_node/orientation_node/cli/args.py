"""
The command-line tools' argument parser: every usage error is one line, exit code 2.

argparse prints its usage and then the error (several lines), and it checks the
required arguments before it complains about an option it does not know, so a
typo'd ``--axisangle`` was reported as a missing input. :class:`Parser` names an
unknown option first, with the closest known one, and writes every usage error as
``PROG: error: <what is wrong> (see --help)``.
"""

import argparse
import math
import os
import signal
import sys

from orientation_node.ros.stop import SIGNALS
from orientation_node.rules.words import with_closest

__all__ = ['Parser', 'number', 'at_least_zero', 'more_than_zero', 'finite', 'end_by_signals',
           'quiet_on_broken_pipe', 'BROKEN_PIPE']

#: The exit code of a tool whose reader went away (``| head``): a shell's for SIGPIPE.
BROKEN_PIPE = 128 + signal.SIGPIPE


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line (``PROG: error: ...``), exit 2."""

    def __init__(self, *args, **kwargs):
        """Make an ArgumentParser that takes every negative number as a value."""
        super().__init__(*args, **kwargs)
        # argparse takes only -1 and -1.5 as negative numbers; -3e-9, -1E5 and -inf would
        # read as unknown options. It asks this matcher which words are numbers.
        self._negative_number_matcher = _NegativeNumber()

    def error(self, message):
        """Print one line naming what is wrong with the command line; exit 2."""
        self.exit(2, f'{self.prog}: error: {message} (see --help)\n')

    def parse_known_args(self, args=None, namespace=None):
        """Parse as argparse does, after refusing an option this parser does not know."""
        args = sys.argv[1:] if args is None else list(args)
        unknown = self._unknown_option(args)
        if unknown:
            self.error(f'unrecognized option {with_closest(unknown, self._options())}')
        return super().parse_known_args(args, namespace)

    def _options(self):
        return [o for action in self._actions for o in action.option_strings]

    def _unknown_option(self, args):
        """Return the first word of ``args`` that looks like an option none matches, or None."""
        known = self._options()
        for word in args:
            if word == '--':
                return None
            if not word.startswith('-') or word == '-' or _is_number(word):
                continue
            name = word.split('=', 1)[0] if word.startswith('--') else word
            # argparse accepts an unambiguous prefix of a long option, and -xVALUE
            if not any(o.startswith(name) or (len(o) == 2 and name.startswith(o))
                       for o in known):
                return name
        return None


def number(text):
    """Return ``float(text)``; an argparse type whose refusal names the word."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'{text!r} is not a number') from None


def at_least_zero(unit, zero):
    """
    Return an argparse type: a finite number of ``unit`` >= 0, where 0 means ``zero``.

    Its refusal names the word as given and the rule, e.g. ``'-1' is not a finite
    number of Hz >= 0 (0 = every message)``.
    """
    return _finite(unit, lambda value: value >= 0.0, f' >= 0 (0 = {zero})')


def more_than_zero(unit):
    """Return an argparse type: a finite number of ``unit`` > 0 (``'0' is not ... > 0``)."""
    return _finite(unit, lambda value: value > 0.0, ' > 0')


def finite(unit):
    """Return an argparse type: a finite number of ``unit`` (``'inf' is not ...``)."""
    return _finite(unit, lambda value: True, '')


def _finite(unit, allowed, rule):
    def parse(text):
        value = number(text)
        if not (math.isfinite(value) and allowed(value)):
            raise argparse.ArgumentTypeError(f'{text!r} is not a finite number of {unit}{rule}')
        return value
    return parse


class _NegativeNumber:
    """The ``match`` argparse asks of a word: is it a negative number (as float reads it)."""

    @staticmethod
    def match(word):
        return word.startswith('-') and _is_number(word)


def _is_number(word):
    try:
        float(word)
    except ValueError:
        return False
    return True


def end_by_signals():
    """
    Let SIGINT and SIGTERM end the process by their default action, as a shell tool's.

    Python's own SIGINT handler raises KeyboardInterrupt, a traceback wherever it comes.
    The tools' start scripts (bin/) block both signals in their first line, before
    Python starts, until here: one sent while the interpreter started stays pending
    and ends the tool now, quietly (130 in a shell for SIGINT, 143 for SIGTERM).
    """
    for sig in SIGNALS:
        signal.signal(sig, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, SIGNALS)


def quiet_on_broken_pipe(run, argv):
    """
    Return ``run(argv)``, the exit code; :data:`BROKEN_PIPE` once stdout's reader is gone.

    Ends quietly, as a shell tool killed by SIGPIPE does, instead of a BrokenPipeError
    traceback.
    """
    try:
        code = run(argv)
        sys.stdout.flush()   # inside the try: a failed flush at exit would print a traceback
    except BrokenPipeError:
        # nothing more can be written: point stdout at /dev/null so that Python's own
        # flush at exit finds nothing to fail on
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        return BROKEN_PIPE
    return code
