#!/usr/bin/env bash
# The sinav CLI run as a user would: bash cli_test.sh <path-to-sinav> <source-dir>
# Prints 'N passed, M failed' and exits non-zero when anything failed.
set -u
SINAV="$1"
SRC="${2:-.}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
PASS=0
FAIL=0

ok() { PASS=$((PASS + 1)); echo "ok   $1"; }
bad() { FAIL=$((FAIL + 1)); echo "FAIL $1"; [ -n "${2:-}" ] && echo "     $2"; }

# run NAME EXPECTED_CODE ARGS...: runs sinav with a timeout; stdout/stderr in $TMP/out, $TMP/err.
run() {
  local name="$1" want="$2"
  shift 2
  timeout 60 "$SINAV" "$@" >"$TMP/out" 2>"$TMP/err"
  local code=$?
  if [ "$code" -ge 124 ]; then
    bad "$name" "exit $code (crash or hang): $(head -c 300 "$TMP/err")"
    return 1
  fi
  if [ "$code" -ne "$want" ]; then
    bad "$name" "exit $code, expected $want: $(head -c 300 "$TMP/err")"
    return 1
  fi
  return 0
}

# expect_in NAME FILE TEXT...: every TEXT occurs in FILE.
expect_in() {
  local name="$1" file="$2"
  shift 2
  for t in "$@"; do
    if ! grep -qF -- "$t" "$file"; then
      bad "$name" "'$t' missing from: $(head -c 400 "$file")"
      return 1
    fi
  done
  ok "$name"
}

# --json prints one valid JSON object with the documented keys.
if run "simulate --json" 0 simulate --episodes 3 --json; then
  if python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
keys = ["scenario", "robot", "episodes", "success", "collisions", "timeouts",
        "proxemic_violations", "human_human_collisions", "human_human_violations",
        "robot_time_mean"]
missing = [k for k in keys if k not in d]
assert not missing, missing
assert d["episodes"] == 3
assert d["success"] + d["collisions"] + d["timeouts"] == 3
' "$TMP/out" 2>"$TMP/py"; then
    ok "simulate --json keys"
  else
    bad "simulate --json keys" "$(cat "$TMP/py")"
  fi
fi

# Same seed, same output; every scenario and robot runs.
for sc in circle_crossing circle_crossing_ho circle_crossing_he passing_prox passing_noprox \
  square_crossing; do
  for robot in orca straight; do
    run "simulate $sc $robot" 0 simulate --scenario "$sc" --robot "$robot" --episodes 2 --json &&
      ok "simulate $sc $robot"
  done
done
run "seed a" 0 simulate --episodes 4 --seed 9 --json && cp "$TMP/out" "$TMP/a.json"
run "seed b" 0 simulate --episodes 4 --seed 9 --json && cp "$TMP/out" "$TMP/b.json"
if cmp -s "$TMP/a.json" "$TMP/b.json"; then ok "same seed same result"; else bad "same seed same result"; fi
run "text output" 0 simulate --episodes 2 && expect_in "text output" "$TMP/out" success collisions timeouts
run "humans option" 0 simulate --episodes 1 --humans 20 --json &&
  expect_in "humans option" "$TMP/out" '"humans": 20'

# --trajectories writes the CSV with its header and one row per (step, agent).
if run "trajectories" 0 simulate --episodes 2 --humans 3 --trajectories "$TMP/traj.csv"; then
  if [ "$(head -n 1 "$TMP/traj.csv")" = "step,episode,agent,x,y,vx,vy,r_prox" ] &&
    python3 -c '
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no rows"
assert {r["episode"] for r in rows} == {"0", "1"}
assert {r["agent"] for r in rows} == {"0", "1", "2", "3"}
assert rows[0]["step"] == "0"
for r in rows: [float(r[k]) for k in ("x", "y", "vx", "vy", "r_prox")]
' "$TMP/traj.csv" 2>"$TMP/py"; then
    ok "trajectories CSV"
  else
    bad "trajectories CSV" "$(head -n 2 "$TMP/traj.csv") $(cat "$TMP/py")"
  fi
fi
run "trajectories unwritable" 1 simulate --episodes 1 --trajectories /nonexistent/dir/t.csv &&
  expect_in "trajectories unwritable" "$TMP/err" "/nonexistent/dir/t.csv"

# Usage errors: exit 2, with the valid names listed.
run "unknown scenario" 2 simulate --scenario nowhere &&
  expect_in "unknown scenario lists names" "$TMP/err" circle_crossing_ho passing_prox square_crossing
run "unknown robot" 2 simulate --robot teleport &&
  expect_in "unknown robot lists names" "$TMP/err" orca straight
