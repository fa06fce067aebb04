#!/usr/bin/env bash
# Starts, stops or inspects a private single-node Slurm cluster (munged + slurmctld + slurmd on
# loopback) whose every file lives in one folder. It exists so that the campaign's Slurm scripts
# (scripts/slurm/*.sbatch, submit.sh) can be tested end to end with real daemons and a real
# sbatch on one machine, without systemd and without touching any system-wide Slurm or MUNGE
# (their own /etc/slurm, /run/munge socket, ports 6817/6818 and state are never used).
#
# Usage: local-cluster.sh start  DIR   starts the cluster, waits (up to UAVSIM_SLURM_START_TIMEOUT
#                                      seconds, default 60) until sinfo shows the node idle;
#                                      writes DIR/env (". DIR/env" sets SLURM_CONF) and prints
#                                      the export line as its last line of output
#        local-cluster.sh stop   DIR   cancels the cluster's jobs and stops its daemons by their
#                                      pid files; idempotent (exit 0 when nothing runs)
#        local-cluster.sh status DIR   prints each daemon's state and sinfo; exit 0 when all run
#        local-cluster.sh logs   DIR   prints the tails of the daemons' logs
#
# Needs Debian 12's slurm-wlm (22.05) and munge (scripts/install-deps.sh) and, for slurmd, root.
# The node gets CPUs=$(nproc) and 90% of MemTotal as RealMemory; ports are probed free on
# 127.0.0.1 from a random start, so two clusters in different folders can run at once. If start
# fails it prints the daemons' log tails, stops what it started and exits non-zero.
set -euo pipefail

prog=local-cluster.sh
die() { echo "$prog: error: $*" >&2; exit 1; }
# Prints the header comment (the usage) and exits 2.
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0" >&2; exit 2; }

[ $# -eq 2 ] || usage
cmd=$1
dir=$2
case $cmd in start | stop | status | logs) ;; *) usage ;; esac

if [ "$cmd" = start ]; then
  mkdir -p "$dir" || die "cannot create cluster folder '$dir'"
fi
[ -d "$dir" ] || die "cluster folder '$dir' does not exist"
dir=$(cd "$dir" && pwd -P)
conf=$dir/slurm.conf

# The folder of the cluster's UNIX sockets: munged's (sockdir/munge.socket) and slurmd's spool
# (sockdir/spool, where slurmstepd makes sockets). It is DIR, or, when DIR's path is too long
# for a socket path (at most 107 bytes; slurmstepd's are up to 46 bytes longer than DIR), a short
# folder /tmp/uavsim-slurm.XXXXXX named in DIR/sockdir and removed by stop.
sockdir() {
  if [ -f "$dir/sockdir" ]; then cat "$dir/sockdir"; else echo "$dir"; fi
}

# Is process $1 alive (not a zombie) and named $2?
running() {
  local stat
  [ "$(cat "/proc/$1/comm" 2>/dev/null)" = "$2" ] || return 1
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [ "${stat%% *}" != Z ]
}

# Prints the pid in pid file $1 when that process is alive and is the daemon named $2.
live_pid() {
  local file=$1 name=$2 pid
  [ -s "$file" ] || return 1
  pid=$(tr -dc '0-9' <"$file")
  [ -n "$pid" ] && running "$pid" "$name" || return 1
  echo "$pid"
}

# Each daemon: name and pid file.
daemons() {
  echo "slurmd $dir/run/slurmd.pid"
  echo "slurmctld $dir/run/slurmctld.pid"
  echo "munged $dir/run/munged.pid"
}

