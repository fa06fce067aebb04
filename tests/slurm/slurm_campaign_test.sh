#!/usr/bin/env bash
# End-to-end test of the campaign's Slurm scripts with real Slurm daemons and a real sbatch:
#   slurm_campaign_test.sh UAVSIM_BIN CAMPAIGN_JSON WORKDIR
# 1. starts a private single-node cluster in WORKDIR/cluster (scripts/slurm/local-cluster.sh;
#    always stopped at exit),
# 2. runs the campaign locally: UAVSIM_BIN campaign CAMPAIGN --out WORKDIR/local --jobs 2 --quiet,
#    then UAVSIM_BIN report WORKDIR/local --no-plot,
# 3. submits it with scripts/slurm/submit.sh into WORKDIR/slurm as 4 array tasks of 1 CPU and
#    the dependent report job (--no-plot); job output files go to WORKDIR/logs,
# 4. waits (at most UAVSIM_SLURM_TEST_TIMEOUT seconds, default 600) for both jobs to end,
# 5. checks that the array had 4 tasks that all completed with exit code 0, that the report job
#    completed, that WORKDIR/slurm/results.csv equals WORKDIR/local/results.csv once every column
#    whose header ends in _ms (wall-clock timings) is masked, and that the campaign had at least
#    16 runs (rows).
# Prints PASS or FAIL lines; on failure, the jobs' output and the daemons' log tails. Exit 0 on
# pass, 1 on failure, 2 on bad arguments. A cluster that cannot start is a failure, never a
# skip. Needs root (slurmd), slurm-wlm, munge and python3 (scripts/install-deps.sh). Works from
# any folder. tests/slurm/fake-uavsim.sh stands in for UAVSIM_BIN to test the scripts alone.
set -euo pipefail

