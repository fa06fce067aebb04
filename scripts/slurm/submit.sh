#!/usr/bin/env bash
# Submits a uavsim campaign to Slurm: a job array of N tasks, each running one shard of the
# campaign (campaign.sbatch, beside this script), and a report job (report.sbatch) that depends
# on the whole array with afterok, so it runs only when every shard succeeded; when one fails,
# Slurm cancels the report (--kill-on-invalid-dep=yes) instead of leaving it pending forever.
#
# Usage: submit.sh CAMPAIGN OUT [--tasks N] [--cpus-per-task C] [--uavsim PATH]
#                  [--report-flags "FLAGS"] [--log-dir DIR] [--dry-run] [SBATCH_ARGS...] [-- SBATCH_ARGS...]
#   CAMPAIGN       the campaign JSON file
#   OUT            the campaign's output folder (created), on a file system the nodes share
#   --tasks N      array tasks = shards (default 4); --array=0-(N-1)
#   --cpus-per-task C   CPUs per task (default 1), and so uavsim campaign --jobs C
#   --uavsim PATH  the uavsim binary the jobs run (default: $UAVSIM, else uavsim on PATH)
#   --report-flags "FLAGS"   words passed on to uavsim report (e.g. "--no-plot")
#   --log-dir DIR  where the jobs' output files go (default OUT/slurm-logs):
#                  campaign-ARRAYJOB_TASK.out and report-JOB.out
#   --dry-run      print the two sbatch command lines and submit nothing
#   SBATCH_ARGS    any other sbatch options, given to both jobs after this script's own (so they
#                  win), e.g. --partition=short --time=02:00:00 --account=proj; options that take
#                  a value must be written --opt=value, or come after "--"
# Paths are made absolute before submission (the jobs may start elsewhere). The last line of
# output is machine-readable: ARRAY_JOB=<id> REPORT_JOB=<id>. The submission uses whatever
# Slurm the environment points to (SLURM_CONF, or the system's /etc/slurm/slurm.conf).
set -euo pipefail

prog=submit.sh
die() { echo "$prog: error: $*" >&2; exit 1; }
# Prints the header comment (the usage) and exits 2.
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2; exit 2; }

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
tasks=4
cpus=1
uavsim=${UAVSIM:-uavsim}
report_flags=
log_dir=
dry_run=0
positional=()
sbatch_extra=()

need_value() { [ $# -ge 2 ] || die "$1 needs a value"; }
while [ $# -gt 0 ]; do
  case $1 in
    --tasks) need_value "$@"; tasks=$2; shift 2 ;;
    --tasks=*) tasks=${1#*=}; shift ;;
    --cpus-per-task) need_value "$@"; cpus=$2; shift 2 ;;
    --cpus-per-task=*) cpus=${1#*=}; shift ;;
    --uavsim) need_value "$@"; uavsim=$2; shift 2 ;;
    --uavsim=*) uavsim=${1#*=}; shift ;;
    --report-flags) need_value "$@"; report_flags=$2; shift 2 ;;
    --report-flags=*) report_flags=${1#*=}; shift ;;
    --log-dir) need_value "$@"; log_dir=$2; shift 2 ;;
    --log-dir=*) log_dir=${1#*=}; shift ;;
    --dry-run) dry_run=1; shift ;;
    -h | --help) usage ;;
    --) shift; sbatch_extra+=("$@"); break ;;
    -*) sbatch_extra+=("$1"); shift ;;
    *) positional+=("$1"); shift ;;
  esac
