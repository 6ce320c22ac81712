#!/usr/bin/env bash
# A real Slurm, started here: a single-node cluster from Debian's slurm-wlm and munge (slurmctld
# and slurmd on localhost, munged on its own socket and key, everything configured in a fresh
# temporary folder and torn down at the end). Submits a 4-case sweep as a 2-task job array with
# the shipped scenarios/slurm/sweep.sbatch, waits for it, merges the two shards and checks that
# results.csv is byte-identical to a local unsharded run.
#
#   bash tests/slurm/slurm_sweep_test.sh build/bin/ahcsim .      (as root; CTest runs it so)
#
# Needs: root (slurmd runs jobs as root here), packages slurm-wlm and munge.
set -euo pipefail

ahcsim=$(realpath "${1:?usage: slurm_sweep_test.sh AHCSIM_BINARY SOURCE_DIR}")
src=$(realpath "${2:?usage: slurm_sweep_test.sh AHCSIM_BINARY SOURCE_DIR}")
sweep=$src/tests/testdata/sweep/grid_2x2.toml
sbatch_script=$src/scenarios/slurm/sweep.sbatch

log() { echo "[slurm_sweep_test $(date +%H:%M:%S)] $*"; }
fail() {
  echo "[slurm_sweep_test] FAIL: $*" >&2
  exit 1
}

[ "$(id -u)" -eq 0 ] || fail "must run as root (it starts slurmctld, slurmd and munged)"
for cmd in munged mungekey slurmctld slurmd sbatch sinfo scontrol scancel timeout; do
  command -v "$cmd" > /dev/null || fail "$cmd not found: apt-get install -y slurm-wlm munge"
done
[ -x "$ahcsim" ] || fail "$ahcsim is not an executable"

# Nothing from an enclosing Slurm job may leak into ours.
for v in $(env | grep -o '^SLURM_[A-Za-z0-9_]*' || true); do unset "$v"; done

tmp=$(mktemp -d /tmp/ahcsim-slurm.XXXXXX)
chmod 755 "$tmp"  # munged wants its socket's folder searchable by everyone
export SLURM_CONF=$tmp/slurm.conf
ctld_pid="" slurmd_pid="" status=1

stop_pid() {  # pid: TERM, wait up to 10 s, then KILL
  local pid=$1
  [ -n "$pid" ] && kill -0 "$pid" 2> /dev/null || return 0
  kill "$pid" 2> /dev/null || true
  for _ in $(seq 50); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.2
  done
  kill -9 "$pid" 2> /dev/null || true
}

cleanup() {
  status=$?
  set +e
  if [ "$status" -ne 0 ]; then
    echo "----- logs (status $status) -----" >&2
    for f in "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/munged.log "$tmp"/*.out \
      "$tmp"/slurmctld.stdout "$tmp"/slurmd.stdout; do
      [ -f "$f" ] && { echo "=== $f" >&2; tail -n 60 "$f" >&2; }
    done
  fi
  [ -n "$ctld_pid" ] && scancel --quiet --user=root 2> /dev/null
  stop_pid "$slurmd_pid"
  stop_pid "$ctld_pid"
  [ -f "$tmp/munged.pid" ] && stop_pid "$(cat "$tmp/munged.pid")"
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Two free TCP ports for slurmctld and slurmd.
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
pick_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 40000))
    port_free "$p" && port_free "$((p + 1))" && { echo "$p"; return 0; }
  done
  return 1
}
port=$(pick_port) || fail "no free TCP port pair"

log "munged (key and socket in $tmp)"
mungekey --create --keyfile="$tmp/munge.key"
munged --force --key-file="$tmp/munge.key" --socket="$tmp/munge.socket" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed"
for _ in $(seq 50); do [ -S "$tmp/munge.socket" ] && break; sleep 0.1; done
[ -S "$tmp/munge.socket" ] || fail "munged did not create its socket"

host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$SLURM_CONF" << CONF
ClusterName=ahcsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=256 State=UNKNOWN
PartitionName=ahcsim Nodes=$host Default=YES MaxTime=30 State=UP
CONF

log "slurmctld and slurmd (node $host, $cpus CPUs, ports $port/$((port + 1)))"
slurmctld -D -c > "$tmp/slurmctld.stdout" 2>&1 &
ctld_pid=$!
for _ in $(seq 100); do scontrol ping 2> /dev/null | grep -q UP && break; sleep 0.2; done
scontrol ping | grep -q UP || fail "slurmctld did not come up"
slurmd -D -N "$host" > "$tmp/slurmd.stdout" 2>&1 &
slurmd_pid=$!
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -N -n "$host" -o %t 2> /dev/null || true)
  [ "$state" = "idle" ] && break
  kill -0 "$slurmd_pid" 2> /dev/null || fail "slurmd exited"
  sleep 0.5
done
[ "$state" = "idle" ] || fail "node $host is \"$state\", not idle, after 60 s"
log "node idle; submitting $sweep as a 2-task array"

cd "$tmp"
timeout 600 sbatch --wait --array=0-1 --cpus-per-task=1 --chdir="$tmp" \
  --output="$tmp/job-%A_%a.out" --export="ALL,AHCSIM=$ahcsim" \
  "$sbatch_script" "$sweep" "$tmp/out" || fail "the job array failed (sbatch --wait: $?)"
for k in 1 2; do
  [ -f "$tmp/out/shard-$k/results.csv" ] || fail "shard $k wrote no results.csv"
  grep -q "\"shard\": \"$k/2\"" "$tmp/out/shard-$k/sweep.json" || fail "shard-$k is not shard $k/2"
done
grep -h "shard" "$tmp"/job-*.out

log "merge, and a local unsharded run"
"$ahcsim" merge "$tmp/out/shard-1" "$tmp/out/shard-2" -o "$tmp/merged" --quiet
"$ahcsim" sweep "$sweep" -j 2 -o "$tmp/local" --quiet
rows=$(wc -l < "$tmp/merged/results.csv")
[ "$rows" -eq 5 ] || fail "merged results.csv has $rows lines, expected a header and 4 rows"
cmp "$tmp/merged/results.csv" "$tmp/local/results.csv" ||
  fail "merged results.csv differs from the local run"
log "PASS: 4 cases on Slurm in 2 array tasks, merged table identical to the local run"
