#!/usr/bin/env bash
# Times a campaign end to end: runs it into a fresh temporary folder (its packing cache as the file
# says, so a packing already poured is reused; delete the cache to time the pours too) and prints the
# wall time, impacts per second and the seconds of a core per impact by Fr (the runner's own
# per-thread CPU times). The results are thrown away.
#   tests/bench/time_campaign.sh BUILD_DIR CAMPAIGN_FILE [THREADS]     (from the repository's root)
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 BUILD_DIR CAMPAIGN_FILE [THREADS]" >&2; exit 2; }
calibrate="$(cd "$1" && pwd)/calibration/app/splash-calibrate"
campaign="$2"
threads="${3:-0}"
[[ -x $calibrate ]] || { echo "no splash-calibrate in $1 (build it first)" >&2; exit 2; }
[[ -f $campaign ]] || { echo "no campaign file $campaign" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# The same campaign with its results sent to the temporary folder (the one line that names it).
sed -E "s|^folder *=.*|folder = \"$work/results\"|" "$campaign" > "$work/campaign.toml"
grep -q "^folder = \"$work/results\"" "$work/campaign.toml" || { echo "$campaign has no [output] folder line" >&2; exit 2; }
start=$(date +%s.%N)
"$calibrate" run --threads "$threads" "$work/campaign.toml" 2> "$work/log"
end=$(date +%s.%N)
impacts=$(awk 'NR > 1' "$work/results/impacts.csv" | wc -l)
awk -v s="$start" -v e="$end" -v n="$impacts" -v t="$threads" -v c="$campaign" 'BEGIN {
  w = e - s; printf "%s: %d impacts in %.0f s wall (threads: %s), %.2f impacts/s\n", c, n, w, (t == 0 ? "every core" : t), n / w }'
grep -E ": Fr = [0-9.e+]+: " "$work/log" | sed -E 's/^[^:]*: //'
