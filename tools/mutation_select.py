"""
pytest plugin for ``make mutation`` (loaded with ``-p mutation_select`` by tools/mutation.py).

mutmut runs each mutant against the tests that reach the mutated function, passing them to
pytest as node ids, one argument per parametrized case. pytest resolves every argument on
its own, so a function reached by the 4 500 cases of the rotation tests spent ~3 s per
mutant collecting them before the first test ran. This plugin asks pytest for the test
functions instead (``file::function``, each collected once) and keeps exactly the cases
named, so the same tests run.

It also orders them: the quick example tests first, the hypothesis properties and the
doctests last, in file order otherwise. mutmut stops at the first failure (``-x``), so a
mutant is usually killed before the slow tests start; a survivor runs all of them either
way.
"""

import pytest

_WANTED = pytest.StashKey[frozenset]()


def _function_of(nodeid):
    """Return ``file::function`` (or ``file::Class::function``) of a node id."""
    return nodeid.split('[', 1)[0]


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config):
    args = list(config.args)
    if not any('::' in arg for arg in args):
        return   # whole files (mutmut's statistics run, the clean run): nothing to do
    config.stash[_WANTED] = frozenset(args)
    config.args[:] = list(dict.fromkeys(_function_of(arg) for arg in args))


def _slow(item):
    test = getattr(item, 'obj', None)
    hypothesis = getattr(test, 'is_hypothesis_test', False)
    return (2 if hypothesis else 1 if item.nodeid.startswith('test/test_doctests.py') else 0)


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config, items):
    wanted = config.stash.get(_WANTED, None)
    if wanted is None:
        return
    keep = [item for item in items if item.nodeid in wanted]
    dropped = [item for item in items if item.nodeid not in wanted]
    if dropped:
        config.hook.pytest_deselected(items=dropped)
    keep.sort(key=_slow)   # stable: file order within each kind
    items[:] = keep
