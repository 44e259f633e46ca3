#!/usr/bin/env bash
# ctest python_install: cmake --install of this build into a scratch prefix, then the dpc
# package imported from <prefix>/lib/python3/dist-packages alone (not from the build folder)
# runs a controller step and a study.
#   install_and_import.sh BUILD_DIR PREFIX PYTHON
set -euo pipefail
build=$1 prefix=$2 python=$3
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
site="$prefix/lib/python3/dist-packages"
cd "$(mktemp -d)"
PYTHONPATH="$site" "$python" - "$site" <<'PY'
import os, sys
import numpy as np
import dpc
site = sys.argv[1]
assert os.path.realpath(dpc.__file__).startswith(os.path.realpath(site)), dpc.__file__
u = dpc.Controller(dpc.paper_config()).step(np.zeros(6, np.float32), np.zeros(6, np.float32))
assert np.array_equal(u, -dpc.paper_config().Md), u
run = dpc.simulate(dpc.paper_study())
assert run.x.shape == (10000, 6) and run.stopped_at == -1
print(f"dpc imported from {os.path.dirname(dpc.__file__)}: step and simulate ok")
PY