run "episodes 0" 2 simulate --episodes 0 && ok "episodes 0"
run "episodes -1" 2 simulate --episodes -1 && ok "episodes -1"
run "episodes abc" 2 simulate --episodes abc && ok "episodes abc"
run "humans -3" 2 simulate --humans -3 && ok "humans -3"
run "humans 0" 2 simulate --humans 0 && ok "humans 0"
run "unknown flag" 2 simulate --bogus && ok "unknown flag"
run "no subcommand" 2 && ok "no subcommand"
run "help" 0 simulate --help && expect_in "help" "$TMP/out" --scenario --robot --episodes

# Scene files: a good one runs; a malformed one is exit 1 naming file, line and key.
cat >"$TMP/good.yaml" <<'YAML'
robot: {start: [-5, 0], goal: [5, 0]}
humans:
  - {start: [3, 0.2], goal: [-7, 0.2], v_pref: 0.8, r_prox: 0.5, c: 0.5}
YAML
run "scene file" 0 simulate --scenario "$TMP/good.yaml" --episodes 2 --json &&
  expect_in "scene file" "$TMP/out" '"humans": 1'
cat >"$TMP/bad.yaml" <<'YAML'
robot: {start: [-5, 0], goal: [5, 0]}
humans:
  - start: [3, 0.2]
    goal: [-7, 0.2]
    v_pref: quick
YAML
run "malformed scene" 1 simulate --scenario "$TMP/bad.yaml" &&
  expect_in "malformed scene message" "$TMP/err" "$TMP/bad.yaml:5" "humans[0].v_pref"
printf 'robot: {start: [0, 0], goal: [1, 0]\nhumans: [\n' >"$TMP/syntax.yaml"
run "scene syntax error" 1 simulate --scenario "$TMP/syntax.yaml" &&
  expect_in "scene syntax error message" "$TMP/err" "$TMP/syntax.yaml:"
run "missing scene file" 1 simulate --scenario "$TMP/none.yaml" &&
  expect_in "missing scene file message" "$TMP/err" "$TMP/none.yaml"
run "scene file humans mismatch" 2 simulate --scenario "$TMP/good.yaml" --humans 5 &&
  expect_in "scene file humans mismatch message" "$TMP/err" "--humans: 5 does not match the scene file"
