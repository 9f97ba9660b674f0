#!/usr/bin/env bash
# The main job: set up, train ResidualPPO on the simulated double tank
# (TASK.md, seed 1, 50,000 steps), compare it with the P prior on the fixed
# evaluation set, and plot the learning curve and a tracking run.
#
#   scripts/demo.sh                 # everything into runs/demo/
#   SEED=3 STEPS=20000 scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${BUILD_DIR:-build}
aidrl=$build_dir/bin/aidrl
out=${OUT:-runs/demo}
seed=${SEED:-1}
steps=${STEPS:-50000}
mkdir -p "$out"
rm -rf "$out/residual_ppo"

echo "== P prior alone on the fixed evaluation set"
"$aidrl" evaluate examples/p_prior.toml --csv "$out/p_prior_evaluation.csv"
prior_return=$("$aidrl" evaluate examples/p_prior.toml --csv "" --json | sed -n 's/.*"mean_abs_error_cm": \([-0-9.e]*\).*/\1/p')

echo "== ResidualPPO: training $steps steps with seed $seed"
"$aidrl" train examples/residual_ppo.toml --seed "$seed" --steps "$steps" --out "$out/residual_ppo"

echo "== Tracking run: set points 2, 6, 9, 4, 1 cm, 200 steps each, from empty tanks"
"$aidrl" simulate examples/p_prior.toml --out "$out/tracking_p_prior.csv"
"$aidrl" simulate examples/residual_ppo.toml --checkpoint "$out/residual_ppo/final.ckpt" --out "$out/tracking_residual_ppo.csv"

gnuplot -e "run='$out'; prior_abs_error=$prior_return" scripts/plot_demo.gp
echo "== plots: $out/learning_curve.png, $out/tracking.png (and .svg)"
