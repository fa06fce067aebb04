#!/usr/bin/env bash
# Slurm job-array batch script: each array task runs one disjoint shard of a uavsim campaign,
#   $UAVSIM campaign CAMPAIGN --out OUT --shard I/N --jobs ${SLURM_CPUS_PER_TASK:-1} --quiet
# where N is the array's task count and I (0..N-1) this task's position in the array. All tasks
# write into the same OUT (disjoint OUT/runs/<id>/ folders), which must be on a file system that
# every node shares. report.sbatch, run after the array (afterok), gathers OUT/results.csv.
# scripts/slurm/submit.sh submits both; to submit by hand:
#   sbatch --array=0-7 --cpus-per-task=4 campaign.sbatch [--uavsim PATH] CAMPAIGN OUT
#
# Arguments (they win) or environment (for sbatch --export): CAMPAIGN and OUT, absolute paths
# (the job may start in another folder), and UAVSIM, the uavsim binary (default: uavsim on PATH).
# The array must be one range, START-END[:STEP] (0-3, 1-4, 0-12:4, with or without a %limit):
# the shard is the index's position in it. An index list (--array=1,2,7) is refused by every
# task, since Slurm tells a task only the list's min, max and count. The
# task's exit code is uavsim's: 0 when every run of the shard completed (whatever the missions'
# outcomes), 2 on bad input, 1 on error; non-zero fails the task, and so the afterok report.
#SBATCH --job-name=uavsim-campaign
#SBATCH --ntasks=1
set -euo pipefail

prog=campaign.sbatch
die() { echo "$prog: error: $*" >&2; exit 1; }

uavsim=${UAVSIM:-uavsim}
if [ "${1:-}" = --uavsim ]; then
  [ $# -ge 2 ] || die "--uavsim needs a path"
  uavsim=$2
  shift 2
fi
case $# in
  0) ;;
  2) CAMPAIGN=$1 OUT=$2 ;;
  *) die "usage: sbatch --array=0-(N-1) $prog [--uavsim PATH] CAMPAIGN OUT (or CAMPAIGN and OUT in the environment)" ;;
esac
[ -n "${CAMPAIGN:-}" ] || die "no campaign: pass CAMPAIGN OUT as arguments or CAMPAIGN in the environment"
[ -n "${OUT:-}" ] || die "no output folder: pass CAMPAIGN OUT as arguments or OUT in the environment"
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "not an array task (SLURM_ARRAY_TASK_ID is unset): submit with sbatch --array=0-(N-1)"

id=$SLURM_ARRAY_TASK_ID
min=${SLURM_ARRAY_TASK_MIN:-$id}
max=${SLURM_ARRAY_TASK_MAX:-$id}
step=${SLURM_ARRAY_TASK_STEP:-1}
[ "$step" -ge 1 ] 2>/dev/null || step=1
count=${SLURM_ARRAY_TASK_COUNT:-$(( (max - min) / step + 1 ))}
# Slurm reports step 1 for an index list (--array=1,3,5), so every task of a list that is not
# one consecutive range fails here, not only some of them.
if [ $(( (max - min) % step )) -ne 0 ] || [ $(( (max - min) / step + 1 )) -ne "$count" ] \
  || [ $(( (id - min) % step )) -ne 0 ]; then
  die "the array's $count tasks are not the range $min-$max:$step, so task $id has no shard number: submit a range, e.g. --array=0-$((count - 1)) (an index list such as 1,3,5 is refused)"
fi
shard=$(( (id - min) / step ))
[ "$shard" -ge 0 ] && [ "$shard" -lt "$count" ] || die "task $id maps to shard $shard, outside 0..$((count - 1))"

command -v "$uavsim" >/dev/null 2>&1 || die "uavsim binary '$uavsim' not found on $(hostname) (set UAVSIM or --uavsim to an absolute path)"
[ -r "$CAMPAIGN" ] || die "campaign file '$CAMPAIGN' is not readable on $(hostname)"
mkdir -p "$OUT" || die "cannot create output folder '$OUT' on $(hostname)"

jobs=${SLURM_CPUS_PER_TASK:-1}
echo "$prog: job ${SLURM_ARRAY_JOB_ID:-?}_$id on $(hostname): shard $shard/$count, $jobs jobs, started $(date -Is)"
echo "$prog: $uavsim campaign $CAMPAIGN --out $OUT --shard $shard/$count --jobs $jobs --quiet"
rc=0
"$uavsim" campaign "$CAMPAIGN" --out "$OUT" --shard "$shard/$count" --jobs "$jobs" --quiet || rc=$?
echo "$prog: shard $shard/$count exit $rc, ended $(date -Is)"
exit "$rc"
