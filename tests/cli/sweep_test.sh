#!/usr/bin/env bash
# sinav sweep as a user runs it: --list, the plain local run, --task (alone, via the Slurm
# script's body with SLURM_ARRAY_TASK_ID set, via GNU parallel), skipping finished cells,
# SIGTERM leaving a resumable cell, --report, and bad plans.
# Usage: bash sweep_test.sh <path-to-sinav> <source-dir>
set -u
SINAV="$(readlink -f "$1")"
SRC="$(readlink -f "${2:-.}")"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
PASS=0
FAIL=0
check() {
  local name="$1"
  shift
  if "$@" >/dev/null 2>&1; then PASS=$((PASS + 1)); echo "ok   $name"; else
    FAIL=$((FAIL + 1)); echo "FAIL $name"; fi
}
cd "$TMP"
if ! "$SINAV" train default --out probe --steps 2048 >/dev/null 2>&1; then
  echo "sinav built without libtorch: sweep training not tested"
  "$SINAV" sweep --help >/dev/null && echo "0 passed, 0 failed"
  exit 0
fi
cat >tiny.yaml <<'YAML'
observation: {history: 1}
policy: {lstm_hidden: 4, policy_layers: [8], value_layers: [8]}
ppo: {n_steps: 256, batch_size: 64}
train: {num_envs: 4, total_steps: 2048, checkpoint_every: 512, threads: 1}
YAML
cat >plan.yaml <<'YAML'
name: tiny
out: runs/tiny
configs: [tiny.yaml]
seeds: [0, 7]
variants:
  - {name: a}
  - {name: b, set: [reward.R_v=0]}
YAML
"$SINAV" sweep plan.yaml --list >list.txt 2>&1
check "--list has 4 cells" test "$(tail -n +2 list.txt | wc -l)" -eq 4
check "--list names cell 3" grep -q "^3 .* b .* 7 .*pending.*runs/tiny/tiny/b/seed7" list.txt

# Cell 1 alone, then through the Slurm script's body, then through GNU parallel.
check "--task 1" "$SINAV" sweep plan.yaml --task 1
check "cell 1 is a train run dir" test -s runs/tiny/tiny/a/seed7/model.pt
check "cell 1 has its seed" grep -q "seed: 7" runs/tiny/tiny/a/seed7/config.yaml
check "cell 1 has its variant" grep -q "R_v: 0.052" runs/tiny/tiny/a/seed7/config.yaml
"$SINAV" sweep plan.yaml --task 1 >again.txt 2>&1
check "a done cell is skipped" grep -q "is done" again.txt
check "Slurm script body" env SLURM_ARRAY_TASK_ID=2 PLAN=plan.yaml SINAV="$SINAV" \
  bash "$SRC/configs/sweeps/slurm_array.sh"
check "Slurm cell 2 (variant b)" grep -q "R_v: 0 " runs/tiny/tiny/b/seed0/config.yaml
if command -v parallel >/dev/null; then
  check "GNU parallel" parallel -j 2 "$SINAV" sweep plan.yaml --task {} ::: 0 1 2 3
else
  echo "GNU parallel not installed: skipped"
fi
check "every cell done" test "$("$SINAV" sweep plan.yaml --list | grep -c ' done ')" -eq 4

# --report: one row per variant, 2/2 finished, a curve figure, Markdown and HTML.
"$SINAV" sweep plan.yaml --report >report.txt 2>&1
check "report rows" grep -q "| tiny | b | 2/2 |" runs/tiny/report.md
check "report html" grep -q "<td>2/2</td>" runs/tiny/report.html
check "report figure" test -s runs/tiny/success_curves.png

