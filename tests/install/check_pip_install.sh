#!/usr/bin/env bash
# check_pip_install.sh SOURCE_DIR: `pip install` of the source tree into a fresh virtual environment,
# as an offline user or a packager does it (no build isolation, no index: numpy and the build backend
# are Debian's), then the package imported and used from outside the tree with PYTHONPATH and
# SPLASH_LIBRARY unset: it must carry its own library. Then the same from a wheel built with
# `pip wheel`, installed into a second environment: the wheel carries the library.
set -euo pipefail
source_dir="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/python" -m pip install --no-build-isolation --no-index --quiet "$source_dir" > "$work/pip.log" 2>&1 ||
  { cat "$work/pip.log"; exit 1; }
cd "$work"
use_package() {  # the environment's python: import, evaluate, and check it is the environment's copy
env -u PYTHONPATH -u SPLASH_LIBRARY "$1" - <<'PY'
import math
import splash

print("splash", splash.__version__, "from", splash.__file__)
assert splash.__file__.startswith(__import__("sys").prefix), splash.__file__  # the venv's copy, not the tree's
n_ej = splash.Model().ejecta(60.0, math.radians(10), 10.0, 0.05)
assert abs(n_ej - 6.836700086241033) < 1e-12, n_ej  # what the C consumer prints (tests/install/consumer)
print("pip-installed package:", n_ej)
PY
}
use_package "$work/venv/bin/python"

"$work/venv/bin/python" -m pip wheel --no-build-isolation --no-index --no-deps --quiet -w "$work/wheels" "$source_dir" \
  > "$work/wheel.log" 2>&1 || { cat "$work/wheel.log"; exit 1; }
wheel=$(ls "$work"/wheels/splash_aeolian-*.whl)
# Read the listing in Python: `zipfile -l | grep -q` dies of a broken pipe under pipefail when grep
# stops reading at the first match.
/usr/bin/python3 -c 'import sys, zipfile; sys.exit(not any(n.startswith("splash/libsplash.so") for n in zipfile.ZipFile(sys.argv[1]).namelist()))' \
  "$wheel" || { echo "the wheel carries no libsplash"; exit 1; }
/usr/bin/python3 -m venv --system-site-packages "$work/venv2"
"$work/venv2/bin/python" -m pip install --no-index --quiet "$wheel" > "$work/pip2.log" 2>&1 || { cat "$work/pip2.log"; exit 1; }
use_package "$work/venv2/bin/python"
