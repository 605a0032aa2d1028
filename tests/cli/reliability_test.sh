#!/usr/bin/env bash
# Regressions of the reliability issues, run as a user would: damaged models, full disks and
# closed outputs, sweeps whose cells fail or are shared, flags out of range, long jobs stopped by a
# signal. Usage: reliability_test.sh SINAV_BINARY SOURCE_DIR. Prints 'N passed, M failed'.
set -u
SINAV="$(realpath "$1")"
SRC="$(realpath "${2:-.}")"
TMP="$(mktemp -d)"
MOUNTED=""
cleanup() {
  [ -n "$MOUNTED" ] && umount "$MOUNTED" 2>/dev/null
  rm -rf "$TMP"
}
trap cleanup EXIT
PASS=0
FAIL=0
ok() { PASS=$((PASS + 1)); echo "ok   $1"; }
bad() { FAIL=$((FAIL + 1)); echo "FAIL $1"; [ -n "${2:-}" ] && echo "     $2"; }
# check NAME COMMAND...: COMMAND succeeds.
check() {
  local name="$1"
  shift
  if "$@"; then ok "$name"; else bad "$name"; fi
}
# code NAME WANT ARGS...: sinav ARGS exits WANT (stderr in $TMP/err).
code() {
  local name="$1" want="$2"
  shift 2
  timeout 120 "$SINAV" "$@" >"$TMP/out" 2>"$TMP/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then ok "$name"; else bad "$name" "exit $got, expected $want: $(head -c 300 "$TMP/err")"; fi
}
has() { grep -qF -- "$2" "$1"; }

# Outputs that never reached their file are failures (they exited 0).
for cmd in "eval --policy straight --episodes 2 --json" "simulate --json --episodes 2" "config keys"; do
  # shellcheck disable=SC2086
  "$SINAV" $cmd >/dev/full 2>"$TMP/err"
  got=$?
  if [ "$got" -eq 1 ] && has "$TMP/err" "cannot write to standard output"; then ok "/dev/full: $cmd"
  else bad "/dev/full: $cmd" "exit $got: $(head -c 200 "$TMP/err")"; fi
done

# Usage errors exit 2 and name what was typed.
code "--out ''" 2 train default --out ''
code "--envs 3 names --envs" 2 train default --out "$TMP/e3" --envs 3
has "$TMP/err" "set by --envs 3" && ok "--envs 3 message" || bad "--envs 3 message" "$(cat "$TMP/err")"
code "--set out of range" 2 eval --policy straight --episodes 1 --set sim.dt=-1
for flags in "--steps 0" "--steps -5" "--seeds 0" "--seeds 1000000" "--jobs 0" "--jobs -3" \
             "--envs 0" "--envs -2"; do
  # shellcheck disable=SC2086
  code "reproduce $flags" 2 reproduce $flags --out "$TMP/rp"
done
code "config check default" 0 config check default
code "an empty config file" 1 config check /dev/null
code "a directory as --policy" 2 eval --policy "$TMP" --episodes 1
mkdir -p "$TMP/pol.pt"
code "a directory named .pt as --policy" 1 eval --policy "$TMP/pol.pt" --episodes 1
has "$TMP/err" "is a directory" && ok "directory message" || bad "directory message" "$(cat "$TMP/err")"
code "calibrate --out DIR fails at once" 2 calibrate "$SRC/configs/calibration.yaml" --out "$TMP"

