#!/usr/bin/env bash
# check_pip_install.sh SOURCE_DIR: `pip install` of the source tree into a fresh virtual environment,
# as an offline user or a packager does it (no build isolation, no index: numpy and the build backend
# are Debian's), then the package imported and used from outside the tree with PYTHONPATH and
# SPLASH_LIBRARY unset: it must carry its own library.
set -euo pipefail
source_dir="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/python" -m pip install --no-build-isolation --no-index --quiet "$source_dir" > "$work/pip.log" 2>&1 ||
  { cat "$work/pip.log"; exit 1; }
cd "$work"
env -u PYTHONPATH -u SPLASH_LIBRARY "$work/venv/bin/python" - <<'PY'
import math
import splash

print("splash", splash.__version__, "from", splash.__file__)
assert splash.__file__.startswith(__import__("sys").prefix), splash.__file__  # the venv's copy, not the tree's
n_ej = splash.Model().ejecta(60.0, math.radians(10), 10.0, 0.05)
assert abs(n_ej - 6.836700086241033) < 1e-12, n_ej  # what the C consumer prints (tests/install/consumer)
print("pip-installed package:", n_ej)
PY
