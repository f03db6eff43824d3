#!/usr/bin/env bash
# splash-calibrate as a user runs it: a tiny campaign end to end (run, fit, the model loads in the
# splash CLI), interrupted by Ctrl-C and by kill -9 then resumed to the same bytes as an uninterrupted
# run, a failed write reported (status 74) and resumed to the same bytes, bad input refused with one
# line and exit 2, and the wet fit of several folders over packings.
#   test_calibrate_cli.sh SPLASH_CALIBRATE SPLASH SOURCE_DIR
set -euo pipefail
calibrate="$1"
splash="$2"
source_dir="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

campaign() {  # campaign NAME FOLDER
  cat <<EOT
schema = "splash-campaign/1"
name = "$1"
[packing]
width = 12.0
fill_height = 6.0
seed = 5
[impacts]
Fr = [10, 20, 30, 40]
theta_deg = [30, 60, 90]
repeats = 4
spread = 2.0
[output]
folder = "$2"
packing_cache = "packings"
EOT
}
campaign tiny whole > whole.toml
campaign tiny int > int.toml
campaign tiny kill > kill.toml
# The output folder differs, so the files differ; compare results only.

start=$(date +%s)
"$calibrate" run whole.toml 2> whole.log || fail "run: $(cat whole.log)"
"$calibrate" fit whole -o tiny-dry.toml > fit.log || fail "fit: $(cat fit.log)"
"$splash" eval --model ./tiny-dry.toml --fr 30 --theta 40 --format csv > eval.csv || fail "the fitted model does not load"
grep -q "^30,40," eval.csv || fail "eval output: $(cat eval.csv)"
echo "tiny campaign, fit and evaluation: $(( $(date +%s) - start )) s"

# A wet campaign (Sec. IV) end to end: twenty beds of Co x Omega from one dry packing, the fit of its
# lines, series (in Co and in Omega) and combined law, the report, and the model with its cohesion law
# loads.
cat > wet.toml <<EOT
schema = "splash-campaign/1"
name = "tiny-wet"
[packing]
width = 12.0
fill_height = 6.0
seed = 5
[bed]
Co = [0.1, 1, 10, 100, 1000]
Omega = [0.001, 0.01, 0.03, 0.1]
[[impacts]]
Fr = [20, 40, 80, 120]
theta_deg = [10]
repeats = 3
spread = 2.0
[[impacts]]
Fr = [60]
theta_deg = [40]
repeats = 2
spread = 2.0
[output]
folder = "wet"
packing_cache = "packings"
EOT
start=$(date +%s)
"$calibrate" run --plan wet.toml | grep -q "bed 18: packing seed 5, Co = 1000, Omega = 0.01, k_n = 1.6e+06" || fail "plan: $("$calibrate" run --plan wet.toml)"
# --packings-only pours and settles every bed into the cache and runs nothing; the run then pours none.
"$calibrate" run --packings-only wet.toml 2> wet-packings.log || fail "packings only: $(cat wet-packings.log)"
(( $(grep -c "packing: settling the bed" wet-packings.log) == 20 )) || fail "packings only: $(cat wet-packings.log)"
[[ ! -e wet/impacts.csv ]] || fail "--packings-only ran impacts"
"$calibrate" run wet.toml 2> wet.log || fail "wet run: $(cat wet.log)"
! grep -qE "packing: (pouring|settling)" wet.log || fail "the wet run made a packing that --packings-only had made: $(cat wet.log)"
"$calibrate" fit wet -o tiny-wet.toml --bootstrap 10 --validate --report wet-report > wet-fit.log || fail "wet fit: $(cat wet-fit.log)"
grep -q "leave one bed out (its packings pooled), 20 folds" wet-fit.log || fail "no bed-out validation: $(grep -A8 cross-validation wet-fit.log)"
/usr/bin/python3 -c "import json, sys; v = json.load(open('wet-report/fit.json'))['validation']; sys.exit(0 if v['leave_bed_out']['points'] else 1)" ||
  fail "no validation points in fit.json"
grep -q "^\[cohesion\]" tiny-wet.toml || fail "no cohesion law in the wet model"
for fig in fig4_rebound fig5_ejecta_co fig6_threshold_co fig7_rescaled fig8_ejecta_omega fig9_threshold_omega; do
  [[ -s wet-report/$fig.png ]] || fail "no $fig in the wet report: $(ls wet-report)"
done
grep -q "delta1" wet-report/report.md || fail "no Omega series in the wet report: $(cat wet-report/report.md)"
"$splash" eval --model ./tiny-wet.toml --fr 60 --theta 10 --co 100 --omega 0.01 --format csv > wet-eval.csv || fail "the wet model does not load"
grep -q "^60,10,100,0.01," wet-eval.csv || fail "wet eval output: $(cat wet-eval.csv)"
echo "tiny wet campaign, fit, report and evaluation: $(( $(date +%s) - start )) s"

# The wet fit of several folders over three packings (the committed results of dem2d-moist,
# docs/reproduction/sec4.md), without a bootstrap: each packing fitted alone, their spread in the
# errors, the seeds listed, and a report. (test_refit_shipped.sh checks the values against the file.)
start=$(date +%s)
ensemble=()
for c in co omega threshold co-p2 threshold-p2 omega-p2 angles-p2 co-p3 threshold-p3 omega-p3 angles-p3; do
  ensemble+=("$source_dir/results/paper-sec4-$c")
