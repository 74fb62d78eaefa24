#!/usr/bin/env bash
# The paper's post-training ablation (Table 4) as DVC experiments: +MC, +MC+ADR, Full (+MC+ADR+PS)
# and Full with the identified actuator; "None" (the base policy alone) is evaluated inside every
# run. Each experiment reruns only `posttrain` (everything upstream is cached); its params, metrics
# and baseline commit are written to reports/ablation/<name>.json (committed), from which the
# `ablation_report` stage renders reports/ablation.md. The workspace is restored at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
run() {
  local name=$1; shift
  dvc exp run -n "$name" "$@"
  python -m pipeline.ablation_record "$name"
}
run pt-mc -S posttrain.mc=true -S posttrain.adr=false -S posttrain.ps=false -S posttrain.actuator=nominal
run pt-mc-adr -S posttrain.mc=true -S posttrain.adr=true -S posttrain.ps=false -S posttrain.actuator=nominal
run pt-full -S posttrain.mc=true -S posttrain.adr=true -S posttrain.ps=true -S posttrain.actuator=nominal
run pt-identified -S posttrain.mc=true -S posttrain.adr=true -S posttrain.ps=true -S posttrain.actuator=identified
git checkout -- params.yaml dvc.lock
dvc checkout -q
dvc repro ablation_report
