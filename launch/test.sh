#!/usr/bin/env bash
# Builds porefrac and runs the default test suite (unit and integration tests, a few minutes
# on 2 cores). Extra arguments go to ctest, e.g.  launch/test.sh -R Scene
# Long validations and benchmarks have their own label:  launch/test.sh -L long
set -uo pipefail
PF_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PF_BUILD="${PF_BUILD:-$PF_ROOT/build}"
source "$PF_ROOT/launch/lib/deps.sh"
pf_prepare || exit 1
export PF_BUILD
if [ $# -eq 0 ]; then set -- -LE long; fi
exec ctest --test-dir "$PF_BUILD" -j "$(nproc)" --output-on-failure --no-tests=error "$@"
