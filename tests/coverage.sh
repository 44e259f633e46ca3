#!/usr/bin/env bash
# Coverage of core/ by the host unit tests, measured with gcovr: lines and branches per
# file, with the lines and branches never taken. Fails below 95 % of lines or 90 % of
# branches.
#   tests/coverage.sh        report on the terminal, HTML in build-coverage/coverage/
#
# How it is built (preset `coverage`): gcov instrumentation at -O0, and -fno-exceptions
# with doctest's DOCTEST_CONFIG_NO_EXCEPTIONS_BUT_WITH_ALL_ASSERTS (a failed REQUIRE then
# ends the run). The core throws nothing, but with exceptions on, every call gets an
# exception edge, and GCC 12's gcov does not mark those "(throw)" in the copies of an inline
# function that a translation unit compiled but never ran (GCC bug 107537, fixed in 13), so
# gcovr's --exclude-throw-branches cannot remove them and they count as untaken. Without
# exceptions the only branches are the code's own decisions. The heap-ban test and the
# command-line tests need exceptions and are not part of this run; they run no core line
# the unit tests do not. The host-tool libraries the unit tests link keep exceptions and
# are left out of the report. The campaign test runs the core from threads, so its counters
# and the C API's are atomic, the campaign test in an executable of its own
# (tests/CMakeLists.txt, core/CMakeLists.txt).
set -euo pipefail
cd "$(dirname "$0")/.."

line_target=95
branch_target=90

cmake --preset coverage >/dev/null
cmake --build --preset coverage -j2 --target dpc_tests dpc_campaign_tests
find build-coverage -name '*.gcda' -delete
ctest --preset coverage -R '^unit(_campaign)?$'

mkdir -p build-coverage/coverage
# Only the objects built without exceptions: the host-tool libraries the tests link keep
# theirs (cmake/DpcHostTool.cmake), and their copies of core/'s inline code would bring
# the exception edges back.
report=(gcovr --root . --filter 'core/' --exclude-unreachable-branches
        build-coverage/tests/CMakeFiles/dpc_tests.dir
        build-coverage/tests/CMakeFiles/dpc_campaign_tests.dir build-coverage/core/CMakeFiles/dpc.dir)
"${report[@]}" --txt -
"${report[@]}" --branches --txt -
"${report[@]}" --html-details build-coverage/coverage/index.html --print-summary \
               --fail-under-line "${line_target}" --fail-under-branch "${branch_target}" \
  || { echo "coverage: core/ is below ${line_target} % of lines or ${branch_target} % of branches" >&2; exit 1; }
echo "coverage: core/ meets ${line_target} % of lines and ${branch_target} % of branches"
