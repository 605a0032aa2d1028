#!/usr/bin/env bash
# sinav sweep on a real Slurm cluster (docs/sweeps.md, "Slurm array"): a one-node cluster on the
# loopback address (Debian's munge, slurmctld and slurmd with their own key, config, ports, state
# and logs under a temporary directory), the shipped configs/sweeps/slurm_array.sh submitted with
# `sbatch --array` over a tiny plan; one task requeued mid-run (`scontrol requeue`), another
# sent the time limit's USR1 (it requeues itself); both resume from their checkpoints and end
# with the same model.pt as their uninterrupted twins; then `sinav sweep --report`. Every daemon
# (and every process the test starts) is stopped by its PID at the end, on failure too.
# Exit 77 (CTest: skipped) with the reason when Slurm or munge is not installed, the test does
# not run as root (slurmd needs it) or the cluster does not start.
# Usage: bash slurm_test.sh <path-to-sinav> <source-dir>
set -u
SINAV="$(readlink -f "$1")"
SRC="$(readlink -f "${2:-.}")"
SKIP=77
START=$(date +%s)
skip() {
  echo "slurm_test: skipped: $*"
  exit "$SKIP"
}
for tool in munged munge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/install-deps.sh" \
    "installs munge, slurmctld, slurmd, slurm-client)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs; this test runs as $(id -un)"
# A job of an outer Slurm (CI inside a cluster) must not leak into this one's commands.
for v in $(env | sed -n 's/^\(SLURM_[A-Z_]*\)=.*/\1/p'); do unset "$v"; done