# A full disk loses no earlier file and leaves no partial one (a 100 KB tmpfs; needs root).
mkdir -p "$TMP/tiny"
if mount -t tmpfs -o size=100k tmpfs "$TMP/tiny" 2>/dev/null; then
  MOUNTED="$TMP/tiny"
  echo old >"$TMP/tiny/t.csv"
  code "full disk: simulate --trajectories" 1 simulate --episodes 200 --trajectories "$TMP/tiny/t.csv"
  check "full disk: the old trajectories survive" test "$(cat "$TMP/tiny/t.csv")" = old
  mkdir -p "$TMP/tiny/D"
  echo old >"$TMP/tiny/D/episodes_circle_crossing_ho.csv"
  code "full disk: eval --out" 1 eval --policy straight --scenario circle_crossing_ho --episodes 3000 --out "$TMP/tiny/D"
  check "full disk: the old episodes survive" test "$(cat "$TMP/tiny/D/episodes_circle_crossing_ho.csv")" = old
  echo old >"$TMP/tiny/f.html"
  cat /dev/zero >"$TMP/tiny/filler" 2>/dev/null  # until the disk is full,
  truncate -s -8K "$TMP/tiny/filler"             # then 8 KB free: less than the page
  code "full disk: render --out .html" 1 render --scenario circle_crossing --out "$TMP/tiny/f.html"
  check "full disk: the old page survives" test "$(cat "$TMP/tiny/f.html")" = old
  leftovers=$(find "$TMP/tiny" -name '*.tmp.*' | wc -l)
  check "full disk: no temp files left" test "$leftovers" -eq 0
  umount "$TMP/tiny" && MOUNTED=""
else
  echo "skip full-disk checks (cannot mount a tmpfs here)"
fi

# A long evaluation stopped by SIGINT prints the episodes it finished and exits 130.
"$SINAV" eval --policy orca --scenario circle_crossing_ho --episodes 1000000 --json >"$TMP/ev.json" 2>"$TMP/ev.err" &
pid=$!
sleep 2
kill -INT "$pid"
wait "$pid"
got=$?
check "eval SIGINT exits 130" test "$got" -eq 130
check "eval SIGINT prints what finished" python3 -c "
import json, sys
d = json.load(open('$TMP/ev.json'))
sys.exit(0 if len(d) == 1 and 0 < d[0]['episodes'] < 1000000 else 1)"
has "$TMP/ev.err" "stopped" && ok "eval SIGINT says so" || bad "eval SIGINT says so" "$(tail -2 "$TMP/ev.err")"

# The rest trains; only with libtorch.
if ! "$SINAV" train default --out "$TMP/probe" --steps 2048 --quiet >/dev/null 2>&1; then
  echo "skip training checks (no libtorch)"
  echo "$PASS passed, $FAIL failed"
  [ "$FAIL" -eq 0 ]
  exit
fi
# Steps below one rollout are refused by the configs' field tables (read only when training is built).
code "reproduce --steps 100 names --steps" 2 reproduce --steps 100 --out "$TMP/rp"
has "$TMP/err" "--steps:" && ok "--steps message" || bad "--steps message" "$(cat "$TMP/err")"
check "train --quiet prints no progress" test "$("$SINAV" train default --out "$TMP/q" --steps 2048 --quiet 2>&1 | grep -c '^step ')" -eq 0

# Damaged models are refused by name before libtorch reads them (one flipped bit in the code).
model="$TMP/probe/model.pt"
python3 - "$model" "$TMP/flipped.pt" <<'PY'
import sys, zipfile
src, dst = sys.argv[1], sys.argv[2]
data = bytearray(open(src, "rb").read())
with zipfile.ZipFile(src) as z:
    i = z.getinfo("archive/code/__torch__.py")
