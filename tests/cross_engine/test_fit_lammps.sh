#!/usr/bin/env bash
# Bring your own DEM (docs/calibration.md, "Results from another DEM"): impacts simulated by LAMMPS
# (tests/cross_engine/in.impact) on a small poured bed, at Fr = 10 to 40 and two angles, written as a
# results folder, then fitted by splash-calibrate fit as this engine's campaigns are; the model names
# the run (its campaign, the LAMMPS deck) and its engine, and the splash CLI evaluates it.
#   test_fit_lammps.sh LAMMPS_IMPACTS LMP DECK SPLASH_CALIBRATE SPLASH
set -euo pipefail
harness="$1" lmp="$2" deck="$3" calibrate="$4" splash="$5"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The rebound and N_ej of the two engines need not agree here (--min-agree 0): only LAMMPS's are fitted.
"$harness" "$lmp" "$deck" "$work/dumps" --fr 10,20,30,40 --theta 20,60 --repeats 3 --min-agree 0 \
  --results "$work/lammps" > "$work/impacts.log" || true
[[ -f $work/lammps/run.toml ]] || fail "no results folder: $(tail -5 "$work/impacts.log")"
(( $(awk 'NR > 1' "$work/lammps/impacts.csv" | wc -l) == 24 )) || fail "impacts: $(cat "$work/lammps/impacts.csv")"
"$calibrate" fit "$work/lammps" -o "$work/lammps.toml" --bootstrap 10 > "$work/fit.log" 2>&1 || fail "fit: $(cat "$work/fit.log")"
grep -q "citation = 'splash-calibrate fit of lammps-impacts (.*in.impact)'" "$work/lammps.toml" ||
  fail "the model does not name its run: $(grep -n citation "$work/lammps.toml")"
grep -q "engine = 'LAMMPS (pair granular, .*in.impact)'" "$work/lammps.toml" ||
  fail "the model does not name its engine: $(grep -n engine "$work/lammps.toml")"
"$splash" eval --model "$work/lammps.toml" --fr 30 --theta 40 --format csv > "$work/eval.csv" || fail "eval"
grep -q "^30,40," "$work/eval.csv" || fail "eval output: $(cat "$work/eval.csv")"
echo "a model fitted from $(awk 'NR > 1' "$work/lammps/impacts.csv" | wc -l) LAMMPS impacts: $(grep -E '^(alpha|Fr_c0|A|B) ' "$work/fit.log" | tr -s ' ' | tr '\n' ';')"
