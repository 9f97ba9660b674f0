#!/bin/bash
# Usage: scripts/robustness.sh [RUN_DIR]   (mean |e| per step on the fixed set; +- is the std over seeds 1..5)
# Robustness: policies trained with and without the ensemble, on plants off by +-20 %.
cd "$(dirname "$0")/.."
run=${1:-runs/pi_study}   # the output folder of: aidrl experiment examples/pi_study.toml
A=${BUILD_DIR:-build}/bin/aidrl
declare -A variants=( [nominal]="" [k-20%]="--set plant.k=0.096" [k+20%]="--set plant.k=0.144" [c-20%]="--set plant.c1=0.00152 --set plant.c2=0.00152" [c+20%]="--set plant.c1=0.00228 --set plant.c2=0.00228" )
for v in nominal "k-20%" "k+20%" "c-20%" "c+20%"; do
  for m in "ResidualPPO-PI__critic_warmup_updates=5__log_std_init=-1.0:examples/residual_ppo_pi.toml" "ResidualPPO-PI-ensemble:examples/residual_ppo_pi_ensemble.toml" "PI:examples/pi_prior_tuned.toml"; do
    name=${m%%:*}; manifest=${m#*:}
    vals=""
    if [ "$name" = PI ]; then
      vals=$($A evaluate $manifest ${variants[$v]} --csv "" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['mean_abs_error'])")
    else
      for s in 1 2 3 4 5; do
        x=$($A evaluate $manifest ${variants[$v]} --set learner.critic_warmup_updates=5 --checkpoint $run/$name/seed_$s/final.ckpt --csv "" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['mean_abs_error'])")
        vals="$vals $x"
      done
    fi
    python3 -c "import statistics as st,sys; v=[float(x) for x in sys.argv[3:]]; print('%-8s %-32s %.3f' % (sys.argv[1], sys.argv[2][:32], st.mean(v)) + (' +- %.3f' % st.pstdev(v) if len(v)>1 else ''))" "$v" "$name" $vals
  done
done