prog=slurm_campaign_test
t_start=$SECONDS
if [ $# -ne 3 ]; then
  echo "usage: $prog.sh UAVSIM_BIN CAMPAIGN_JSON WORKDIR" >&2
  exit 2
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
scripts=$(cd "$here/../../scripts/slurm" && pwd -P)
cluster_sh=$scripts/local-cluster.sh
timeout=${UAVSIM_SLURM_TEST_TIMEOUT:-600}
tasks=4

say() { echo "$prog: $*"; }

# Everything the test knows about why it failed: the jobs' state and output, the daemons' logs.
diagnostics() {
  local f
  echo "----- diagnostics -----"
  if [ -n "${array_job:-}" ] && command -v scontrol >/dev/null 2>&1; then
    echo "----- scontrol show job $array_job / ${report_job:-} -----"
    timeout 10 scontrol show job -o "$array_job" 2>&1 || true
    [ -z "${report_job:-}" ] || timeout 10 scontrol show job -o "$report_job" 2>&1 || true
  fi
  if [ -d "${workdir:-}/logs" ]; then
    for f in "$workdir"/logs/*; do
      [ -f "$f" ] || continue
      echo "----- last 40 lines of $f -----"
      tail -n 40 "$f"
    done
  fi
  if [ -f "${workdir:-}/cluster/slurm.conf" ]; then
    "$cluster_sh" logs "$workdir/cluster" || true
  fi
}

fail() {
  echo "FAIL: $prog: $*"
  diagnostics
  echo "FAIL: $prog: $* (after $((SECONDS - t_start)) s)"
  exit 1
}

[ -x "$1" ] && [ -f "$1" ] || fail "UAVSIM_BIN '$1' is not an executable file"
uavsim=$(realpath "$1")
[ -f "$2" ] && [ -r "$2" ] || fail "CAMPAIGN_JSON '$2' is not a readable file"
campaign=$(realpath "$2")
mkdir -p "$3" || fail "cannot create WORKDIR '$3'"
workdir=$(realpath "$3")

missing=
for c in sbatch squeue scontrol sinfo scancel slurmctld slurmd munged python3; do
  command -v "$c" >/dev/null 2>&1 || missing="$missing $c"
done
[ -z "$missing" ] || fail "missing$missing: install slurm-wlm, munge and python3 (scripts/install-deps.sh)"
[ "$(id -u)" -eq 0 ] || fail "must run as root (the private cluster's slurmd runs jobs as root)"

# The jobs must see the private cluster only: no site defaults for sbatch (SBATCH_PARTITION,
# SBATCH_ACCOUNT...) and no variables of an enclosing Slurm job.
while read -r v; do unset "$v"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SALLOC|SRUN)_' || true)

# A cluster left by an earlier run that was killed is stopped before its folder is removed.
if [ -d "$workdir/cluster" ]; then "$cluster_sh" stop "$workdir/cluster" >/dev/null 2>&1 || true; fi
rm -rf "$workdir/cluster" "$workdir/local" "$workdir/slurm" "$workdir/logs"
mkdir -p "$workdir/logs"

cleanup() {
  local rc=$?
  if [ -d "$workdir/cluster" ]; then
    "$cluster_sh" stop "$workdir/cluster" || echo "$prog: warning: stopping the cluster failed" >&2
  fi
  exit "$rc"
}
# Long commands run in the background with "wait", so that a TERM or INT (ctest's timeout,
# ^C) stops them and the cluster at once instead of after they finish.
child=
run() {
  "$@" &
  child=$!
  local rc=0
  wait "$child" || rc=$?
  child=
  return "$rc"
}
trap cleanup EXIT
trap 'echo "FAIL: $prog: interrupted" >&2; [ -z "$child" ] || kill -TERM "$child" 2>/dev/null; exit 1' INT TERM

say "starting a private Slurm cluster in $workdir/cluster"
if ! "$cluster_sh" start "$workdir/cluster"; then
  fail "the private Slurm cluster did not start (see the messages above); the test needs it and is not skipped"
fi
# shellcheck disable=SC1091
. "$workdir/cluster/env"
export SLURM_CONF

say "running the campaign locally into $workdir/local"
t0=$SECONDS
rc=0
run "$uavsim" campaign "$campaign" --out "$workdir/local" --jobs 2 --quiet || rc=$?
[ "$rc" -eq 0 ] || fail "the local run '$uavsim campaign $campaign --out $workdir/local --jobs 2 --quiet' exited $rc"
rc=0
run "$uavsim" report "$workdir/local" --no-plot || rc=$?
[ "$rc" -eq 0 ] || fail "the local '$uavsim report $workdir/local --no-plot' exited $rc"
[ -f "$workdir/local/results.csv" ] || fail "the local report wrote no $workdir/local/results.csv"
say "local run took $((SECONDS - t0)) s"

say "submitting the campaign to Slurm as $tasks array tasks into $workdir/slurm"
t0=$SECONDS
submit_out=$("$scripts/submit.sh" "$campaign" "$workdir/slurm" --tasks "$tasks" --cpus-per-task 1 \
  --uavsim "$uavsim" --report-flags --no-plot --log-dir "$workdir/logs" 2>&1) \
  || { echo "$submit_out"; fail "submit.sh failed"; }
echo "$submit_out"
last=$(tail -n 1 <<<"$submit_out")
[[ $last =~ ^ARRAY_JOB=([0-9]+)\ REPORT_JOB=([0-9]+)$ ]] \
  || fail "submit.sh's last line is not 'ARRAY_JOB=<id> REPORT_JOB=<id>': '$last'"
array_job=${BASH_REMATCH[1]}
report_job=${BASH_REMATCH[2]}

# Lines "TASK STATE EXITCODE REASON" of a job (an array: one per task, or one line for tasks
# not yet split off, with TASK like 0-3); nothing when Slurm no longer knows the job.
job_states() {
  timeout 20 scontrol show job -o "$1" 2>/dev/null | awk '{
    task = "-"; state = "?"; ec = "?"; reason = "-"
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^ArrayTaskId=/) task = substr($i, 13)
      else if ($i ~ /^JobState=/) state = substr($i, 10)
      else if ($i ~ /^ExitCode=/) ec = substr($i, 10)
      else if ($i ~ /^Reason=/) reason = substr($i, 8)
    }
    print task, state, ec, reason }'
}
finished() {  # every line's state is final
  awk '$2 ~ /^(PENDING|RUNNING|SUSPENDED|COMPLETING|CONFIGURING|REQUEUED|REQUEUE_FED|REQUEUE_HOLD|RESIZING|SIGNALING|STAGE_OUT|STOPPED|RESV_DEL_HOLD|\?)$/ { busy = 1 }
       END { exit busy }'
}

say "waiting (at most $timeout s) for array job $array_job and report job $report_job"
while :; do
  a=$(job_states "$array_job")
  r=$(job_states "$report_job")
  if [ -n "$a" ] && [ -n "$r" ] && finished <<<"$a" && finished <<<"$r"; then break; fi
  if [ -z "$a" ] || [ -z "$r" ]; then
    fail "Slurm no longer knows job $array_job or $report_job (scontrol show job says nothing)"
  fi
  [ $((SECONDS - t0)) -lt "$timeout" ] || {
    timeout 10 squeue || true
    fail "the jobs did not finish in $timeout s (UAVSIM_SLURM_TEST_TIMEOUT)"
  }
  run sleep 1
done
say "the Slurm jobs ended after $((SECONDS - t0)) s"
echo "array job $array_job (task state exit-code reason):"
sed 's/^/  /' <<<"$a"
echo "report job $report_job: $r"

# The array: tasks 0..N-1, each COMPLETED with exit code 0:0, and each output file saying so.
problems=()
ntasks=$(awk '$1 ~ /^[0-9]+$/' <<<"$a" | wc -l)
[ "$ntasks" -eq "$tasks" ] || problems+=("the array had $ntasks tasks, not $tasks")
for ((t = 0; t < tasks; t++)); do
  line=$(awk -v t="$t" '$1 == t' <<<"$a")
  log=$workdir/logs/campaign-${array_job}_$t.out
  if [ -z "$line" ]; then
    problems+=("array task $t is missing")
  elif [ "$(cut -d' ' -f2,3 <<<"$line")" != "COMPLETED 0:0" ]; then
    problems+=("array task $t (shard $t/$tasks) ended $(cut -d' ' -f2 <<<"$line") with exit code $(cut -d' ' -f3 <<<"$line"); its output: $log")
  elif ! grep -q "shard $t/$tasks exit 0" "$log" 2>/dev/null; then
    problems+=("array task $t completed but its output $log does not say 'shard $t/$tasks exit 0'")
  fi
done
read -r _ r_state r_ec r_reason <<<"$r"
if [ "$r_state $r_ec" != "COMPLETED 0:0" ]; then
  if [ "$r_reason" = DependencyNeverSatisfied ]; then
    problems+=("the report job $report_job was $r_state and never ran, as afterok wants when a shard fails")
  else
    problems+=("the report job $report_job ended $r_state with exit code $r_ec (reason $r_reason); its output: $workdir/logs/report-$report_job.out")
  fi
fi
if [ ${#problems[@]} -gt 0 ]; then
  for p in "${problems[@]}"; do echo "FAIL: $prog: $p"; done
  fail "${#problems[@]} problem(s) with the Slurm jobs (above)"
fi
say "all $tasks array tasks and the report job completed with exit code 0"

[ -f "$workdir/slurm/results.csv" ] || fail "the report job wrote no $workdir/slurm/results.csv"

# results.csv of both runs, every *_ms column masked: equal, and at least 16 rows.
rc=0
python3 - "$workdir/local/results.csv" "$workdir/slurm/results.csv" <<'EOF' || rc=$?
import csv, sys

def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        print(f"FAIL: {path} is empty")
        sys.exit(1)
    header, body = rows[0], rows[1:]
    masked = [i for i, h in enumerate(header) if h.strip().endswith("_ms")]
    for n, row in enumerate(body, 2):
        if len(row) != len(header):
            print(f"FAIL: {path} line {n} has {len(row)} fields, the header {len(header)}")
            sys.exit(1)
        for i in masked:
            row[i] = "<masked>"
    return header, body, [header[i] for i in masked]

local_path, slurm_path = sys.argv[1], sys.argv[2]
lh, lb, lm = load(local_path)
sh, sb, _ = load(slurm_path)
print(f"slurm_campaign_test: masked columns: {', '.join(lm) or 'none'}; local {len(lb)} rows, slurm {len(sb)} rows")
ok = True
if lh != sh:
    print(f"FAIL: the headers differ:\n  local: {lh}\n  slurm: {sh}")
    ok = False
elif lb != sb:
    ok = False
    if len(lb) != len(sb):
        print(f"FAIL: local has {len(lb)} rows, slurm {len(sb)}")
    if sorted(lb) == sorted(sb):
        print("FAIL: the same rows, in another order")
    shown = 0
    for n, (x, y) in enumerate(zip(lb, sb), 2):
        if x != y and shown < 5:
            cols = [f"{h}: {a!r} != {b!r}" for h, a, b in zip(lh, x, y) if a != b]
            print(f"FAIL: line {n} differs ({'; '.join(cols)})")
            shown += 1
if len(lb) < 16:
    print(f"FAIL: the campaign had {len(lb)} runs, fewer than 16")
    ok = False
sys.exit(0 if ok else 1)
EOF
[ "$rc" -eq 0 ] || fail "$workdir/slurm/results.csv differs from $workdir/local/results.csv (timing columns *_ms masked), or too few runs"

echo "PASS: $prog: $tasks Slurm array tasks + report job reproduced the local results.csv ($(($(wc -l <"$workdir/local/results.csv") - 1)) runs) in $((SECONDS - t_start)) s"