TMP="$(mktemp -d /tmp/sinav-slurm.XXXXXX)"
PIDS=()  # munged, slurmctld, slurmd: stopped in reverse order
UP=0     # the cluster answers
JOB=""
SIGNALLER=""
dump_logs() {
  for f in "$TMP"/log/*; do
    [ -f "$f" ] && { echo "--- $f (last 15 lines)"; tail -n 15 "$f"; }
  done
}
stop_cluster() {
  if [ -n "$JOB" ] && [ "$UP" = 1 ]; then  # no task may outlive the cluster
    scancel "$JOB" 2>/dev/null
    for _ in $(seq 60); do [ -z "$(squeue -h -j "$JOB" 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  local i pid
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
    pid="${PIDS[i]}"
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  PIDS=()
}
cleanup() {
  [ -n "$SIGNALLER" ] && kill "$SIGNALLER" 2>/dev/null && wait "$SIGNALLER" 2>/dev/null
  stop_cluster
  rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

PASS=0
FAIL=0
check() {
  local name="$1"
  shift
  if "$@" >/dev/null 2>&1; then PASS=$((PASS + 1)); echo "ok   $name"; else
    FAIL=$((FAIL + 1)); echo "FAIL $name"; fi
}
# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
  local seconds="$1"
  shift
  for _ in $(seq $((seconds * 5))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.2; done
  return 1
}

mkdir -p "$TMP/munge" "$TMP/state" "$TMP/spool" "$TMP/log" "$TMP/work"
if ! "$SINAV" train default --out "$TMP/probe" --steps 2048 >/dev/null 2>&1; then
  skip "sinav was built without libtorch: no training"
fi
chmod 755 "$TMP/munge"
head -c 1024 /dev/urandom >"$TMP/munge/munge.key"
chmod 400 "$TMP/munge/munge.key"
SOCKET="$TMP/munge/munge.socket"
# Two free TCP ports on the loopback address, for slurmctld and slurmd.
read -r CTLD_PORT SLURMD_PORT < <(/usr/bin/python3 -c '
import socket
a, b = socket.socket(), socket.socket()
a.bind(("127.0.0.1", 0)); b.bind(("127.0.0.1", 0))
print(a.getsockname()[1], b.getsockname()[1])')
export SLURM_CONF="$TMP/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=sinavtest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCKET
StateSaveLocation=$TMP/state
SlurmdSpoolDir=$TMP/spool
SlurmctldPidFile=$TMP/slurmctld.pid
SlurmdPidFile=$TMP/slurmd.pid
SlurmctldLogFile=$TMP/log/slurmctld.log
SlurmdLogFile=$TMP/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
KillWait=10
# Two task slots and room for two of the recipe's --mem=2G whatever the machine has (nothing is
# enforced: no cgroups), so the test runs the same everywhere.
SlurmdParameters=config_overrides
NodeName=sinav NodeAddr=127.0.0.1 CPUs=2 RealMemory=4096 State=UNKNOWN
PartitionName=sinav Nodes=sinav Default=YES MaxTime=INFINITE State=UP
CONF

munged --foreground --force --key-file="$TMP/munge/munge.key" --socket="$SOCKET" \
  --pid-file="$TMP/munge/munged.pid" --seed-file="$TMP/munge/munged.seed" \
  --log-file="$TMP/log/munged.log" >"$TMP/log/munged.out" 2>&1 &
PIDS+=($!)
if ! wait_for 10 bash -c "munge --socket='$SOCKET' -n | unmunge --socket='$SOCKET'"; then
  dump_logs
  skip "munged did not start (its log above)"
fi
slurmctld -D -f "$SLURM_CONF" >"$TMP/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N sinav -f "$SLURM_CONF" >"$TMP/log/slurmd.out" 2>&1 &
PIDS+=($!)
if ! wait_for 60 bash -c '[ "$(sinfo -h -N -o %T)" = idle ]'; then
  sinfo 2>&1
  dump_logs
  skip "the one-node Slurm cluster did not come up within 60 s (logs above)"
fi
UP=1
echo "slurm_test: cluster up in $(($(date +%s) - START)) s"
sinfo

cd "$TMP/work"
# Variants a and b are the same config: cells 0 and 1 (a, seeds 0 and 1) are stopped and
# requeued, cells 2 and 3 (b) run through, and twins must end with the same model.pt (a resumed
# run is exact).
cat >tiny.yaml <<'YAML'
observation: {history: 1}
policy: {lstm_hidden: 4, policy_layers: [8], value_layers: [8]}
ppo: {n_steps: 256, batch_size: 64}
train: {num_envs: 4, total_steps: 786432, checkpoint_every: 32768, threads: 1}
YAML
cat >plan.yaml <<'YAML'
name: tiny
out: runs/tiny
configs: [tiny.yaml]
seeds: [0, 1]
variants:
  - {name: a}
  - {name: b}
YAML
CELLS=$(($("$SINAV" sweep plan.yaml --list | tail -n +2 | wc -l)))
check "the plan has 4 cells" test "$CELLS" -eq 4
JOB=$(sbatch --parsable --array=0-$((CELLS - 1)) \
  --export=ALL,PLAN=plan.yaml,SINAV="$SINAV" "$SRC/configs/sweeps/slurm_array.sh")
check "sbatch accepted the array" test -n "$JOB"
echo "slurm_test: submitted array job $JOB"
if [ -n "${SINAV_SLURM_TRACE:-}" ]; then  # the queue every second into this file
  (while sleep 1; do echo "$(date +%T) $(squeue -h -o '%i:%T:%r' | xargs)"; done) \
    >"$SINAV_SLURM_TRACE" 2>&1 &
  PIDS=("$!" "${PIDS[@]}")  # stopped last
fi

# Once tasks 0 and 1 have written a checkpoint: requeue task 0 (`scontrol requeue`: TERM to the
# cell), then send task 1's script the USR1 that --signal=B:USR1@120 sends before the time limit
# (the script stops its cell and requeues the task itself).
CELL0=runs/tiny/tiny/a/seed0
CELL1=runs/tiny/tiny/a/seed1
LOG0="slurm-${JOB}_0.out"
LOG1="slurm-${JOB}_1.out"
has_checkpoint() { compgen -G "$1/checkpoints/ckpt_*.bin" >/dev/null; }
state_of() { squeue -h -j "$1" -o %T 2>/dev/null; }
pending() { [ "$(state_of "$1")" = PENDING ]; }
check "task 0 writes a checkpoint" wait_for 120 has_checkpoint "$CELL0"
check "task 1 writes a checkpoint" wait_for 120 has_checkpoint "$CELL1"
check "tasks 0 and 1 run when stopped" test "$(state_of "${JOB}_0") $(state_of "${JOB}_1")" = \
  "RUNNING RUNNING"
squeue
scontrol requeue "${JOB}_0"
check "scontrol requeue: task 0 pending again" wait_for 60 pending "${JOB}_0"
# A requeued task is held for two minutes (its BeginTime); start it now.
scontrol update JobId="${JOB}_0" StartTime=now
# scancel waits for the signalled task's answer and, the task having requeued itself, retries for
# 95 s ("Job is in transitional state"): it runs in the background and is stopped once the task
# is pending again.
scancel --batch --signal=USR1 "${JOB}_1" >scancel.log 2>&1 &
SIGNALLER=$!
check "USR1: task 1 requeued itself" wait_for 60 pending "${JOB}_1"
kill "$SIGNALLER" 2>/dev/null
wait "$SIGNALLER" 2>/dev/null
SIGNALLER=""
scontrol update JobId="${JOB}_1" StartTime=now
squeue -o "%.10i %.9P %.12j %.8T %.10M %R"
check "every task ends" wait_for 300 bash -c "[ -z \"\$(squeue -h -j $JOB)\" ]"
scontrol show job "$JOB" >jobs.txt 2>&1
check "every task exits 0" test "$(grep -c 'ExitCode=0:0' jobs.txt)" -eq "$CELLS"
check "task 0 was restarted once" grep -q "Restarts=1" <(scontrol show job "${JOB}_0")
check "task 1 was restarted once" grep -q "Restarts=1" <(scontrol show job "${JOB}_1")
check "task 0 stopped at the requeue and checkpointed" grep -q "cell 0 stopped at step" "$LOG0"
check "task 0 resumed from its checkpoint" grep -q "cell 0 .*(resuming)" "$LOG0"
check "task 1 stopped at USR1 and checkpointed" grep -q "cell 1 stopped at step" "$LOG1"
check "task 1 requeued itself" grep -q "requeueing task 1" "$LOG1"
check "task 1 resumed from its checkpoint" grep -q "cell 1 .*(resuming)" "$LOG1"
check "every cell done" test "$("$SINAV" sweep plan.yaml --list | grep -c ' done ')" -eq "$CELLS"
check "requeued cell 0's model equals its twin's (cell 2)" cmp "$CELL0/model.pt" \
  runs/tiny/tiny/b/seed0/model.pt
check "requeued cell 1's model equals its twin's (cell 3)" cmp "$CELL1/model.pt" \
  runs/tiny/tiny/b/seed1/model.pt
check "the two seeds' models differ" bash -c "! cmp -s $CELL0/model.pt $CELL1/model.pt"
"$SINAV" sweep plan.yaml --report >report.txt 2>&1
check "report: variant a 2/2" grep -q "| tiny | a | 2/2 |" runs/tiny/report.md
check "report: variant b 2/2" grep -q "| tiny | b | 2/2 |" runs/tiny/report.md
sed -n '/^| config/,/^$/p' runs/tiny/report.md
cat "$LOG0" "$LOG1"

if [ "$FAIL" -ne 0 ]; then
  cat jobs.txt 2>/dev/null
  dump_logs
fi
echo "slurm_test: $(($(date +%s) - START)) s"
echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
