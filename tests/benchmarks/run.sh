#!/usr/bin/env bash
#------------------------------------------------------------------------------
# libcurvature: speed benchmark of the kernels (not part of the tests).
#     tests/benchmarks/run.sh [-n 300] [-repeat 7]
# Prints the machine, then Benchmark-curvature's table of medians and ratios.
# License: GPL-3.0-or-later
#------------------------------------------------------------------------------
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
# shellcheck disable=SC1091
source etc/bashrc
./Allwmake > /dev/null
echo "Machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores"
Benchmark-curvature "$@"
