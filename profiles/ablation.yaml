# The paper's post-training ablation (Table 4): each row a variant of the `posttrain` flags ("None", the
# base policy alone, is evaluated inside every row's run). Read by tools/ablation.sh (DVC experiments on
# this machine) and by tools/gpu_chain.py --overlay profiles/ablation.yaml:<row> (the rows on a GPU).
overrides: {}
variants:
  pt-mc: {posttrain.mc: true, posttrain.adr: false, posttrain.ps: false, posttrain.actuator: nominal}
  pt-mc-adr: {posttrain.mc: true, posttrain.adr: true, posttrain.ps: false, posttrain.actuator: nominal}
  pt-full: {posttrain.mc: true, posttrain.adr: true, posttrain.ps: true, posttrain.actuator: nominal}
  pt-identified: {posttrain.mc: true, posttrain.adr: true, posttrain.ps: true, posttrain.actuator: identified}
