#!/usr/bin/env bash
# Integration test of `shepherd sweep` on a real single-node Slurm (issue 10 §2).
#
# Installs Debian's slurm-wlm and munge if sbatch is missing, starts munged, slurmctld and
# slurmd on this machine with a throw-away configuration in a temporary folder (private munge
# socket, free ports, state, spool, pid and log files all in that folder), submits the script
# printed by `shepherd sweep configs/sweeps/ci-slurm.toml --slurm --array-tasks 4 ...` as it is
# with `sbatch --wait`, merges the four shards and compares runs.csv byte for byte with the same
# sweep run in one process; then cuts one shard mid-way, removes another, re-submits the same
# script (its tasks resume) and compares again. The daemons are stopped by their pids and the folder removed on exit,
# whether the test passed or not. Needs root (apt-get, munged, SlurmUser=root).
#
# Run alone: bash .ci/slurm.sh   (SHEPHERD_SLURM_KEEP=1 keeps the temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
START=$(date +%s.%N)

SWEEP=$ROOT/configs/sweeps/ci-slurm.toml
TASKS=4
say() { echo "[slurm.sh $(date +%T)] $*"; }
die() { echo "[slurm.sh] FAILED: $*" >&2; exit 1; }
since() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

[ "$(id -u)" -eq 0 ] || die "needs root (installs packages, runs munged and the Slurm daemons as root)"

# 1. Slurm and munge.
if ! command -v sbatch >/dev/null 2>&1 || ! command -v slurmctld >/dev/null 2>&1 \
  || ! command -v slurmd >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  t=$(date +%s.%N)
  say "installing slurm-wlm and munge"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge \
    >/dev/null
  say "installed in $(since "$t") s"
fi
command -v sbatch >/dev/null 2>&1 || die "sbatch is still missing after installing slurm-wlm"

