#!/usr/bin/env bash
# The paper's post-training ablation (Table 4) as DVC experiments: +MC, +MC+ADR, Full (+MC+ADR+PS)
# and Full with the identified actuator, each for every seed in SEEDS (default "0 1 2"; the seed sets
# the residual's training and the evaluation episodes); "None" (the base policy alone) is evaluated
# inside every run. Arguments name a subset of the variants (default: all four). Each experiment
# runs only the `posttrain` stage (everything upstream is cached; Table 1's stages downstream of it
# are not run, their outputs are not part of the record); its params, metrics and baseline commit are
# written to reports/ablation/<variant>-seed<N>.json (committed), from which the `ablation_report`
# stage renders reports/ablation.md (mean ± std over seeds). It needs a workspace without uncommitted
# changes, and restores every tracked file but the records at the end (the experiments leave the last
# one's params, lock and post-training outputs behind).
#   bash tools/ablation.sh                      # 4 variants x 3 seeds
#   SEEDS="0" bash tools/ablation.sh pt-mc pt-full
set -euo pipefail
cd "$(dirname "$0")/.."
ROWS=profiles/ablation.yaml  # the rows' posttrain flags (the GPU chain reads the same file)
mapfile -t ROW_NAMES < <(python tools/params_profile.py "$ROWS" --variants)
declare -A FLAGS=()
for variant in "${ROW_NAMES[@]}"; do
  sets=$(python tools/params_profile.py "$ROWS" --variant "$variant" --dvc-set) || exit 2
  FLAGS[$variant]=$(printf -- '-S %s ' $sets)
done
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=("${ROW_NAMES[@]}")
source tools/dvc_exp.sh
exp_begin tools/ablation.sh reports/ablation
for variant in "${variants[@]}"; do
  [ -n "${FLAGS[$variant]:-}" ] || { echo "tools/ablation.sh: unknown variant $variant (use ${!FLAGS[*]})" >&2; exit 2; }
done
for variant in "${variants[@]}"; do
  for seed in ${SEEDS:-0 1 2}; do
    name="$variant-seed$seed"
    # shellcheck disable=SC2086  # FLAGS holds several words on purpose
    dvc exp run -n "$name" ${FLAGS[$variant]} -S "posttrain.seed=$seed" posttrain
    python -m pipeline.ablation_record "$name"
  done
done
exp_end reports/ablation
dvc repro ablation_report
