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
  timeout -k 10 120 "$SINAV" "$@" >"$TMP/out" 2>"$TMP/err"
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

# --- Third pass (2026-12-19): recordings, mixtures, planners, the shield. -------------------------

# Planning costs what the robot can reach, not the distance to its goal: predictive on a 100 km
# scene of 50 steps (428 s and 827 MB before), and a signal ends an episode within a step.
cat >"$TMP/far.yaml" <<'YAML'
robot: {start: [-50000, 0], goal: [50000, 0]}
humans:
  - {start: [-49995, 0.2], goal: [-50005, 0.2]}
time_limit: 10
YAML
sed 's/time_limit: 10/time_limit: 20000/' "$TMP/far.yaml" >"$TMP/far_long.yaml"
code "predictive on a 100 km scene" 0 eval --policy predictive --scenario "$TMP/far.yaml" --episodes 1 --json
code "predictive, holonomic, on a 100 km scene" 0 eval --policy predictive --scenario "$TMP/far.yaml" --episodes 1 --set sim.kinematics=holonomic
code "straight --shield on a 100 km scene" 0 eval --policy straight --shield --scenario "$TMP/far.yaml" --episodes 1
# signal_within NAME SIGNAL WANT ARGS...: eval ARGS (a 100,000-step episode) stopped by SIGNAL
# after 2 s exits WANT within 10 s of the signal.
signal_within() {
  local name="$1" sig="$2" want="$3"
  shift 3
  "$SINAV" eval "$@" --json >"$TMP/sig.out" 2>"$TMP/sig.err" &
  local pid=$! waited=0
  sleep 2
  kill "-$sig" "$pid"
  while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 100 ]; do sleep 0.1; waited=$((waited + 1)); done
  if kill -0 "$pid" 2>/dev/null; then
    kill -9 "$pid"
    wait "$pid" 2>/dev/null
    bad "$name" "still running 10 s after SIG$sig"
    return
  fi
  wait "$pid"
  local got=$?
  if [ "$got" -eq "$want" ]; then ok "$name"; else bad "$name" "exit $got, expected $want: $(tail -c 300 "$TMP/sig.err")"; fi
}
signal_within "SIGTERM inside a long predictive episode" TERM 143 --policy predictive --scenario "$TMP/far_long.yaml" --episodes 1
signal_within "SIGINT inside a long shielded episode" INT 130 --policy predictive --shield --scenario "$TMP/far_long.yaml" --episodes 3 --set sim.kinematics=holonomic
has "$TMP/sig.err" "stopped" && ok "a stopped episode says so" || bad "a stopped episode says so" "$(tail -2 "$TMP/sig.err")"

# Recordings through SINAV_DATA_DIR: bad contents are exit 1 naming the file (and line), cut and
# escaped; the reader reads at most 64 MiB; coordinates and crowds within the scene files' limits.
# recording NAME WANT TEXT-FILE: `eval --scenario hotel` with biwi_hotel.txt replaced by TEXT-FILE.
recording() {
  local name="$1" want="$2" file="$3"
  rm -rf "$TMP/data" && mkdir -p "$TMP/data/eth_ucy"
  [ -n "$file" ] && cp "$file" "$TMP/data/eth_ucy/biwi_hotel.txt"
  SINAV_DATA_DIR="$TMP/data" code "$name" "$want" eval --policy still --scenario hotel --episodes 1
}
hotel="$SRC/data/eth_ucy/biwi_hotel.txt"
awk 'NR == 5 { $4 = "nan" } { print }' OFS='\t' "$hotel" >"$TMP/r_nan.txt"
recording "recording: a NaN coordinate" 1 "$TMP/r_nan.txt"
has "$TMP/err" "biwi_hotel.txt:5:" && ok "recording: the NaN's line" || bad "recording: the NaN's line" "$(cat "$TMP/err")"
{ head -20 "$hotel"; head -3 "$hotel"; } >"$TMP/r_back.txt"
recording "recording: frames going backwards" 1 "$TMP/r_back.txt"
{ cat "$hotel"; tail -1 "$hotel"; } >"$TMP/r_dup.txt"
recording "recording: the last line twice" 1 "$TMP/r_dup.txt"
: >"$TMP/r_empty.txt"
recording "recording: an empty file" 1 "$TMP/r_empty.txt"
if has "$TMP/err" "no pedestrians" && ! has "$TMP/err" ":0:"; then ok "recording: empty names no line 0"
else bad "recording: empty names no line 0" "$(cat "$TMP/err")"; fi
head -c 3000 /dev/urandom >"$TMP/r_garbage.txt"
printf '0\t1\t\001\002\033[31m\377\n' >>"$TMP/r_garbage.txt"
recording "recording: binary garbage" 1 "$TMP/r_garbage.txt"
if LC_ALL=C grep -q '[[:cntrl:]]' <(tr -d '\n' <"$TMP/err"); then bad "recording: no control bytes echoed" "$(cat -v "$TMP/err" | head -c 300)"
else ok "recording: no control bytes echoed"; fi
{ printf '0\t1\t'; head -c 400 /dev/zero | tr '\0' '7'; printf '\t2\n'; } >"$TMP/r_digits.txt"
recording "recording: a 400-digit number" 1 "$TMP/r_digits.txt"
{ printf '0\t1\t1\t2\t'; head -c 20000000 /dev/zero | tr '\0' 'x'; printf '\n'; } >"$TMP/r_long.txt"
recording "recording: a 20 MB line" 1 "$TMP/r_long.txt"
check "recording: the 20 MB line is cut" test "$(wc -c <"$TMP/err")" -lt 400
recording "recording: a missing file" 1 ""
rm -rf "$TMP/data" && mkdir -p "$TMP/data/eth_ucy" && ln -s /dev/zero "$TMP/data/eth_ucy/biwi_hotel.txt"
# A memory cap makes an unbounded read fail fast; AddressSanitizer's shadow memory cannot live under one.
(ldd "$SINAV" 2>/dev/null | grep -q libasan || ulimit -v 3000000
 SINAV_DATA_DIR="$TMP/data" timeout -k 5 60 "$SINAV" eval --policy still --scenario hotel --episodes 1 >"$TMP/out" 2>"$TMP/err")
