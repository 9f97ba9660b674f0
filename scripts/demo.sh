#!/usr/bin/env bash
# The main job: set up, then train ResidualPPO (and plain PPO, for contrast)
# on the simulated double tank (docs/canonical-task.md, seed 1, 50,000 steps each), compare
# them with the P prior on the fixed evaluation set, and plot the learning
# curves and a tracking run (set points 2, 6, 9, 4, 1 cm) into runs/demo/report/.
#
#   scripts/demo.sh                       # examples/demo.toml
#   EXPERIMENT=examples/paper.toml OUT=runs/paper scripts/demo.sh   # 10 seeds
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${BUILD_DIR:-build}
aidrl=$build_dir/bin/aidrl
experiment=${EXPERIMENT:-examples/demo.toml}
out=${OUT:-runs/demo}

echo "== training (re-running skips finished runs; rm -rf $out to start over)"
"$aidrl" experiment "$experiment" --out "$out"
echo
echo "== result on the fixed evaluation set (100 episodes)"
"$aidrl" report "$out" --out "$out/report"
echo
echo "plots: $out/report/learning_curve_abs_error.png, $out/report/tracking_output.png, $out/report/tracking_input.png"