for f in "$SRC"/configs/scenes/*.yaml; do
  [ -e "$f" ] || continue
  run "shipped scene $(basename "$f")" 0 simulate --scenario "$f" --episodes 1 &&
    ok "shipped scene $(basename "$f")"
done

# World overrides: --set reaches the simulator, a bad key is exit 1 naming it.
run "simulate --set" 0 simulate --episodes 3 --json --set sim.human_robot_space=0 &&
  cp "$TMP/out" "$TMP/col.json"
run "simulate default world" 0 simulate --episodes 3 --json --set sim.human_robot_space=1 &&
  cp "$TMP/out" "$TMP/full.json"
if ! cmp -s "$TMP/col.json" "$TMP/full.json"; then ok "--set changes the world"; else
  bad "--set changes the world" "same output with human_robot_space 0 and 1"; fi
run "simulate --set bad key" 2 simulate --episodes 1 --set sim.human_robot_spaec=0 &&
  expect_in "simulate --set bad key" "$TMP/err" "human_robot_spaec"
run "eval --set" 0 eval --policy straight --scenario passing_prox --episodes 1 \
  --set sim.human_robot_space=0.5 && expect_in "eval --set" "$TMP/out" passing_prox

# The planning robots and the shield (docs/recorded.md): the oracle needs the holonomic robot and
# says so (a usage error); with it, it crosses; any policy takes --shield.
run "oracle on the unicycle" 2 eval --policy oracle --scenario zara1 --episodes 1 &&
  expect_in "oracle on the unicycle" "$TMP/err" "sim.kinematics=holonomic"
run "oracle" 0 eval --policy oracle --scenario zara1 --episodes 2 --json \
  --set sim.kinematics=holonomic && expect_in "oracle" "$TMP/out" '"collisions": 0'
run "oracle_seen" 0 eval --policy oracle_seen --scenario zara1 --episodes 2 --json \
  --set sim.kinematics=holonomic &&
  expect_in "oracle_seen" "$TMP/out" '"policy": "oracle_seen"' '"timeouts": 0'
run "oracle_seen among reactive people" 2 eval --policy oracle_seen --scenario zara1_reactive \
  --episodes 1 --set sim.kinematics=holonomic &&
  expect_in "oracle_seen among reactive people" "$TMP/err" "react to the robot"
run "eval --shield" 0 eval --policy straight --shield --scenario zara1 --episodes 2 --json &&
  expect_in "eval --shield" "$TMP/out" '"policy": "straight+shield"' collisions_with_newcomers
run "render --shield" 0 render --policy straight --shield --scenario zara1 --out "$TMP/shield.png" &&
  expect_in "render --shield" "$TMP/out" "straight+shield" && [ -s "$TMP/shield.png" ] &&
  ok "render --shield draws"
# The adaptation benchmark: its three families, the JSON read by reproduce, the samples' CSV, and
# the refusals of what it does not take.
run "eval --adaptation" 0 eval --policy straight --adaptation --episodes 4 --out "$TMP/adapt" &&
  expect_in "eval --adaptation" "$TMP/out" "passing" "standing" "circle_he" "deviation" \
    "from_start" && expect_in "eval --adaptation csv" "$TMP/adapt/adaptation.csv" \
    "family,measure,r_prox,clearance,entries" "standing,from_start,0.800000" && ok "eval --adaptation"
run "eval --adaptation --json" 0 eval --policy orca --adaptation --episodes 2 --json \
  --set sim.human_robot_space=0 &&
  expect_in "eval --adaptation --json" "$TMP/out" '"family": "passing"' '"slope"' '"r2"' &&
  ok "eval --adaptation --json"
run "eval --adaptation with --scenario" 2 eval --policy straight --adaptation \
  --scenario circle_crossing_ho && expect_in "eval --adaptation with --scenario" "$TMP/err" \
  "drop --scenario" && ok "eval --adaptation with --scenario"
run "eval --inference unknown" 2 eval --policy straight --inference onnx --episodes 1 &&
  expect_in "eval --inference unknown" "$TMP/err" "onnx not in {fused,torchscript}"

# sinav calibrate on the shipped plan, a few episodes: every world and every table.
if run "calibrate" 0 calibrate "$SRC/configs/calibration.yaml" --episodes 3 --out "$TMP/cal.md"; then
  expect_in "calibrate tables" "$TMP/cal.md" "crowd alone" "Robots that ignore" "Passing" \
    "What a learner sees first" "| collision_only |" "| spec_first_defaults |"
fi
printf 'worlds:\n  - {name: a, set: [sim.human_robot_space=2]}\n' >"$TMP/badplan.yaml"
run "calibrate bad world" 1 calibrate "$TMP/badplan.yaml" --episodes 1 &&
  expect_in "calibrate bad world" "$TMP/err" "calibration world 'a'" "human_robot_space"
printf 'worlds:\n  - {name: a}\n  - {name: a}\n' >"$TMP/dupplan.yaml"
run "calibrate duplicate world" 1 calibrate "$TMP/dupplan.yaml" --episodes 1 &&
  expect_in "calibrate duplicate world" "$TMP/err" "appears twice"

# config keys: the field tables, one section or all; an unknown section is a usage error.
run "config keys sim" 0 config keys sim &&
  expect_in "config keys sim" "$TMP/out" "| \`dt\` | 0.2 | s |" "| \`human_robot_space\` |"
run "config keys all" 0 config keys && expect_in "config keys all" "$TMP/out" "\`train\`:" "| \`R_prox\` |"
run "config keys unknown" 2 config keys simm && expect_in "config keys unknown" "$TMP/err" "simm" "known:"

# train flags pass the ranges of the keys they set (exit 2, naming the flag) before any training.
for bad_flag in "--steps 0" "--steps -5" "--steps 1e17" "--steps 100" "--seed -1" "--envs 2.5" \
  "--envs 0" "--threads 0"; do
  # shellcheck disable=SC2086
  run "train $bad_flag" 2 train default --out "$TMP/flagrun" $bad_flag &&
    expect_in "train $bad_flag" "$TMP/err" "${bad_flag%% *}:"
done
if [ -e "$TMP/flagrun" ]; then bad "train bad flags write nothing" "$TMP/flagrun exists"; else
  ok "train bad flags write nothing"; fi

# Seeds are 0 to 2^64 - 1 and episode counts 1 to 10^6 in every command (usage errors, exit 2).
for cmd in simulate eval render; do
  for bad_seed in -1 18446744073709551616 1e3; do
    run "$cmd --seed $bad_seed" 2 "$cmd" --seed "$bad_seed" &&
      expect_in "$cmd --seed $bad_seed" "$TMP/err" "is not a seed"
  done
done
run "largest seed" 0 simulate --episodes 1 --seed 18446744073709551615 && ok "largest seed"
run "eval --episodes 1e8" 2 eval --policy straight --episodes 100000000 &&
  expect_in "eval --episodes 1e8" "$TMP/err" "not in range 1 to 1000000"

# Bad files: a directory, a repeated key, coordinates out of range — exit 1 naming the problem.
mkdir -p "$TMP/dir.yaml"
run "directory as config" 1 config check "$TMP/dir.yaml" &&
  expect_in "directory as config" "$TMP/err" "is a directory"
run "root as config" 1 config check / && expect_in "root as config" "$TMP/err" "is a directory"
printf 'reward:\n  r_si: 2\nreward:\n  R_g: 5\n' >"$TMP/dup.yaml"
run "duplicate key" 1 config show "$TMP/dup.yaml" &&
  expect_in "duplicate key" "$TMP/err" "dup.yaml:3" "duplicate key 'reward'" "line 1"
printf 'robot: {start: [1e30, 0], goal: [-1e30, 0]}\n' >"$TMP/far.yaml"
for cmd in simulate eval render; do
  extra=""
  [ "$cmd" = eval ] && extra="--policy straight --episodes 1"
  [ "$cmd" = render ] && extra="--out $TMP/far.png"
  # shellcheck disable=SC2086
  run "$cmd far scene" 1 "$cmd" --scenario "$TMP/far.yaml" $extra &&
    expect_in "$cmd far scene" "$TMP/err" "robot.start" "within"
done
# A goal 180 km away at v_pref 1 mm/s: the episode is capped (100000 steps), not 1e11 s long.
printf 'robot: {start: [90000, 0], goal: [-90000, 0], v_pref: 0.001}\n' >"$TMP/slow.yaml"
run "episode cap" 0 simulate --scenario "$TMP/slow.yaml" --episodes 1 --json &&
  expect_in "episode cap" "$TMP/out" '"timeouts": 1'
# A 180 km scene is drawn at a smaller scale (a panel stays within 4,000 pt; at 50 pt/m cairo
# aborted, leaving a temp file behind).
for ext in png svg pdf; do
  run "render 180 km ($ext)" 0 render --scenario "$TMP/slow.yaml" --out "$TMP/big.$ext" &&
    [ -s "$TMP/big.$ext" ] && ok "render 180 km ($ext)"
done
if ls "$TMP"/big.*.tmp.* >/dev/null 2>&1; then bad "renders leave no temp file" "$(ls "$TMP"/big.*)"
else ok "renders leave no temp file"; fi
# A figure that cannot be written leaves no file behind (written to a temp file, then renamed).
run "render into a missing directory" 1 render --scenario passing_prox --out "$TMP/nodir/f.png"
if ls "$TMP"/nodir* >/dev/null 2>&1; then bad "failed render leaves no file" "$(ls "$TMP"/nodir*)"
else ok "failed render leaves no file"; fi

# Training runs: a lock per run directory, SIGTERM like Ctrl-C (exit 143, resumable), and a lock
# of a killed run does not block. Only with libtorch.
if "$SINAV" train default --out "$TMP/probe_torch" --steps 2048 >/dev/null 2>&1; then
  cfg="$SRC/configs/socially_aware_k0.yaml"
  "$SINAV" train "$cfg" --out "$TMP/locked" --steps 400000 \
    --set train.checkpoint_every=2048 >"$TMP/first.log" 2>&1 &
  first=$!
  for _ in $(seq 50); do [ -s "$TMP/locked/progress.csv" ] && break; sleep 0.2; done
  run "second writer refused" 1 train "$cfg" --out "$TMP/locked" --resume &&
    expect_in "second writer refused" "$TMP/err" "in use by another sinav process (PID $first)"
  run "second writer --force refused" 1 train "$cfg" --out "$TMP/locked" --force &&
    ok "second writer --force refused"
  [ -s "$TMP/locked/progress.csv" ] && ok "the first run's files survive" ||
    bad "the first run's files survive" "progress.csv gone"
  kill -TERM "$first"
  wait "$first"
  code=$?
  [ "$code" -eq 143 ] && ok "SIGTERM exits 143" || bad "SIGTERM exits 143" "exit $code"
  expect_in "SIGTERM checkpoint" "$TMP/first.log" "terminated at step" "continue with --resume"
  # kill -9 leaves the lock file; its flock died with the process.
  "$SINAV" train "$cfg" --out "$TMP/locked" --resume --steps 400000 >/dev/null 2>&1 &
  victim=$!
  sleep 2
  kill -KILL "$victim"
  wait "$victim" 2>/dev/null
  run "resume after kill -9" 0 train "$cfg" --out "$TMP/locked" --resume --steps 8192 &&
    ok "resume after kill -9"
fi

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
