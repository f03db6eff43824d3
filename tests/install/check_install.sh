#!/usr/bin/env bash
# check_install.sh BUILD_DIR CONSUMER_DIR: install, then consume the installed copy as a user would:
# every consumer is built against the prefix alone and run with LD_LIBRARY_PATH and PYTHONPATH unset
# (the Python package is found through PYTHONPATH only where a prefix outside the interpreter's own is
# the point of the test).
set -euo pipefail
unset LD_LIBRARY_PATH
build_dir="$1"
consumer_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

cmake --install "$build_dir" --prefix "$prefix" >/dev/null

# C++ through the exported CMake package (shared library, found only under the prefix).
cmake -S "$consumer_dir" -B "$work/cmake" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/cmake" >/dev/null
"$work/cmake/consumer_cpp" | tee "$work/cpp.out"
grep -q "^fr_c 19.3626" "$work/cpp.out"
"$work/cmake/consumer_cpp_static" | grep -q "^fr_c 19.3626"
# C-only CMake with the static library (linked by the C compiler).
cmake -S "$consumer_dir/c_static" -B "$work/c_static" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/c_static" >/dev/null
"$work/c_static/consumer_c_static" | grep -q "^n_ej 6.8367"

# C through pkg-config.
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cc -std=c99 "$consumer_dir/consumer.c" $(pkg-config --cflags --libs splash) -lm -o "$work/consumer_c"
"$work/consumer_c" | tee "$work/c.out"
grep -q "^n_ej 6.8367" "$work/c.out"

# The installed CLI and model files.
"$prefix/bin/splash" eval --model "$prefix/share/splash/models/beladjine2007.toml" --fr 60 --theta 40 --format csv \
  | grep -q ",5.338841120426014,40,"
# Bash completion where bash-completion looks for it, by each program's name.
for program in splash splash-calibrate; do
  bash -c "source '$prefix/share/bash-completion/completions/$program' && complete -p $program" | grep -q _splash_complete
done
# The examples (examples/README.md), each built the way its language's users build, against the prefix
# only; all four must print the same numbers.
examples="$consumer_dir/../../../examples"
cc -std=c99 "$examples/c/stream.c" $(pkg-config --cflags --libs splash) -lm -o "$work/stream_c"
"$work/stream_c" > "$work/stream_c.out"
cmake -S "$examples/cpp" -B "$work/stream_cpp" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/stream_cpp" >/dev/null
"$work/stream_cpp/stream" > "$work/stream_cpp.out"
if pkg-config --exists splash-fortran; then
  gfortran "$examples/fortran/stream.f90" $(pkg-config --cflags --libs splash-fortran) -o "$work/stream_f"
  "$work/stream_f" > "$work/stream_fortran.out"
  # And through the CMake package, as docs/hosts/fortran.md says.
  cmake -S "$consumer_dir/fortran" -B "$work/fortran" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DEXAMPLES_DIR="$examples" >/dev/null
  cmake --build "$work/fortran" >/dev/null
  "$work/fortran/stream_fortran" > "$work/stream_fortran_cmake.out"
fi
python_dir="$prefix/lib/python3/dist-packages"
PYTHONPATH="$python_dir" /usr/bin/python3 "$examples/python/stream.py" > "$work/stream_python.out"
/usr/bin/python3 - "$work"/stream_*.out <<'PY'
import sys
tables = {path: {k: float(v) for k, v in (line.split() for line in open(path))} for path in sys.argv[1:]}
first = next(iter(tables.values()))
assert set(first) == {"Co", "Fr_c", "mean_e", "ejecta"}, first
for path, table in tables.items():
    assert table == first, f"{path}: {table} differs from {first}"
print(f"examples: {len(tables)} languages print the same numbers: {first}")
PY
[[ -s "$work/stream_fortran.out" ]] || echo "(no Fortran module installed: SPLASH_FORTRAN=OFF)"

# The installed calibrator fits and draws its report with what it installed (the scripts under the
# prefix, found from where the executable is; spawned without a shell, so a quote in a path is fine).
cp -r "$consumer_dir/../../../results/reference-check-grain" "$work/fit's input"
"$prefix/bin/splash-calibrate" fit "$work/fit's input" --bootstrap 0 -o "$work/fitted.toml" --report "$work/report's" > "$work/fit.log"
grep -q "^report: $work/report's ($prefix/share/splash/report/sec3_report.py)$" "$work/fit.log" || { cat "$work/fit.log"; exit 1; }
[[ -s "$work/report's/report.md" && -s "$work/report's/fig2a_restitution.png" ]]

# The Python package goes where the installing interpreter looks under the prefix (Debian's python3:
# PREFIX/lib/python3.X/dist-packages for /usr/local): an interpreter that searches a folder under a
# second prefix gets the package there, and imports it with its library from that prefix.
site="$work/prefix2/lib/python3-site/site-packages"
mkdir -p "$site"
PYTHONPATH="$site" cmake --install "$build_dir" --prefix "$work/prefix2" >/dev/null
[[ -f "$site/splash/__init__.py" && ! -e "$work/prefix2/lib/python3/dist-packages" ]] || { echo "package not in $site"; exit 1; }
PYTHONPATH="$site" /usr/bin/python3 -c "import splash; assert splash.__file__.startswith('$site'), splash.__file__; print('python package where the interpreter looks:', splash.Model('dem2d-dry').bed(0, 0).threshold)"

# The Python package against the installed library and CLI.
(cd "$work" && PYTHONPATH="$python_dir" /usr/bin/python3 "$consumer_dir/../../python/test_splash_python.py" "$prefix/bin/splash")

echo "installed copy: find_package, pkg-config, CLI, models, Fortran, Python and the examples all work"