done
"$calibrate" fit "${ensemble[@]}" -o dem2d-moist.toml --bootstrap 0 --report ensemble-report > ensemble.log ||
  fail "ensemble fit: $(cat ensemble.log)"
grep -qE "^ *packing_seeds = \[ 1, 2, 3 \]" dem2d-moist.toml || fail "the ensemble's seeds: $(grep packing dem2d-moist.toml)"
[[ $(grep -A4 "^each packing alone" ensemble.log | grep -cE "^ +[123] ") -eq 3 ]] || fail "packings: $(cat ensemble.log)"
[[ $(awk '$1 == "A" {print $5}' ensemble.log) != "-" ]] || fail "no packings' spread in A's error: $(grep "^A " ensemble.log)"
grep -q "^## Each packing alone" ensemble-report/report.md || fail "no packings in the report"
echo "the wet fit of three packings with its report: $(( $(date +%s) - start )) s"

# Ctrl-C (SIGINT) while it runs, then --resume.
"$calibrate" run --threads 1 int.toml 2> int.log &
pid=$!
sleep 1.5
kill -INT $pid || true
status=0; wait $pid || status=$?
if [[ $status -eq 130 ]]; then grep -q "run again with --resume" int.log || fail "no resume hint: $(cat int.log)"; fi
"$calibrate" run --resume int.toml 2>> int.log || fail "resume after SIGINT: $(cat int.log)"
cmp -s whole/impacts.csv int/impacts.csv || fail "impacts differ after SIGINT and resume"
cmp -s whole/ejecta.csv int/ejecta.csv || fail "ejecta differ after SIGINT and resume"

# kill -9 while it runs, then --resume.
"$calibrate" run --threads 2 kill.toml 2> kill.log &
pid=$!
sleep 1.5
kill -9 $pid || true
wait $pid || true
"$calibrate" run --resume kill.toml 2>> kill.log || fail "resume after kill -9: $(cat kill.log)"
cmp -s whole/impacts.csv kill/impacts.csv || fail "impacts differ after kill -9 and resume"
cmp -s whole/ejecta.csv kill/ejecta.csv || fail "ejecta differ after kill -9 and resume"

# A write that fails (a file size limit standing in for a full disk): status 74 with its message,
# then --resume, once writes succeed again, completes the same bytes.
campaign tiny full > full.toml
status=0
(ulimit -f 2; "$calibrate" run full.toml 2> full.log) || status=$?
[[ $status -eq 74 ]] || fail "a failed write exited $status, not 74: $(cat full.log)"
grep -q "write failed: cannot write" full.log || fail "no write-failure message: $(cat full.log)"
"$calibrate" run --resume full.toml 2>> full.log || fail "resume after a failed write: $(cat full.log)"
cmp -s whole/impacts.csv full/impacts.csv || fail "impacts differ after a failed write and resume"
cmp -s whole/ejecta.csv full/ejecta.csv || fail "ejecta differ after a failed write and resume"

# A packing cache that cannot be written is found before the pour, not after it: exit 74, nothing poured.
campaign tiny nocache > nocache.toml
touch not-a-folder
sed -i 's|^packing_cache = .*|packing_cache = "not-a-folder/packings"|' nocache.toml
status=0
"$calibrate" run nocache.toml > nocache.log 2>&1 || status=$?
[[ $status -eq 74 ]] || fail "an unwritable packing cache exited $status, not 74: $(cat nocache.log)"
grep -q "write failed: cannot write the packing cache not-a-folder/packings" nocache.log || fail "no cache message: $(cat nocache.log)"
! grep -q "pouring" nocache.log || fail "the bed was poured before the cache was found unwritable"

# Bad input: one line on stderr, exit 2.
expect_2() {
  local out status=0
  out=$("$calibrate" "$@" 2>&1 >/dev/null) || status=$?
  [[ $status -eq 2 ]] || fail "'$*' exited $status, not 2: $out"
  [[ $(printf '%s\n' "$out" | wc -l) -eq 1 ]] || fail "'$*' printed more than one line: $out"
}
expect_2 run missing.toml
sed 's/repeats = 4/repeats = -1/' whole.toml > bad.toml
expect_2 run bad.toml
expect_2 run whole.toml            # results exist: needs --resume
# A request beyond the campaign's bounds is refused while the file is read, in a 1 GB address space.
sed 's/repeats = 4/repeats = 1000000000/' whole.toml > huge.toml
status=0
out=$( (ulimit -v 1000000; timeout 20 "$calibrate" run huge.toml) 2>&1 >/dev/null) || status=$?
[[ $status -eq 2 ]] || fail "repeats = 1e9 exited $status, not 2: $out"
[[ $out == *"impacts.repeats: must be <= 1000000"* ]] || fail "repeats = 1e9: $out"
expect_2 fit whole -o nowhere/model.toml   # refused before the fit, not after it
# A count out of range names the range in a few words (CLI11's unbounded checks printed DBL_MAX's 309 digits).
out=$("$calibrate" run --threads -1 whole.toml 2>&1) && fail "--threads -1 was accepted"
[[ $out == *"--threads: Value -1 not in range 0 to 4096"* && ${#out} -lt 120 ]] || fail "--threads -1: $out"
expect_2 fit whole --bootstrap -1 -o x.toml
expect_2 fit nowhere -o x.toml
expect_2 run --part 5/4 whole.toml
expect_2 merge whole.toml --parts 3   # no parts were run
expect_2 frobnicate
echo "1 passed, 0 failed"
