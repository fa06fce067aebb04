#!/usr/bin/env bash
# Slurm batch script that gathers a campaign's runs once every shard has finished:
#   $UAVSIM report OUT [FLAGS...]
# writes OUT/results.csv, OUT/report.md and (without --no-plot) OUT/report.png from
# OUT/runs/*/summary.json. scripts/slurm/submit.sh submits it after campaign.sbatch's array with
# --dependency=afterok:ARRAY_JOB, so it runs only when every shard succeeded. By hand:
#   sbatch --dependency=afterok:123 report.sbatch [--uavsim PATH] OUT [--no-plot ...]
#
# OUT (an absolute path) is the first argument, or comes from the environment when no argument
# is given; FLAGS are passed on to uavsim report, as are the words of REPORT_FLAGS when there
# are no FLAGS. UAVSIM (or --uavsim) is the uavsim binary (default: uavsim on PATH). The job's
# exit code is uavsim report's.
#SBATCH --job-name=uavsim-report
#SBATCH --ntasks=1
set -euo pipefail

prog=report.sbatch
die() { echo "$prog: error: $*" >&2; exit 1; }

uavsim=${UAVSIM:-uavsim}
if [ "${1:-}" = --uavsim ]; then
  [ $# -ge 2 ] || die "--uavsim needs a path"
  uavsim=$2
  shift 2
fi
if [ $# -ge 1 ]; then
  OUT=$1
  shift
fi
flags=("$@")
if [ ${#flags[@]} -eq 0 ] && [ -n "${REPORT_FLAGS:-}" ]; then
  read -r -a flags <<<"$REPORT_FLAGS"
fi
[ -n "${OUT:-}" ] || die "usage: sbatch $prog [--uavsim PATH] OUT [FLAGS...] (or OUT in the environment)"
[ -d "$OUT" ] || die "campaign output folder '$OUT' does not exist on $(hostname)"
command -v "$uavsim" >/dev/null 2>&1 || die "uavsim binary '$uavsim' not found on $(hostname) (set UAVSIM or --uavsim to an absolute path)"

echo "$prog: job ${SLURM_JOB_ID:-?} on $(hostname), started $(date -Is)"
echo "$prog: $uavsim report $OUT ${flags[*]}"
rc=0
"$uavsim" report "$OUT" "${flags[@]}" || rc=$?
echo "$prog: report exit $rc, ended $(date -Is)"
exit "$rc"
