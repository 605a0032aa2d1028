#!/usr/bin/env bash
# End to end: `sinav reproduce` on a tiny budget writes the report, the figures and the replay,
# reuses finished trainings on a second call, and `sinav eval`/`render` accept the trained model.
# Usage: reproduce_test.sh SINAV_BINARY SOURCE_DIR
set -u
sinav=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
check() {  # check NAME COMMAND...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}

out="$work/rep"
timeout 600 "$sinav" reproduce --steps 2048 --envs 4 --episodes 2 --out "$out" \
  --configs "$src/configs" >"$work/log1" 2>&1
rc=$?
check "reproduce exits 0" test $rc -eq 0
[ $rc -eq 0 ] || tail -20 "$work/log1"
check "report.md written" test -s "$out/report.md"
check "report.html written" test -s "$out/report.html"
check "replay.html written" test -s "$out/replay.html"
check "Table II in the report" grep -q "Table II" "$out/report.md"
check "paper numbers beside ours" grep -q "1.14 ± 0.04" "$out/report.md"
for m in si sa_k0 sa_k15; do
  check "model for $m" test -s "$out/train/${m}_seed0/model.pt"
  check "eval json for $m" python3 -c "import json,sys; d=json.load(open('$out/eval/${m}_seed0.json')); sys.exit(0 if len(d)==6 and all(x['episodes']==2 for x in d) else 1)"
done
for f in training_success adaptation_passing adaptation_standing circle_crossing_ho circle_crossing_he passing_prox passing_noprox standing_prox standing_noprox; do
  check "figure $f is a PNG" python3 -c "import sys; sys.exit(0 if open('$out/figures/$f.png','rb').read(8)==b'\x89PNG\r\n\x1a\n' else 1)"
done
check "html embeds the figures" grep -q "data:image/png;base64" "$out/report.html"
# Table I's reward from step 0: no warm-up in the shipped SI config, on any budget.
check "no warm-up" grep -q "reward_warmup_steps: 0 " "$out/train/si_seed0/config.yaml"
check "straight and orca rows beside the learned ones" grep -q "straight (no learning)" "$out/report.md"
check "orca row" grep -q "orca (no learning)" "$out/report.md"
check "the world is named" grep -q "of their personal space from the robot" "$out/report.md"
check "the log-std deviation is named" grep -q "log-std -1" "$out/report.md"
check "the CPU is named" grep -qF "Machine: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')" "$out/report.md"
check "adaptation table" grep -q "Adaptation: the robot's own clearance" "$out/report.md"
check "adaptation rows of a learned robot" grep -q "| Ours (SI) | standing | from_start |" "$out/report.md"
check "adaptation rows of a robot without learning" grep -q "| straight (no learning) | passing | deviation |" "$out/report.md"
for m in si_seed0 sa_k0_seed0 sa_k15_seed0 straight orca; do
  check "adaptation json for $m" python3 -c "import json,sys; d=json.load(open('$out/eval/${m}_adaptation.json')); sys.exit(0 if [f['family'] for f in d['families']]==['passing','standing','circle_he'] and d['families'][0]['episodes']==25 else 1)"
done
check "recorded pedestrians table" grep -q "Recorded pedestrians (ETH/UCY)" "$out/report.md"
check "recorded scene rows" grep -q "| zara2_reactive |" "$out/report.md"
check "oracle row (the floor)" grep -q "| oracle | univ |" "$out/report.md"
check "seen-oracle row" grep -q "| oracle_seen | hotel |" "$out/report.md"
check "shielded SI row" grep -q "| Ours (SI) + shield | eth |" "$out/report.md"
check "shielded straight row" grep -q "| straight + shield | zara2 |" "$out/report.md"
check "recorded figure" test -s "$out/figures/recorded_zara1.png"
check "baselines have no warm-up" grep -q "reward_warmup_steps: 0 " "$out/train/sa_k0_seed0/config.yaml"

# A second call reuses the trainings.
timeout 600 "$sinav" reproduce --steps 2048 --envs 4 --episodes 2 --out "$out" \
  --configs "$src/configs" >"$work/log2" 2>&1
check "second call exits 0" test $? -eq 0
check "second call reuses the trainings" test "$(grep -c 'reusing' "$work/log2")" -eq 3
check "second call trains nothing" bash -c "! grep -q 'reproduce: training' '$work/log2'"

# The trained model in eval and render; a model for another layout is refused.
model="$out/train/si_seed0/model.pt"
"$sinav" eval --policy "$model" --scenario passing_prox --episodes 2 --json >"$work/eval.json"
check "eval with the model" python3 -c "import json; d=json.load(open('$work/eval.json')); assert d[0]['episodes']==2"
check "render with the model" "$sinav" render --policy "$model" --scenario passing_prox --out "$work/f.svg"
for cmd in eval render; do
  extra="--episodes 1"
  [ "$cmd" = render ] && extra="--out $work/k.svg"
  # shellcheck disable=SC2086
  "$sinav" "$cmd" --policy "$model" --scenario passing_prox --set sim.kinematics=holonomic $extra \
    >/dev/null 2>"$work/kin.err"
  rc=$?
  check "$cmd: a unicycle model in a holonomic world exits 1" test $rc -eq 1
  check "$cmd: says what differs" grep -q "kinematics: expected unicycle, got holonomic" "$work/kin.err"
done
echo "garbage" >"$work/bad.pt"
"$sinav" eval --policy "$work/bad.pt" --scenario passing_prox --episodes 1 >/dev/null 2>"$work/err"
rc=$?
check "corrupt model exits 1" test $rc -eq 1
check "corrupt model error names the file" grep -q "bad.pt" "$work/err"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