done
if [ ${#positional[@]} -ne 2 ]; then
  echo "$prog: error: expected CAMPAIGN and OUT, got ${#positional[@]} arguments: ${positional[*]:-none}" >&2
  echo "$prog: (an sbatch option with a value must be written --opt=value or come after --)" >&2
  usage
fi
campaign=${positional[0]}
out=${positional[1]}

[[ $tasks =~ ^[1-9][0-9]*$ ]] || die "--tasks must be a positive integer, not '$tasks'"
[[ $cpus =~ ^[1-9][0-9]*$ ]] || die "--cpus-per-task must be a positive integer, not '$cpus'"
[ -f "$campaign" ] && [ -r "$campaign" ] || die "campaign file '$campaign' does not exist or is not readable"
campaign=$(realpath "$campaign")
for s in campaign.sbatch report.sbatch; do
  [ -r "$here/$s" ] || die "batch script $here/$s is missing"
done

# The binary: a path is made absolute and must be executable; a bare name is looked up on PATH
# here, and kept as it is (with a warning) if only the compute nodes have it (e.g. a module).
if [[ $uavsim == */* ]]; then
  [ -f "$uavsim" ] && [ -x "$uavsim" ] || die "uavsim binary '$uavsim' does not exist or is not executable"
  uavsim=$(realpath "$uavsim")
elif found=$(command -v "$uavsim" 2>/dev/null) && [[ $found == /* ]]; then
  uavsim=$found
else
  echo "$prog: warning: '$uavsim' is not on PATH here; the jobs will look it up on the nodes' PATH" >&2
fi

command -v sbatch >/dev/null 2>&1 || die "sbatch not found: is Slurm installed and on PATH?"

if [ "$dry_run" = 0 ]; then
  mkdir -p "$out" || die "cannot create output folder '$out'"
  out=$(realpath "$out")
  log_dir=${log_dir:-$out/slurm-logs}
  mkdir -p "$log_dir" || die "cannot create log folder '$log_dir'"
  log_dir=$(realpath "$log_dir")
else
  out=$(realpath -m "$out")
  log_dir=$(realpath -m "${log_dir:-$out/slurm-logs}")
fi
read -r -a report_words <<<"$report_flags"

array_cmd=(sbatch --parsable --job-name=uavsim-campaign "--array=0-$((tasks - 1))"
  "--cpus-per-task=$cpus" "--chdir=$out" "--output=$log_dir/campaign-%A_%a.out"
  "${sbatch_extra[@]}" "$here/campaign.sbatch" --uavsim "$uavsim" "$campaign" "$out")
# ARRAY_JOB is filled in below; afterok on an array job id waits for every task.
report_cmd=(sbatch --parsable --job-name=uavsim-report --cpus-per-task=1 --kill-on-invalid-dep=yes
  "--chdir=$out" "--output=$log_dir/report-%j.out"
  "${sbatch_extra[@]}" "$here/report.sbatch" --uavsim "$uavsim" "$out" "${report_words[@]}")

if [ "$dry_run" = 1 ]; then
  printf '%q ' "${array_cmd[@]}"; echo
  printf '%q ' "${report_cmd[0]}" "${report_cmd[1]}" "--dependency=afterok:ARRAY_JOB" "${report_cmd[@]:2}"; echo
  echo "ARRAY_JOB=dry-run REPORT_JOB=dry-run"
  exit 0
fi

# --parsable prints "jobid" or "jobid;cluster".
parse_id() { local id=${1%%;*}; [[ $id =~ ^[0-9]+$ ]] || return 1; echo "$id"; }
raw=$("${array_cmd[@]}") || die "sbatch of the campaign array failed (see above)"
array_job=$(parse_id "$raw") || die "sbatch printed no job id for the array: '$raw'"
echo "$prog: submitted campaign array job $array_job: $tasks tasks x $cpus CPUs, logs in $log_dir"

raw=$("${report_cmd[0]}" "${report_cmd[1]}" "--dependency=afterok:$array_job" "${report_cmd[@]:2}") || raw=
if ! report_job=$(parse_id "$raw"); then
  echo "$prog: error: sbatch of the report job failed; cancelling array job $array_job" >&2
  scancel "$array_job" || echo "$prog: error: scancel $array_job failed too: cancel it by hand" >&2
  exit 1
fi
echo "$prog: submitted report job $report_job (runs after every task of $array_job succeeded)"
echo "$prog: results will be in $out/results.csv"
echo "ARRAY_JOB=$array_job REPORT_JOB=$report_job"
