#!/usr/bin/env bash
# Fuzzes each reader of untrusted text for SECONDS seconds under AddressSanitizer and
# UndefinedBehaviorSanitizer (libFuzzer, clang from Debian: scripts/setup --fuzz installs it):
#   tests/fuzz/fuzz.sh SECONDS [BUILD_DIR]     (default build/fuzz)
# Seeds are the committed corpus (tests/fuzz/corpus/TARGET) and the shipped files; what the fuzzer
# finds new goes to BUILD_DIR/corpus/TARGET, a failing input to BUILD_DIR/findings/TARGET-*. Once it is
# fixed, commit the input to tests/fuzz/corpus/TARGET: the test suite replays it from then on.
set -euo pipefail
seconds="${1:?usage: fuzz.sh SECONDS [BUILD_DIR]}"
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
build="${2:-$source_dir/build/fuzz}"
command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang (scripts/setup --fuzz)" >&2; exit 2; }

sanitizers="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
cmake -S "$source_dir" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSPLASH_FUZZ=ON -DSPLASH_FORTRAN=OFF \
  -DSPLASH_PYTHON=OFF -DSPLASH_TEST_INSTALL=OFF -DSPLASH_BUILD_BENCHMARKS=OFF \
  "-DCMAKE_C_FLAGS=$sanitizers" "-DCMAKE_CXX_FLAGS=$sanitizers" > "$build.configure.log"
cmake --build "$build" --target fuzz_model_file fuzz_campaign_file fuzz_cli_values > "$build.build.log"

declare -A seeds=([model_file]="$source_dir/models" [campaign_file]="$source_dir/calibration/campaigns" [cli_values]="")
status=0
for target in model_file campaign_file cli_values; do
  mkdir -p "$build/corpus/$target" "$build/findings"
  echo "fuzz.sh: $target for $seconds s"
  # -rss_limit_mb: an input that makes a reader allocate without bound is a finding too.
  "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/findings/$target-" "$build/corpus/$target" "$source_dir/tests/fuzz/corpus/$target" \
    ${seeds[$target]} > "$build/$target.log" 2>&1 || { status=1; echo "fuzz.sh: $target found a failing input: $build/$target.log" >&2; }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/$target.log" | sed "s/^/  /"
done
exit $status