# A plan that evaluates: eval.json and the adaptation benchmark's adaptation.json per cell, the
# cell "trained" until both are there, and the report's evaluation and adaptation tables.
printf 'name: ev\nout: runs/ev\nconfigs: [tiny.yaml]\nseeds: 1\neval:\n  scenarios: [circle_crossing_ho]\n  episodes: 2\n  adaptation: true\n' >ev_plan.yaml
check "evaluating plan runs" "$SINAV" sweep ev_plan.yaml --jobs 1
check "eval.json written" test -s runs/ev/tiny/base/seed0/eval.json
check "adaptation.json written" python3 -c "import json,sys; d=json.load(open('runs/ev/tiny/base/seed0/adaptation.json')); sys.exit(0 if len(d['families'])==3 else 1)"
rm runs/ev/tiny/base/seed0/adaptation.json
check "without its benchmark the cell is trained" grep -q " trained " <("$SINAV" sweep ev_plan.yaml --list)
check "the next run evaluates it" "$SINAV" sweep ev_plan.yaml --jobs 1
check "and it is done" grep -q " done " <("$SINAV" sweep ev_plan.yaml --list)
"$SINAV" sweep ev_plan.yaml --report >ev_report.txt 2>&1
check "report: adaptation table" grep -q "Adaptation benchmark" runs/ev/report.md
check "report: a learned row" grep -q "| tiny | base | standing | 1 |" runs/ev/report.md
check "report: straight beside it" grep -q "| straight (no learning) | base | passing |" runs/ev/report.md
printf 'configs: [tiny.yaml]\nseeds: 1\neval: {scenarios: [circle_crossing_ho], adaptation: 3}\n' >bad_ev.yaml
"$SINAV" sweep bad_ev.yaml --list >/dev/null 2>bad_ev.err
check "eval.adaptation must be a boolean" grep -q "bad_ev.yaml:3.*adaptation" bad_ev.err

# The plain local run of a plan with a longer cell, stopped by SIGTERM: exit 143, the cell is
# partial, and the next run resumes and finishes it.
sed 's/total_steps: 2048/total_steps: 4000000/; s/checkpoint_every: 512/checkpoint_every: 2048/' \
  tiny.yaml >long.yaml
printf 'name: long\nout: runs/long\nconfigs: [long.yaml]\nseeds: 1\n' >long_plan.yaml
"$SINAV" sweep long_plan.yaml --jobs 1 >long.log 2>&1 &
sweep=$!
for _ in $(seq 100); do [ -s runs/long/long/base/seed0/checkpoints/ckpt_000000002048.bin ] && break; sleep 0.1; done
kill -TERM "$sweep"
wait "$sweep"
code=$?
check "SIGTERM: exit 143" test "$code" -eq 143
check "SIGTERM: cell partial" grep -q "partial" <("$SINAV" sweep long_plan.yaml --list)
sed -i 's/total_steps: 4000000/total_steps: 8192/' long.yaml
# The budget is not part of what makes a cell stale: the cell resumes with the shorter budget.
"$SINAV" sweep long_plan.yaml --task 0 >resume.log 2>&1
check "resumed cell finishes" test -s runs/long/long/base/seed0/summary.json
check "resumed from a checkpoint" grep -q "(resuming)" resume.log

# Bad plans: exit 1 naming file:line or the cell.
printf 'configs: [tiny.yaml]\nseeds: 2\nsett: []\n' >bad1.yaml
"$SINAV" sweep bad1.yaml --list >/dev/null 2>bad1.err
check "unknown plan key" grep -q "bad1.yaml:3.*sett" bad1.err
printf 'configs: [tiny.yaml]\nseeds: 2\nvariants: [{name: x, set: [reward.R_vv=1]}]\n' >bad2.yaml
"$SINAV" sweep bad2.yaml --list >/dev/null 2>bad2.err
check "bad override names the cell" grep -q "cell 0 (tiny, x, seed 0).*R_vv" bad2.err
"$SINAV" sweep plan.yaml --task 9 >/dev/null 2>task.err
check "task out of range" grep -q "cell index 0 to 3" task.err

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