# Pids of Slurm/MUNGE processes that hold a file of this cluster open (slurmstepd of a job that
# outlived its slurmd, a daemon whose pid file is gone): they are this cluster's and no other's.
stray_pids() {
  local p fd sd
  sd=$(sockdir)
  for p in /proc/[0-9]*; do
    case $(cat "$p/comm" 2>/dev/null) in slurmstepd | slurmd | slurmctld | munged) ;; *) continue ;; esac
    for fd in "$p"/fd/*; do
      case $(readlink "$fd" 2>/dev/null) in "$dir"/* | "$sd"/*)
        echo "${p#/proc/}"
        break
        ;;
      esac
    done
  done
}

print_logs() {
  local f
  for f in "$dir/log/slurmctld.log" "$dir/log/slurmd.log" "$dir/log/munged.log"; do
    echo "----- last 25 lines of $f -----"
    if [ -f "$f" ]; then tail -n 25 "$f"; else echo "(missing)"; fi
  done
}

stop_cluster() {
  local name file pid
  if [ -f "$conf" ] && live_pid "$dir/run/slurmctld.pid" slurmctld >/dev/null; then
    # Cancel whatever still runs so that no slurmstepd or job outlives the cluster.
    if [ -n "$(SLURM_CONF=$conf timeout 10 squeue -h -o %i 2>/dev/null)" ]; then
      SLURM_CONF=$conf timeout 10 scancel --quiet "--user=$(id -un)" 2>/dev/null || true
      for _ in $(seq 1 50); do
        [ -n "$(SLURM_CONF=$conf timeout 10 squeue -h -o %i 2>/dev/null)" ] || break
        sleep 0.2
      done
    fi
  fi
  # All three at once (each takes about 2 s to shut down; none needs another to do so).
  local -A alive=()
  while read -r name file; do
    pid=$(live_pid "$file" "$name") || continue
    kill -TERM "$pid" 2>/dev/null || true
    alive[$pid]=$name
  done < <(daemons)
  for _ in $(seq 1 100); do
    for pid in "${!alive[@]}"; do
      running "$pid" "${alive[$pid]}" || unset "alive[$pid]"
    done
    [ ${#alive[@]} -gt 0 ] || break
    sleep 0.1
  done
  for pid in "${!alive[@]}"; do
    echo "$prog: ${alive[$pid]} ($pid) did not stop in 10 s: killing it" >&2
    kill -KILL "$pid" 2>/dev/null || true
  done
  for pid in $(stray_pids); do
    echo "$prog: killing leftover $(cat "/proc/$pid/comm" 2>/dev/null) ($pid) of this cluster" >&2
    kill -KILL "$pid" 2>/dev/null || true
  done
  rm -f "$dir/run/"*.pid
  if [ -f "$dir/sockdir" ]; then
    rm -rf "$(cat "$dir/sockdir")"
    rm -f "$dir/sockdir"
  fi
}

# Is TCP port $1 free on this machine (nothing listening, nothing bound)?
port_free() {
  local p=$1
  if command -v ss >/dev/null 2>&1; then
    [ -z "$(ss -Htan "( sport = :$p )" 2>/dev/null)" ] || return 1
  fi
  ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null
}

# Prints two free ports, searched from a random start in 20000..59999 (the default ephemeral
# range begins at 32768, so collisions with clients are unlikely either way).
pick_ports() {
  local start=$(( 20000 + (RANDOM * 32768 + RANDOM + $$) % 40000 )) i p found=()
  for ((i = 0; i < 2000 && ${#found[@]} < 2; i++)); do
    p=$(( 20000 + (start - 20000 + i) % 40000 ))
    if port_free "$p"; then found+=("$p"); fi
  done
  [ ${#found[@]} -eq 2 ] || die "found no two free TCP ports on 127.0.0.1"
  echo "${found[@]}"
}

write_conf() {
  local ctld_port=$1 slurmd_port=$2 cpus mem_kb mem_mb user
  cpus=$(nproc)
  mem_kb=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo)
  mem_mb=$(( mem_kb * 9 / 10 / 1024 ))
  [ "$mem_mb" -ge 100 ] || mem_mb=100
  user=$(id -un)
  cat >"$conf" <<EOF
# Private single-node cluster made by scripts/slurm/local-cluster.sh; every path is in $dir.
ClusterName=uavsim-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$(sockdir)/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
# Finished jobs stay visible to scontrol for an hour (tests read their exit states).
MinJobAge=3600
StateSaveLocation=$dir/state
SlurmdSpoolDir=$(sockdir)/spool/%n
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
}

start_cluster() {
  local need c="" sd key i state pid name file
  for need in munged slurmctld slurmd sinfo scontrol; do
    command -v "$need" >/dev/null 2>&1 || c="${c:-} $need"
  done
  [ -z "$c" ] || die "missing${c} (install the slurm-wlm and munge packages: scripts/install-deps.sh)"
  if [ "$(id -u)" -ne 0 ]; then
    echo "$prog: warning: not root: slurmd usually needs root to run jobs" >&2
  fi
  while read -r name file; do
    if pid=$(live_pid "$file" "$name"); then
      die "$name of this cluster already runs (pid $pid): '$prog stop $dir' first"
    fi
  done < <(daemons)

  # A fresh cluster each time: no state of an earlier one.
  rm -rf "$dir/state" "$dir/spool" "$dir/run" "$dir/log" "$dir/munge" "$dir/env" "$conf"
  rm -f "$dir/sockdir"
  mkdir -p "$dir/state" "$dir/run" "$dir/log" "$dir/munge"
  if [ ${#dir} -gt 60 ]; then
    sd=$(mktemp -d /tmp/uavsim-slurm.XXXXXX)
    echo "$sd" >"$dir/sockdir"
  fi
  sd=$(sockdir)
  mkdir -p "$sd/munge" "$sd/spool/localhost"
  chmod 711 "$dir/munge" "$sd/munge"

  # Whatever fails from here on (set -e) stops what was started and shows why.
  started=0
  trap 'if [ "$started" != 1 ]; then echo "$prog: start failed; the logs of the daemons say:" >&2
        print_logs >&2; stop_cluster; echo "$prog: error: the cluster in $dir did not start" >&2; fi' EXIT
  trap 'exit 1' INT TERM

  key=$dir/munge/munge.key
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
  chmod 400 "$key"
  # --force: run although the folders' permissions are not those munged wants for a system
  # install; the socket and key are private to this cluster either way.
  munged --force --key-file="$key" --socket="$sd/munge/munge.socket" --pid-file="$dir/run/munged.pid" \
    --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" \
    || { echo "$prog: munged failed to start" >&2; false; }
  for i in $(seq 1 50); do [ -S "$sd/munge/munge.socket" ] && break; sleep 0.1; done
  [ -S "$sd/munge/munge.socket" ] || { echo "$prog: munged made no socket at $sd/munge/munge.socket" >&2; false; }

  read -r ctld_port slurmd_port < <(pick_ports)
  write_conf "$ctld_port" "$slurmd_port"
  # -i: ignore (absent) saved state. Both daemons fork into the background and write pid files.
  slurmctld -f "$conf" -i </dev/null || { echo "$prog: slurmctld failed to start" >&2; false; }
  slurmd -f "$conf" -N localhost </dev/null || { echo "$prog: slurmd failed to start" >&2; false; }

  local timeout=${UAVSIM_SLURM_START_TIMEOUT:-60} t0=$SECONDS
  state=
  while [ $((SECONDS - t0)) -lt "$timeout" ]; do
    state=$(SLURM_CONF=$conf timeout 10 sinfo -h -N -n localhost -o %T 2>/dev/null | head -n 1) || state=
    [ "$state" = idle ] && break
    for name in slurmctld slurmd; do
      live_pid "$dir/run/$name.pid" "$name" >/dev/null || [ $((SECONDS - t0)) -lt 5 ] \
        || { echo "$prog: $name is not running" >&2; false; }
    done
    sleep 0.5
  done
  if [ "$state" != idle ]; then
    echo "$prog: the node did not become idle in ${timeout} s (sinfo says '${state:-nothing}')" >&2
    false
  fi
  started=1
  trap - EXIT INT TERM
  echo "export SLURM_CONF=$conf" >"$dir/env"
  echo "$prog: cluster up in $((SECONDS - t0)) s: slurmctld on 127.0.0.1:$ctld_port," \
    "slurmd on :$slurmd_port, node localhost idle with $(nproc) CPUs"
  echo "export SLURM_CONF=$conf"
}

status_cluster() {
  local name file pid all=0
  while read -r name file; do
    if pid=$(live_pid "$file" "$name"); then
      echo "$name: running (pid $pid)"
    else
      echo "$name: not running"
      all=3
    fi
  done < <(daemons)
  if [ -f "$conf" ] && [ $all -eq 0 ]; then
    SLURM_CONF=$conf timeout 10 sinfo -N || all=3
  fi
  return $all
}

case $cmd in
  start) start_cluster ;;
  stop) stop_cluster ;;
  status) status_cluster ;;
  logs) print_logs ;;
esac
