#!/usr/bin/env bash
# The paper's post-training ablation (Table 4) as DVC experiments: +MC, +MC+ADR, Full (+MC+ADR+PS);
# "None" (the base policy alone) is evaluated inside every run. Then reports/ablation.md from
# `dvc exp show`. Each experiment reruns only `posttrain` (everything upstream is cached).
set -euo pipefail
cd "$(dirname "$0")/.."
dvc exp run -n pt-mc -S posttrain.mc=true -S posttrain.adr=false -S posttrain.ps=false
dvc exp run -n pt-mc-adr -S posttrain.mc=true -S posttrain.adr=true -S posttrain.ps=false
dvc exp run -n pt-full -S posttrain.mc=true -S posttrain.adr=true -S posttrain.ps=true
python -m pipeline.ablation_report
