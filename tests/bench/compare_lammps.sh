#!/usr/bin/env bash
# Side-by-side cost of the settled 40 d bed: LAMMPS (Debian's package, pair gran/hooke, one core)
# against splash_dem on the very same bed file, alternating the two programs so that both see the
# same machine load. Prints ns per grain-step for each run and the median ratio.
#   tests/bench/compare_lammps.sh BUILD_DIR [ROUNDS]
set -euo pipefail
build_dir="$(cd "$1" && pwd)"
rounds="${2:-3}"
peer="$(cd "$(dirname "$0")/../../../shared/peers/lammps" && pwd)"
command -v lmp >/dev/null || { echo "needs LAMMPS: apt-get install lammps" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$peer"/*.in "$peer"/in.* "$work"/
gunzip -c "$peer/bed40.data.gz" > "$work/bed40.data"
steps=50000

ratios=()
for ((r = 1; r <= rounds; ++r)); do
  (cd "$work" && lmp -in in.quiescent -var bed bed40.data -var ys 37.912 -var model hooke -var nsteps $steps \
      -log none -screen "$work/lammps.out" >/dev/null)
  loop=$(grep -m1 "^Loop time" "$work/lammps.out" | awk '{print $4}')
  atoms=$(grep -m1 "^Loop time" "$work/lammps.out" | awk '{print $(NF-1)}')
  lammps_ns=$(awk -v t="$loop" -v n="$atoms" -v s=$steps 'BEGIN {printf "%.1f", t * 1e9 / (n * s)}')
  csv=$(cd "$work" && SPLASH_LAMMPS_BED="$work/bed40.data" "$build_dir/tests/bench/bench_dem" \
      --benchmark_filter='BM_Quiescent/1/' --benchmark_format=csv 2>/dev/null)
  # The counter by its name in the csv's header (its columns follow the counters the benchmark sets).
  ours_ns=$(echo "$csv" | awk -F, '/^name,/ {for (i = 1; i <= NF; ++i) {gsub(/"/, "", $i); if ($i == "ns_per_grain_step") c = i}}
                                   /^"BM_Quiescent\/1\// && c {gsub(/"/, "", $c); print $c}')
  [[ -n $ours_ns ]] || { echo "bench_dem printed no ns_per_grain_step counter" >&2; exit 1; }
  ratio=$(awk -v a="$lammps_ns" -v b="$ours_ns" 'BEGIN {printf "%.2f", a / b}')
  echo "round $r: LAMMPS ${lammps_ns} ns/grain-step ($atoms atoms), splash_dem ${ours_ns} ns/grain-step, ratio ${ratio}"
  ratios+=("$ratio")
done
printf '%s\n' "${ratios[@]}" | sort -n | awk '{a[NR] = $1} END {print "median ratio LAMMPS / splash_dem: " a[int((NR + 1) / 2)]}'