got=$?
if [ "$got" -eq 1 ] && has "$TMP/err" "biwi_hotel.txt" && has "$TMP/err" "larger than"; then ok "recording: a link to /dev/zero"
else bad "recording: a link to /dev/zero" "exit $got: $(head -c 300 "$TMP/err")"; fi
awk 'NR == 5 { $3 = $3 + 1e12 } { print }' OFS='\t' "$hotel" >"$TMP/r_far.txt"
recording "recording: an offset of 1e12 m" 1 "$TMP/r_far.txt"
awk 'NR == 5 { $4 = "1e300" } { print }' OFS='\t' "$hotel" >"$TMP/r_1e300.txt"
recording "recording: y = 1e300" 1 "$TMP/r_1e300.txt"
has "$TMP/err" "within ±100000 m" && ok "recording: the bound is named" || bad "recording: the bound is named" "$(cat "$TMP/err")"
awk 'NR == 5 { $3 = "0x10" } { print }' OFS='\t' "$hotel" >"$TMP/r_hex.txt"
recording "recording: a hex number" 1 "$TMP/r_hex.txt"
{ cat "$hotel"; printf '18060\t9999\t0\t1e8\n'; } >"$TMP/r_standing.txt"
recording "recording: one person at y = 1e8" 1 "$TMP/r_standing.txt"
if has "$TMP/err" "pedestrian 9999" && has "$TMP/err" ":$(($(wc -l <"$hotel") + 1)):"; then ok "recording: the person and line are named"
else bad "recording: the person and line are named" "$(cat "$TMP/err")"; fi
awk 'BEGIN { for (i = 0; i < 5000; i++) printf "0\t%d\t%d\t0\n", i, i }' >"$TMP/r_crowd.txt"
recording "recording: 5,000 people in one frame" 1 "$TMP/r_crowd.txt"
if has "$TMP/err" "biwi_hotel.txt" && has "$TMP/err" "more than 4096 people" && ! has "$TMP/err" "max_humans"; then
  ok "recording: the crowd is named"
else bad "recording: the crowd is named" "$(cat "$TMP/err")"; fi
rm -rf "$TMP/data" && mkdir -p "$TMP/data/eth_ucy" && cp "$TMP/r_nan.txt" "$TMP/data/eth_ucy/biwi_hotel.txt"
SINAV_DATA_DIR="$TMP/data" code "recording in a mixture, --set" 1 eval --policy still --scenario "hotel+circle_crossing" --episodes 1 --set sim.dt=0.2
SINAV_DATA_DIR="$TMP/data" code "recording in a config" 1 config check default --set scenario.name=hotel

# Mixture weights whose sum overflows are refused (they gave the last part every episode).
code "mixture weights that overflow" 2 eval --policy still --scenario 'hotel*1e308+circle_crossing*1e308+passing_prox' --episodes 1
has "$TMP/err" "weights add up" && ok "mixture overflow message" || bad "mixture overflow message" "$(cat "$TMP/err")"

# Keys of the human distribution act on recorded people or are refused: unaware_share makes
# _reactive people unaware of the robot; speeds and, for replayed people, cooperation and
# unaware_share do not apply.
"$SINAV" eval --policy straight --scenario hotel_reactive --episodes 30 --json >"$TMP/aware.json" 2>/dev/null
"$SINAV" eval --policy straight --scenario hotel_reactive --episodes 30 --json \
  --set scenario.humans_distribution.unaware_share=1 >"$TMP/unaware.json" 2>/dev/null
