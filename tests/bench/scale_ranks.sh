#!/usr/bin/env bash
# Times a campaign under mpirun on 1, 2, ... ranks of one thread each (the packing cache as the file
# says, so a poured packing is reused), prints each run's wall time, impacts per second, speed-up and
# efficiency against one rank, and checks that every run wrote the results folder of the first, byte
# for byte. Ranks beyond the cores are oversubscribed: their figures say nothing of speed, only that
# the results stay the same. The results are thrown away.
#   tests/bench/scale_ranks.sh BUILD_DIR CAMPAIGN_FILE [RANKS ...]   (from the repository's root; default 1 2)
set -euo pipefail
[[ $# -ge 2 ]] || { echo "usage: $0 BUILD_DIR CAMPAIGN_FILE [RANKS ...]" >&2; exit 2; }
calibrate="$(cd "$1" && pwd)/calibration/app/splash-calibrate"
campaign="$2"
shift 2
ranks=("${@:-1}")
(( $# > 0 )) || ranks=(1 2)
[[ -x $calibrate ]] || { echo "no splash-calibrate in $1 (build it first)" >&2; exit 2; }
cache="$(sed -nE 's|^packing_cache *= *"([^"]*)".*|\1|p' "$campaign")"
[[ -n $cache ]] || { echo "$campaign has no [output] packing_cache line" >&2; exit 2; }
[[ $cache == /* ]] || cache="$PWD/$cache"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
first=""
for n in "${ranks[@]}"; do
  mkdir "$work/$n"
  # The same text in every folder (results in ./out, the cache by its absolute path): the folders compare.
  sed -E -e "s|^folder *=.*|folder = \"out\"|" -e "s|^packing_cache *=.*|packing_cache = \"$cache\"|" "$campaign" > "$work/$n/c.toml"
  start=$(date +%s.%N)
  (cd "$work/$n" && mpirun -n "$n" --oversubscribe "$calibrate" run --threads 1 c.toml 2> run.log) ||
    { echo "$n ranks failed: $(tail -5 "$work/$n/run.log")" >&2; exit 1; }
  end=$(date +%s.%N)
  grep -q "packing: pouring" "$work/$n/run.log" && echo "($n ranks: this run poured the packing, which its time includes)"
  impacts=$(awk 'NR > 1' "$work/$n/out/impacts.csv" | wc -l)
  [[ -z $first ]] && first=$n && first_rate=$(awk -v s="$start" -v e="$end" -v m="$impacts" 'BEGIN { print m / (e - s) }')
  same="the same results folder"
  diff -rq "$work/$first/out" "$work/$n/out" > /dev/null || same="ANOTHER RESULTS FOLDER THAN $first RANKS"
  awk -v s="$start" -v e="$end" -v m="$impacts" -v n="$n" -v r1="$first_rate" -v f="$first" -v same="$same" 'BEGIN {
    w = e - s; r = m / w
    printf "%d ranks: %d impacts in %.0f s wall, %.3f impacts/s, %.2f times %d rank(s), efficiency %.2f; %s\n",
           n, m, w, r, r / r1, f, r / r1 / (n / f), same }'
done