start = i.header_offset
body = start + 30 + int.from_bytes(data[start + 26:start + 28], "little") + int.from_bytes(data[start + 28:start + 30], "little")
data[body + i.compress_size // 2] ^= 0x04
open(dst, "wb").write(bytes(data))
PY
code "a flipped bit in the model's code" 1 eval --policy "$TMP/flipped.pt" --episodes 1
has "$TMP/err" "is damaged" && ok "damaged model message" || bad "damaged model message" "$(cat "$TMP/err")"
code "the intact model loads" 0 eval --policy "$model" --episodes 1

# Sweeps: a cell that cannot start leaves the others running to their end, and no child outlives
# the sweep; two sweeps of one plan at once both end well, one training each cell.
cat >"$TMP/tiny.yaml" <<'YAML'
scenario: {name: circle_crossing, humans: 2}
observation: {history: 0}
policy: {lstm_hidden: 8, policy_layers: [16], value_layers: [16]}
ppo: {n_steps: 256, batch_size: 64, n_epochs: 1}
train: {total_steps: 4096, num_envs: 2, threads: 1, checkpoint_every: 1024}
YAML
printf 'name: broken\nout: %s/sw\nconfigs: [tiny.yaml]\nseeds: 3\n' "$TMP" >"$TMP/plan.yaml"
mkdir -p "$TMP/sw/tiny/base"
echo "not a directory" >"$TMP/sw/tiny/base/seed1"  # cell 1's run directory cannot be made
(cd "$TMP" && timeout 300 "$SINAV" sweep plan.yaml --jobs 2 --quiet >sweep.out 2>sweep.err)
got=$?
check "a failing cell makes the sweep exit 1" test "$got" -eq 1
check "the other cells finish" test -s "$TMP/sw/tiny/base/seed0/summary.json" -a -s "$TMP/sw/tiny/base/seed2/summary.json"
has "$TMP/sweep.err" "cell 1 not started" && ok "the failed cell is named" || bad "the failed cell is named" "$(tail -3 "$TMP/sweep.err")"
if pgrep -f "sweep plan.yaml --task" >/dev/null; then bad "no child outlives the sweep" "$(pgrep -af 'sweep plan.yaml')"
else ok "no child outlives the sweep"; fi
rm -f "$TMP/sw/tiny/base/seed1"
printf 'name: shared\nout: %s/sh\nconfigs: [tiny.yaml]\nseeds: 2\n' "$TMP" >"$TMP/shared.yaml"
(cd "$TMP" && timeout 300 "$SINAV" sweep shared.yaml --jobs 2 --quiet >a.out 2>a.err) &
first=$!
(cd "$TMP" && timeout 300 "$SINAV" sweep shared.yaml --jobs 2 --quiet >b.out 2>b.err) &
second=$!
wait "$first"; a=$?
wait "$second"; b=$?
check "two sweeps of one plan: both exit 0" test "$a" -eq 0 -a "$b" -eq 0
check "two sweeps of one plan: every cell done" test "$(cd "$TMP" && "$SINAV" sweep shared.yaml --list | grep -c ' done ')" -eq 2
# --task out of range or not a number: a message saying what is allowed.
(cd "$TMP" && "$SINAV" sweep shared.yaml --task -1 >/dev/null 2>task.err)
got=$?
check "--task -1 exits 2" test "$got" -eq 2
has "$TMP/task.err" "expected a cell index 0 to 1" && ok "--task -1 message" || bad "--task -1 message" "$(cat "$TMP/task.err")"
(cd "$TMP" && "$SINAV" sweep shared.yaml --task abc >/dev/null 2>task.err)
has "$TMP/task.err" "expected a cell index" && ok "--task abc message" || bad "--task abc message" "$(cat "$TMP/task.err")"

# reproduce stopped by SIGTERM checkpoints its trainings and the next call resumes them.
"$SINAV" reproduce --steps 65536 --envs 4 --episodes 1 --jobs 1 --out "$TMP/rep" --configs "$SRC/configs" >"$TMP/rep1.out" 2>"$TMP/rep1.err" &
pid=$!
for _ in $(seq 300); do ls "$TMP"/rep/train/*/checkpoints/ckpt_* >/dev/null 2>&1 && break; sleep 0.1; done
kill -TERM "$pid"
wait "$pid"
got=$?
check "reproduce SIGTERM exits 143" test "$got" -eq 143
has "$TMP/rep1.err" "continues them" && ok "reproduce SIGTERM says how to go on" || bad "reproduce SIGTERM says how to go on" "$(tail -3 "$TMP/rep1.err")"
check "reproduce SIGTERM left a checkpoint" bash -c "ls '$TMP'/rep/train/*/checkpoints/ckpt_* >/dev/null 2>&1"

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