check "unaware_share acts on hotel_reactive" python3 -c "
import json, sys
a, u = json.load(open('$TMP/aware.json'))[0], json.load(open('$TMP/unaware.json'))[0]
sys.exit(0 if u['collisions'] > a['collisions'] else 1)"
code "v_pref on a recorded scene" 2 eval --policy straight --scenario hotel_reactive --episodes 1 --set "scenario.humans_distribution.v_pref=[5,10]"
has "$TMP/err" "recorded speeds" && ok "v_pref message" || bad "v_pref message" "$(cat "$TMP/err")"
code "unaware_share on replayed people" 2 eval --policy straight --scenario hotel --episodes 1 --set scenario.humans_distribution.unaware_share=1
code "cooperation on replayed people" 2 eval --policy straight --scenario hotel --episodes 1 --set "scenario.humans_distribution.cooperation=[1,1]"
code "v_pref on a mixture with the circle" 0 eval --policy straight --scenario hotel+circle_crossing --episodes 1 --set "scenario.humans_distribution.v_pref=[0.5,0.6]"

# The oracles with what they cannot plan for: a typed combination is a usage error.
code "oracle on the unicycle" 2 eval --policy oracle --scenario zara1 --episodes 1
for scene in circle_crossing passing_prox "$TMP/far.yaml" hotel+circle_crossing hotel_reactive; do
  code "oracle on $(basename "$scene")" 2 eval --policy oracle --scenario "$scene" --episodes 1 --set sim.kinematics=holonomic
done
code "oracle_seen on circle_crossing" 2 eval --policy oracle_seen --scenario circle_crossing --episodes 1 --set sim.kinematics=holonomic
code "simulate --robot oracle on the unicycle" 2 simulate --robot oracle --scenario hotel --episodes 1
code "render --policy oracle on circle_crossing" 2 render --policy oracle --scenario circle_crossing --set sim.kinematics=holonomic --out "$TMP/o.png"
printf 'robot: {start: [0, 0], goal: [5, 0]}\n' >"$TMP/nobody.yaml"
code "oracle on a scene with nobody" 2 eval --policy oracle --scenario "$TMP/nobody.yaml" --episodes 1 --set sim.kinematics=holonomic
if has "$TMP/err" "nobody in it" && ! has "$TMP/err" "react"; then ok "oracle: nobody is said"
else bad "oracle: nobody is said" "$(cat "$TMP/err")"; fi
code "predictive with a step too long" 2 eval --policy predictive --scenario hotel --episodes 1 --set scenario.robot.v_pref=10 --set sim.dt=0.4

# One writer per output: a second writer of the same directory or file is refused, naming the
# first; the first's output is whole.
# second_writer NAME LOCKFILE FIRST-ARGS -- SECOND-ARGS: the second is refused while the first runs.
second_writer() {
  local name="$1" lock="$2"
  shift 2
  local first=()
  while [ "$1" != "--" ]; do first+=("$1"); shift; done
  shift
  "$SINAV" "${first[@]}" >"$TMP/first.out" 2>"$TMP/first.err" &
  local pid=$!
  for _ in $(seq 300); do grep -qs "^$pid$" "$lock" && break; sleep 0.1; done
  code "$name: the second is refused" 1 "$@"
  has "$TMP/err" "in use by another sinav process (PID $pid)" && ok "$name: the holder is named" || bad "$name: the holder is named" "$(cat "$TMP/err")"
  kill -TERM "$pid" 2>/dev/null
  wait "$pid"
}
second_writer "two eval --out" "$TMP/ev/.lock" eval --policy straight --scenario hotel --episodes 100000 --quiet --out "$TMP/ev" -- \
  eval --policy orca --scenario hotel --episodes 2 --seed 1 --out "$TMP/ev"
check "two eval --out: the first's episodes are kept" test "$(wc -l <"$TMP/ev/episodes_hotel.csv")" -gt 3
second_writer "two simulate --trajectories" "$TMP/t.csv.lock" simulate --episodes 1000000 --trajectories "$TMP/t.csv" -- \
  simulate --episodes 2 --trajectories "$TMP/t.csv"
second_writer "two render --out" "$TMP/r.png.lock" render --policy predictive --scenario "$TMP/far_long.yaml" --out "$TMP/r.png" -- \
  render --policy straight --scenario passing_prox --out "$TMP/r.png"
second_writer "two calibrate --out" "$TMP/c.md.lock" calibrate "$SRC/configs/calibration.yaml" --episodes 100000 --quiet --out "$TMP/c.md" -- \
  calibrate "$SRC/configs/calibration.yaml" --episodes 1 --out "$TMP/c.md"
code "a writer after the first ends" 0 render --policy straight --scenario passing_prox --out "$TMP/r.png"
check "no lock file is left beside a file" test ! -e "$TMP/r.png.lock"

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
# Only this sweep's children (their working directory is $TMP): other tests run sweeps beside it.
left=""
for pid in $(pgrep -f "sweep plan.yaml --task"); do
  [ "$(readlink "/proc/$pid/cwd" 2>/dev/null)" = "$(readlink -f "$TMP")" ] && left="$left $pid"
done
if [ -n "$left" ]; then bad "no child outlives the sweep" "$(ps -o pid=,args= -p "$(echo $left | tr ' ' ',')" 2>/dev/null)"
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
