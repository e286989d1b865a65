#!/usr/bin/env bash
# make test and make test-fast: pytest over orientation_node/test in two parts.
#   run_tests.sh JOBS MARKS [PYTEST_ARGS...]      (MARKS: a pytest -m expression, '' for all)
# 1. the tests of MARKS that are not marked `alone`, on JOBS pytest-xdist workers
#    (--dist loadgroup: the tests sharing a module's node run on one worker, the shared_node
#    modules together; each worker is its own process with its own DDS domain, conftest.py);
# 2. then the ones marked `alone` in one pytest process, with no other test beside them:
#    what they assert depends on the machine's spare CPU (deliveries counted, a call that
#    must end within the stop's wait, a call timed against one measured at the start,
#    bounded exits beside busy loops of their own).
# Exits non-zero when either part fails; a part with no test selected (PYTEST_ARGS="-k ..."
# may leave one empty; pytest exits 5) counts as passed unless both are empty.
set -uo pipefail
cd "$(dirname "$0")/../orientation_node"
jobs=$1 marks=${2:+($2) and }
shift 2
for arg in "$@"; do
    case $arg in
        -m | -m* | -n | -n* | --numprocesses* | --dist*)
            echo "make test: PYTEST_ARGS must not choose markers or workers ($arg): the make" \
                "targets choose them (TEST_JOBS=N, FAST_JOBS=N); for your own selection run" \
                "python -m pytest test ... from orientation_node/ inside . ./env.sh" >&2
            exit 2 ;;
    esac
done
# Ctrl-C (or SIGTERM) stops the run: pytest ends its part with its summary, and the other
# part does not start
trap 'exit 130' INT
trap 'exit 143' TERM

python -m pytest test -m "${marks}not alone" -n "$jobs" --dist loadgroup "$@"
first=$?
if [ "$first" -eq 2 ] || [ "$first" -eq 3 ] || [ "$first" -eq 4 ]; then
    exit "$first"   # interrupted, an internal error, or a usage error: the same in part 2
fi
# only the modules that mention the alone marker: collecting every test again would cost
# make test-fast seconds for nothing (the alone ones are node tests, which it leaves out)
mapfile -t alone < <(grep -l 'mark\.alone' test/test_*.py)
python -m pytest "${alone[@]}" -m "${marks}alone" "$@"
second=$?

if [ "$first" -eq 5 ] && [ "$second" -eq 5 ]; then
    exit 5
fi
for rc in "$first" "$second"; do
    if [ "$rc" -ne 0 ] && [ "$rc" -ne 5 ]; then
        exit "$rc"
    fi
done
