#!/usr/bin/env bash
# test_completion.sh SPLASH SPLASH_CALIBRATE COMPLETION_SCRIPT: the bash completion offers each CLI's
# subcommands and options, and for --format, --range-policy and --model values that the CLI accepts.
set -uo pipefail
splash=$1
calibrate=$2
# shellcheck source=/dev/null
source "$3"
failures=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

# The sorted words offered for the last of the words given, as one line.
offered() {
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _splash_complete
  printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ' | sed 's/ $//'
}

expect() {  # description, expected, actual
  if [[ "$2" != "$3" ]]; then
    echo "FAIL: $1: expected '$2', offered '$3'"
    failures=$((failures + 1))
  fi
}

expect_accepted() {  # description, command...
  local description=$1
  shift
  if ! "$@" >/dev/null 2>&1; then
    echo "FAIL: $description: the CLI refuses what the completion offers: $*"
    failures=$((failures + 1))
  fi
}

expect "splash subcommands" "--help --version -h eval models moments sample" "$(offered "$splash" "")"
expect "an option's prefix" "--format" "$(offered "$splash" eval --for)"
for option in --fr --theta --co --omega --speed --model --range-policy --format --uncertainty; do
  [[ " $(offered "$splash" eval --) " == *" $option "* ]] || { echo "FAIL: eval does not offer $option"; failures=$((failures + 1)); }
done
for option in -n --events --seed --format --output --ejecta; do
  [[ " $(offered "$splash" sample -) " == *" $option "* ]] || { echo "FAIL: sample does not offer $option"; failures=$((failures + 1)); }
done

expect "eval --format" "csv json table" "$(offered "$splash" eval --fr 10 --format "")"
for format in $(offered "$splash" eval --format ""); do
  expect_accepted "eval --format" "$splash" eval --fr 10 --theta 10 --format "$format"
done
expect "sample --format" "csv jsonl" "$(offered "$splash" sample --format "")"
for format in $(offered "$splash" sample --format ""); do
  expect_accepted "sample --format" "$splash" sample -n 1 --fr 30 --theta 10 --model dem2d-dry --format "$format"
done
expect "--range-policy" "error extrapolate warn" "$(offered "$splash" moments --range-policy "")"
for policy in $(offered "$splash" moments --range-policy ""); do
  expect_accepted "--range-policy" "$splash" moments --fr 30 --theta 10 --model dem2d-dry --range-policy "$policy"
done

# --model: the built-in names and model files; each name loads.
touch dem2d-mine.toml dem2d-notes.txt
expect "--model" "dem2d-dry dem2d-mine.toml dem2d-moist" "$(offered "$splash" eval --model dem2d)"
for model in $(offered "$splash" eval --model "" | tr " " "\n" | grep -v "\.toml$"); do
  expect_accepted "--model $model" "$splash" eval --fr 30 --theta 40 --model "$model"
done

expect "splash-calibrate subcommands" "--help --version -h fit merge run" "$(offered "$calibrate" "")"
mkdir -p results/quick
expect "run's campaign file" "dem2d-mine.toml" "$(offered "$calibrate" run --threads 2 dem)"
expect "fit's results folders" "results" "$(offered "$calibrate" fit resul)"
expect "fit --wet-law" "paper smooth" "$(offered "$calibrate" fit results/quick --wet-law "")"
for law in $(offered "$calibrate" fit --wet-law ""); do
  "$calibrate" fit --help | grep -q "{.*$law.*}" || { echo "FAIL: fit --help does not list --wet-law $law"; failures=$((failures + 1)); }
done
for option in --output --bootstrap --check --validate --wet-law --report; do
  [[ " $(offered "$calibrate" fit --) " == *" $option "* ]] || { echo "FAIL: fit does not offer $option"; failures=$((failures + 1)); }
done

if ((failures)); then
  echo "$failures completion checks failed"
  exit 1
fi
echo "bash completion: subcommands, options and values of both CLIs offered and accepted"