# 2. The cluster: munged, slurmctld, slurmd, all children of this script.
# In /tmp, not $TMPDIR: the munge socket path must stay within 107 bytes.
TMP=$(mktemp -d /tmp/shepherd-slurm.XXXXXX)
PIDS=()
# Nothing of a surrounding Slurm (a CI runner inside a job) may leak into this one.
for v in $(compgen -e | grep "^SLURM_" || true); do unset "$v"; done
cleanup() {
  local rc=$?
  set +e
  # A private cluster (SLURM_CONF is ours): cancel whatever is left of the job.
  if [ "$rc" -ne 0 ] && [ -n "${SLURM_CONF:-}" ] && [ ${#PIDS[@]} -ge 3 ]; then
    scancel --user=root 2>/dev/null
    sleep 1
  fi
  # slurmd, slurmctld, munged: the reverse of the start order.
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
    kill "${PIDS[i]}" 2>/dev/null
  done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  if [ "$rc" -ne 0 ]; then
    # In the foreground (-D, --foreground) the daemons log to stderr too, start-up errors included.
    for f in "$TMP"/munged.err "$TMP"/slurmctld.err "$TMP"/slurmd.err "$TMP"/sweep.sbatch \
      "$TMP"/array/slurm-*.out; do
      [ -s "$f" ] || continue
      echo "----- $f (last 40 lines)" >&2
      tail -n 40 "$f" >&2
    done
  fi
  if [ "${SHEPHERD_SLURM_KEEP:-0}" = 1 ]; then
    echo "[slurm.sh] kept $TMP" >&2
  else
    rm -rf "$TMP"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap "exit 130" INT
trap "exit 143" TERM

if [ ! -s /etc/munge/munge.key ]; then
  say "creating /etc/munge/munge.key"
  mkdir -p /etc/munge
  mungekey --create --keyfile=/etc/munge/munge.key 2>/dev/null \
    || { dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none \
      && chmod 600 /etc/munge/munge.key; }
fi
# As root munged refuses a key owned by the munge user (the package's) without --force.
munged --foreground --force --socket="$TMP/munge.socket" --pid-file="$TMP/munged.pid" \
  --log-file="$TMP/munged.log" --seed-file="$TMP/munged.seed" 2>"$TMP/munged.err" &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$TMP/munge.socket" ] && break; sleep 0.1; done
munge --socket="$TMP/munge.socket" --no-input | unmunge --socket="$TMP/munge.socket" >/dev/null \
  || die "munged does not answer on $TMP/munge.socket (its log is below)"

HOST=$(hostname -s)
CPUS=$(nproc)
MEM_MB=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
read -r CTLD_PORT SLURMD_PORT < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
mkdir -p "$TMP/state" "$TMP/spool" "$TMP/array"
export SLURM_CONF=$TMP/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=shepherd-ci
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
AuthType=auth/munge
AuthInfo=socket=$TMP/munge.socket
CredType=cred/munge
StateSaveLocation=$TMP/state
SlurmdSpoolDir=$TMP/spool
SlurmctldPidFile=$TMP/slurmctld.pid
SlurmdPidFile=$TMP/slurmd.pid
SlurmctldLogFile=$TMP/slurmctld.log
SlurmdLogFile=$TMP/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=ci Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
say "$(sbatch --version), $(munged --version 2>&1 | head -n 1)"
slurmctld -D -f "$SLURM_CONF" 2>"$TMP/slurmctld.err" &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" 2>"$TMP/slurmd.err" &
PIDS+=($!)
t=$(date +%s.%N)
state=""
for _ in $(seq 120); do
  for pid in "${PIDS[@]}"; do
    kill -0 "$pid" 2>/dev/null || die "a daemon (pid $pid) exited while starting (its log is below)"
  done
  state=$(sinfo --noheader --nodes="$HOST" --format=%T 2>/dev/null || true)
  [ "$state" = idle ] && break
  # A node whose CPUs or memory are below slurm.conf's is drained for good.
  [ "$state" != inval ] || die "slurmctld set node $HOST to INVAL (its reason is in the log below)"
  sleep 0.5
done
[ "$state" = idle ] \
  || die "node $HOST not idle 60 s after starting slurmctld and slurmd (state: '${state:-no answer}'; logs below)"
say "node $HOST idle ($CPUS CPUs, $MEM_MB MB) $(since "$t") s after starting the daemons"

# 3. The binary: the one `cargo test --workspace` built, unless one of its sources (the crates,
# the built-in scenarios of configs/) is newer.
BIN=${CARGO_TARGET_DIR:-$ROOT/target}/debug/shepherd
if [ ! -x "$BIN" ] || [ -n "$(find Cargo.toml Cargo.lock crates configs -path configs/sweeps -prune \
  -o -newer "$BIN" -print -quit)" ]; then
  t=$(date +%s.%N)
  say "cargo build -p shepherd-herding-cli (a source is newer than $BIN)"
  cargo build -q -p shepherd-herding-cli
  say "built in $(since "$t") s"
fi
[ -x "$BIN" ] || die "no shepherd binary at $BIN after cargo build"

# 4. The printed script, submitted as it is; then merge and compare with one process.
"$BIN" sweep "$SWEEP" --check
"$BIN" sweep "$SWEEP" --slurm --out "$TMP/array" --array-tasks "$TASKS" --cpus-per-task 1 \
  --partition ci --time 00:05:00 --mem 256M >"$TMP/sweep.sbatch"
# Submits the printed script with sbatch --wait, then checks that every task's shard is complete.
submit() {
  local t rc=0 i shard outs
  t=$(date +%s.%N)
  JOB=$(cd "$TMP" && timeout 300 sbatch --wait --parsable "$TMP/sweep.sbatch") || rc=$?
  [ "$rc" -ne 124 ] || die "the array job did not finish within 300 s"
  [ "$rc" -eq 0 ] || die "the array job ${JOB:-?} failed (sbatch --wait exit code $rc; task outputs below)"
  say "array job $JOB: $TASKS tasks done in $(since "$t") s"
  for i in $(seq "$TASKS"); do
    shard=$TMP/array/shard-$i-of-$TASKS.csv
    [ -f "$shard" ] || die "no $shard: task $((i - 1)) of job $JOB wrote no shard"
    [ "$(tail -n 1 "$shard")" = "# complete" ] || die "$shard is not marked complete after job $JOB"
  done
  outs=$(find "$TMP/array" -name "slurm-${JOB}_*.out" | wc -l)
  [ "$outs" -eq "$TASKS" ] || die "$outs task outputs slurm-${JOB}_*.out of job $JOB, expected $TASKS"
}
JOB=""
submit
"$BIN" sweep merge "$TMP/array"
t=$(date +%s.%N)
"$BIN" --quiet sweep "$SWEEP" --out "$TMP/single"
say "the same sweep in one process: $(since "$t") s"
cmp "$TMP/array/runs.csv" "$TMP/single/runs.csv" \
  || die "runs.csv of the $TASKS-task array differs from the one-process run's"
say "runs.csv identical ($(grep -vc '^#' "$TMP/single/runs.csv") lines incl. the header); total $(since "$START") s"

# 5. Re-submitted after a task was killed mid-way (its shard cut after one row, with a torn
# line) and another never ran (no shard): the printed script's --resume completes both.
shard=$TMP/array/shard-2-of-$TASKS.csv
head -n 3 "$shard" >"$shard.cut" && printf '1,2,345' >>"$shard.cut" && mv "$shard.cut" "$shard"
rm "$TMP/array/shard-4-of-$TASKS.csv" "$TMP/array/runs.csv"
mkdir "$TMP/before" && cp "$TMP"/array/shard-{1,3}-of-$TASKS.csv "$TMP/before/"
submit
for i in 1 3; do
  cmp "$TMP/before/shard-$i-of-$TASKS.csv" "$TMP/array/shard-$i-of-$TASKS.csv" \
    || die "the complete shard $i/$TASKS changed when its task was re-submitted"
done
"$BIN" sweep merge "$TMP/array"
cmp "$TMP/array/runs.csv" "$TMP/single/runs.csv" \
  || die "runs.csv after the re-submitted array differs from the one-process run's"
say "re-submitted array resumed: runs.csv identical again; total $(since "$START") s"
