#!/usr/bin/env bash
# Test helper: a stand-in for the uavsim binary's "campaign" and "report" commands, so that the
# Slurm scripts (scripts/slurm/) and tests/slurm/slurm_campaign_test.sh can be checked without
# building uavsim, e.g.
#   tests/slurm/slurm_campaign_test.sh tests/slurm/fake-uavsim.sh ANY_FILE.json /tmp/work
# campaign CAMPAIGN --out DIR [--jobs N] [--shard I/N] [--quiet]: the campaign has
#   FAKE_UAVSIM_RUNS runs (default 16); writes DIR/runs/run-<k>/summary.json for each k with
#   k % N == I, and DIR/campaign.json (atomically). FAKE_UAVSIM_FAIL_SHARD=I makes shard I exit 1,
#   FAKE_UAVSIM_SLEEP=S sleeps S seconds per shard. A missing campaign file exits 2.
# report DIR [--no-plot]: DIR/results.csv (sorted by run id; its planning_ms column is random),
#   DIR/report.md, and DIR/report.png unless --no-plot.
# It is not uavsim: its results mean nothing, only their shape and determinism do.
set -euo pipefail

die() { echo "fake-uavsim: error: $1" >&2; exit "${2:-1}"; }

cmd=${1:-}
shift || true
case $cmd in
  campaign)
    [ $# -ge 1 ] || die "campaign: no campaign file" 2
    campaign=$1; shift
    out='' jobs=1 shard=0/1
    while [ $# -gt 0 ]; do
      case $1 in
        --out) out=$2; shift 2 ;;
        --jobs) jobs=$2; shift 2 ;;
        --shard) shard=$2; shift 2 ;;
        --quiet) shift ;;
        *) die "campaign: unknown option $1" 2 ;;
      esac
    done
    [ -r "$campaign" ] || die "campaign: cannot read $campaign" 2
    [ -n "$out" ] || die "campaign: no --out" 2
    [[ $shard =~ ^([0-9]+)/([1-9][0-9]*)$ ]] || die "campaign: bad --shard $shard" 2
    i=${BASH_REMATCH[1]} n=${BASH_REMATCH[2]}
    [ "$i" -lt "$n" ] || die "campaign: shard $i out of 0..$((n - 1))" 2
    [[ $jobs =~ ^[1-9][0-9]*$ ]] || die "campaign: bad --jobs $jobs" 2
    sleep "${FAKE_UAVSIM_SLEEP:-0}"
    if [ -n "${FAKE_UAVSIM_FAIL_SHARD:-}" ] && [ "$FAKE_UAVSIM_FAIL_SHARD" = "$i" ]; then
      die "campaign: shard $i failed (FAKE_UAVSIM_FAIL_SHARD)" 1
    fi
    mkdir -p "$out/runs"
    sum=$(cksum <"$campaign" | cut -d' ' -f1)
    tmp=$(mktemp "$out/.campaign.json.XXXXXX")
    printf '{"campaign": "%s", "runs": %d}\n' "$campaign" "${FAKE_UAVSIM_RUNS:-16}" >"$tmp"
    mv -f "$tmp" "$out/campaign.json"
    for ((k = 0; k < ${FAKE_UAVSIM_RUNS:-16}; k++)); do
      [ $((k % n)) -eq "$i" ] || continue
      id=$(printf 'run-%04d' "$k")
      mkdir -p "$out/runs/$id"
      outcome=success
      [ $(((sum + k) % 5)) -ne 0 ] || outcome=threat_kill
      printf '{"id": "%s", "outcome": "%s", "path_length_km": %d.%03d, "planning_ms": %d.%d}\n' \
        "$id" "$outcome" $(((sum + 7 * k) % 90 + 10)) $(((sum * k) % 1000)) $((RANDOM % 500)) $((RANDOM % 10)) \
        >"$out/runs/$id/summary.json"
    done
    ;;
  report)
    [ $# -ge 1 ] || die "report: no folder" 2
    dir=$1; shift
    plot=1
    for a in "$@"; do
      case $a in --no-plot) plot=0 ;; *) die "report: unknown option $a" 2 ;; esac
    done
    [ -d "$dir/runs" ] || die "report: $dir/runs does not exist" 2
    {
      echo "run_id,outcome,path_length_km,planning_ms"
      for f in "$dir"/runs/*/summary.json; do
        [ -f "$f" ] || continue
        sed -E 's/.*"id": "([^"]*)", "outcome": "([^"]*)", "path_length_km": ([0-9.]*), "planning_ms": ([0-9.]*).*/\1,\2,\3,\4/' "$f"
      done | sort
    } >"$dir/results.csv"
    rows=$(($(wc -l <"$dir/results.csv") - 1))
    printf '# Campaign report\n\n%d runs.\n' "$rows" >"$dir/report.md"
    if [ "$plot" = 1 ]; then printf 'not a png\n' >"$dir/report.png"; fi
    ;;
  *) die "unknown command '$cmd' (fake-uavsim knows campaign and report)" 2 ;;
esac
