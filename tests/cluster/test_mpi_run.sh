#!/usr/bin/env bash
# splash-calibrate under mpirun (docs/cluster.md): three ranks give the results folder of one process
# with one thread, byte for byte; a rank killed mid-campaign and the job resumed on two ranks, and the
# job of two ranks of two threads stopped by SIGTERM (as a scheduler at its time limit) and resumed on
# three, give the same bytes again; packings made over the ranks are one process's; a refused run is
# reported once. (A background job of a script ignores SIGINT, and mpirun leaves it ignored: SIGTERM is
# what reaches it here.)
#   test_mpi_run.sh SPLASH_CALIBRATE MPIEXEC
set -euo pipefail
calibrate="$1"
mpiexec="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# Open MPI refuses root unless told (CI machines run as root); --oversubscribe: more ranks than cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=("$mpiexec" --oversubscribe)  # an array, not a function: $! of a job is then mpirun's pid

# The same campaign file in folders of their own: the results folders' run.toml and campaign.toml then
# match too, and every folder's run shares the one packing cache.
campaign() {  # campaign REPEATS
  cat <<EOT
schema = "splash-campaign/1"
name = "tiny"
[packing]
width = 12.0
fill_height = 6.0
seed = 5
[impacts]
Fr = [10, 20, 30, 40]
theta_deg = [30, 60, 90]
repeats = $1
spread = 2.0
[output]
folder = "out"
packing_cache = "$work/packings"
EOT
}
for d in one three; do mkdir $d && campaign 4 > $d/c.toml; done
for d in long killed stopped; do mkdir $d && campaign 32 > $d/c.toml; done

(cd one && "$calibrate" run --threads 1 c.toml 2> run.log) || fail "one process: $(cat one/run.log)"
(cd three && "${mpi[@]}" -n 3 "$calibrate" run c.toml 2> run.log) || fail "three ranks: $(cat three/run.log)"
grep -q "MPI: 3 ranks of 1 threads each" three/run.log || fail "no rank count in the log: $(cat three/run.log)"
diff -r one/out three/out || fail "three ranks wrote another results folder than one process"
echo "three ranks: the same results folder as one process"

(cd long && "$calibrate" run --threads 1 c.toml 2> run.log) || fail "one process, long: $(cat long/run.log)"
impacts() { if [[ -f "$1/out/impacts.csv" ]]; then wc -l < "$1/out/impacts.csv"; else echo 0; fi; }
# The pid of rank RANK of the job that runs in folder DIR (Open MPI puts the rank in its environment).
rank_pid() {
  for p in $(pgrep -f "splash-calibrate run c.toml" || true); do
    [[ "$(readlink "/proc/$p/cwd" 2>/dev/null)" == "$work/$1" ]] || continue
    if tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then echo "$p"; return; fi
  done
}

# mpirun may return before its ranks have ended: wait for those of folder DIR to be gone.
wait_for_ranks() {
  for _ in $(seq 600); do
    [[ -z "$(rank_pid "$1" 0)$(rank_pid "$1" 1)" ]] && return
    sleep 0.05
  done
  fail "the ranks in $1 did not end after the job"
}

# interrupt DIR RANKS RESUME_RANKS HOW [OPTION ...]: start the long campaign in DIR on RANKS ranks (with
# the run's OPTIONs), interrupt it once 40 impacts are written (HOW: "kill-rank" kills rank 1 with
# SIGKILL, "term" sends mpirun SIGTERM), resume it on RESUME_RANKS and compare with one process.
interrupt() {
  local dir="$1" ranks="$2" resume_ranks="$3" how="$4"
  shift 4
  cd "$dir"
  "${mpi[@]}" -n "$ranks" "$calibrate" run "$@" c.toml 2> run.log &
  local job=$!
  while (( $(impacts .) < 40 )); do kill -0 $job 2>/dev/null || fail "$dir: the job ended before it was interrupted: $(cat run.log)"; sleep 0.05; done
  if [[ $how == kill-rank ]]; then
    local victim
    victim="$(rank_pid "$dir" 1)"
    [[ -n "$victim" ]] || fail "$dir: rank 1 not found"
    kill -9 "$victim"
  else
    kill -TERM $job
  fi
  if wait $job; then fail "$dir: the interrupted job reported success"; fi
  wait_for_ranks "$dir"
  (( $(impacts .) < 385 )) || fail "$dir: the interrupted job wrote every impact"
  "${mpi[@]}" -n "$resume_ranks" "$calibrate" run --resume c.toml 2>> run.log || fail "$dir: resume: $(cat run.log)"
  cd ..
  diff -r long/out "$dir/out" || fail "$dir: interrupted and resumed on $resume_ranks ranks: another results folder"
}
interrupt killed 3 2 kill-rank
echo "rank 1 killed, resumed on two ranks: the same results folder"
interrupt stopped 2 3 term --threads 2
echo "SIGTERM (a time limit) on two ranks of two threads, resumed on three ranks: the same results folder"

# Packings the cache lacks are made over the ranks (two pours, four settlings on three ranks), and
# rank 0 caches them: the same files, and the same results, as one process that made them itself.
wet() {  # wet CACHE
  cat <<EOT
schema = "splash-campaign/1"
name = "tiny-wet"
[packing]
width = 12.0
fill_height = 6.0
seed = [5, 6]
[bed]
Co = [10, 100]
Omega = 0.01
[impacts]
Fr = [20, 40]
theta_deg = [30]
repeats = 2
spread = 2.0
[output]
folder = "out"
packing_cache = "$1"
EOT
}
mkdir wet-one wet-three
wet "$work/wet-one/packings" > wet-one/c.toml
wet "$work/wet-three/packings" > wet-three/c.toml
(cd wet-one && "$calibrate" run --threads 1 c.toml 2> run.log) || fail "wet, one process: $(cat wet-one/run.log)"
(cd wet-three && "${mpi[@]}" -n 3 "$calibrate" run c.toml 2> run.log) || fail "wet, three ranks: $(cat wet-three/run.log)"
grep -q "packing: 6 pours and settlings made on 3 ranks" wet-three/run.log || fail "wet, three ranks: $(cat wet-three/run.log)"
diff -r wet-one/packings wet-three/packings || fail "the packings made over three ranks differ from one process's"
for f in impacts.csv ejecta.csv; do cmp -s wet-one/out/$f wet-three/out/$f || fail "wet, three ranks: another $f"; done
echo "packings made over three ranks: the same packing files and results as one process"

# A folder that holds results, without --resume: refused by rank 0 alone, once, and no rank hangs.
cd three
if "${mpi[@]}" -n 3 "$calibrate" run c.toml 2> refused.log; then fail "a full folder was run again without --resume"; fi
(( $(grep -c "already holds 48 impacts: pass --resume" refused.log) == 1 )) || fail "refusal: $(cat refused.log)"
echo "a refused run: one error line"
