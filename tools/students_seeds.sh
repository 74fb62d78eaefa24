#!/usr/bin/env bash
# Table 1's students over DAgger seeds, on this machine's default run: for each seed in SEEDS (default
# "0 1 2") a DVC experiment with dagger.seed=N that runs only the students' distill and evaluate stages
# (the experts and everything upstream are cached; the seed sets the DAgger rollouts and the student's
# training, the evaluation episodes stay Table 1's). pipeline.students_seed_record writes each run's
# params and evaluations to reports/students_seeds/seed<N>/ (committed); then tools/seeds_report.py
# renders reports/students_over_seeds.md (mean ± std over seeds) from those folders. It needs a workspace
# without uncommitted changes, and restores every tracked file but the records at the end.
#   bash tools/students_seeds.sh            # seeds 0 1 2 (seed 0 is the default run: cached)
#   SEEDS="3 4" bash tools/students_seeds.sh   # more seeds; the report reads every recorded seed
set -euo pipefail
cd "$(dirname "$0")/.."
RECORDS=reports/students_seeds
STAGES=(distill@flow evaluate@flow distill@mlp_unified evaluate@mlp_unified)
source tools/dvc_exp.sh
exp_begin tools/students_seeds.sh "$RECORDS" reports/students_over_seeds.md
for seed in ${SEEDS:-0 1 2}; do
  [[ "$seed" =~ ^[0-9]+$ ]] || { echo "tools/students_seeds.sh: SEEDS: '$seed' is not a non-negative integer" >&2; exit 2; }
done
for seed in ${SEEDS:-0 1 2}; do
  name="students-seed$seed"
  dvc exp run -n "$name" -S "dagger.seed=$seed" "${STAGES[@]}"
  python -m pipeline.students_seed_record "$name"
done
exp_end "$RECORDS" reports/students_over_seeds.md
python tools/seeds_report.py --runs "$RECORDS"/seed* --out reports/students_over_seeds.md
