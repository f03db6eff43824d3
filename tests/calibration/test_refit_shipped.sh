#!/usr/bin/env bash
# Every shipped calibrated model (models/*.toml whose [source] kind is "calibration") refits from its
# committed results to the same file: the refit command it records, run from the source tree with its
# bootstrap, writes every law, distribution, standard error and provenance entry as shipped; only the
# date differs. This is what makes the committed results the models' whole evidence.
#   test_refit_shipped.sh SPLASH_CALIBRATE SOURCE_DIR
set -euo pipefail
calibrate="$1"
source_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$source_dir"
fail() { echo "FAIL: $*" >&2; exit 1; }

refitted=0
for model in models/*.toml; do
  grep -qE "^kind = ['\"]calibration['\"]" "$model" || continue
  name=$(basename "$model" .toml)
  # The refit command the model records ([source] refit): "splash-calibrate fit FOLDER... -o models/NAME.toml".
  command=$(sed -n "s/^refit = ['\"]\(splash-calibrate fit .* -o models\/$name\.toml\)['\"]$/\1/p" "$model")
  [[ -n $command ]] || fail "$model records no refit command ([source] refit)"
  read -r -a words <<< "${command#splash-calibrate }"
  words[-1]="$work/$name.toml"
  start=$(date +%s)
  "$calibrate" "${words[@]}" > "$work/$name.log" 2>&1 || fail "refit of $model: $(tail -5 "$work/$name.log")"
  diff <(grep -v '^date = ' "$model") <(grep -v '^date = ' "$work/$name.toml") > "$work/$name.diff" ||
    fail "$model refitted from its committed results differs: $(cat "$work/$name.diff")"
  echo "$name refitted to the same file in $(( $(date +%s) - start )) s"
  refitted=$((refitted + 1))
done
(( refitted >= 2 )) || fail "only $refitted calibrated models found (dem2d-dry and dem2d-moist ship)"
echo "1 passed, 0 failed"
