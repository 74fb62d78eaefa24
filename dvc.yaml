stages:
  synth_library:
    cmd: python -m pipeline.synth_library
    deps:
      - pipeline/synth_library.py
      - omx_lib/motion/synthetic.py
      - omx_lib/motion/bvh.py
    params:
      - library
    outs:
      - data/raw/synthetic

  retarget:
    foreach: ${motions}
    do:
      cmd: python -m pipeline.retarget ${key} --source ${item.source} --format ${item.format} --fps ${item.fps} --set ${item.set}
      deps:
        - ${item.source}
        - pipeline/retarget.py
        - omx_lib/motion/bvh.py
        - omx_lib/motion/canonical.py
        - omx_lib/motion/g1_formats.py
        - omx_lib/motion/loading.py
        - omx_lib/motion/quat.py
        - omx_lib/motion/retarget.py
        - omx_lib/robot
      params:
        - retarget
      outs:
        - data/retargeted/${key}.npz
        - data/retargeted/${key}.json:
            cache: false

  score:
    foreach: ${motions}
    do:
      cmd: python -m pipeline.score ${key} --set ${item.set}
      deps:
        - data/retargeted/${key}.npz
        - pipeline/score.py
        - omx_lib/motion/difficulty.py
      metrics:
        - data/scores/${key}.json:
            cache: false

  difficulty_report:
    cmd: python -m pipeline.difficulty_report
    deps:
      - data/scores
      - pipeline/difficulty_report.py
      - omx_lib/report/difficulty.py
    params:
      - motions
    outs:
      - reports/difficulty.md:
          cache: false
    plots:
      - reports/figures/difficulty_radar.png:
          cache: false

  train_expert:
    foreach: ${expert_motions}
    do:
      cmd: python -m pipeline.train_expert ${item}
      deps:
        - data/retargeted/${item}.npz
        - pipeline/train_expert.py
        - omx_lib/sim
        - omx_lib/train/ppo.py
        - omx_lib/eval
        - omx_lib/robot
      params:
        - expert
      outs:
        - models/experts/${item}/checkpoint.pt:
            persist: true
        - models/experts/${item}/policy.onnx
        - models/experts/${item}/config.json:
            cache: false
        - models/experts/${item}/curve.csv:
            cache: false
      metrics:
        - models/experts/${item}/metrics.json:
            cache: false

  experts_report:
    cmd: python -m pipeline.experts_report
    deps:
      - models/experts
      - pipeline/experts_report.py
      - omx_lib/report/experts.py
    params:
      - expert_motions
      - motions
    outs:
      - reports/experts.md:
          cache: false

  distill:
    foreach:
      - flow
      - mlp_unified
    do:
      cmd: python -m pipeline.distill ${item}
      deps:
        - models/experts
        - pipeline/distill.py
        - omx_lib/policy
        - omx_lib/train/dagger.py
        - omx_lib/train/dagger_data.py
        - omx_lib/sim
        - omx_lib/eval
      params:
        - dagger
        - flow
        - mlp_unified
        - expert_motions
      outs:
        - data/dagger/${item}:
            persist: true
        - models/${item}/checkpoint.pt:
            persist: true
        - models/${item}/policy.onnx
        - models/${item}/config.json:
            cache: false
        - models/${item}/curve.csv:
            cache: false
      metrics:
        - models/${item}/metrics.json:
            cache: false

  distill_report:
    cmd: python -m pipeline.distill_report
    deps:
      - models/flow/metrics.json
      - models/mlp_unified/metrics.json
      - models/experts
      - pipeline/distill_report.py
      - omx_lib/report/distill.py
    params:
      - expert_motions
      - motions
    outs:
      - reports/distill.md:
          cache: false
    plots:
      - reports/figures/distill_curves.png:
          cache: false

  posttrain:
    cmd: python -m pipeline.posttrain
    deps:
      - models/flow/checkpoint.pt
      - models/flow/config.json
      - models/actuator/identified.yaml
      - pipeline/posttrain.py
      - omx_lib/train/posttrain.py
      - omx_lib/train/ppo.py
      - omx_lib/policy
      - omx_lib/sim
      - omx_lib/eval
    params:
      - posttrain
      - expert_motions
    outs:
      - models/residual/checkpoint.pt
      - models/residual/config.json:
          cache: false
      - models/residual/curve.csv:
          cache: false
    metrics:
      - models/residual/metrics.json:
          cache: false

  posttrain_report:
    cmd: python -m pipeline.posttrain_report
    deps:
      - models/residual/metrics.json
      - models/residual/curve.csv
      - pipeline/posttrain_report.py
      - omx_lib/report/posttrain.py
    params:
      - expert_motions
      - motions
    outs:
      - reports/posttrain.md:
          cache: false

  bench_log:
    cmd: python -m pipeline.bench_log
    deps:
      - models/experts/${bench_log.tracking.motion}
      - data/retargeted/${bench_log.tracking.motion}.npz
      - pipeline/bench_log.py
      - omx_lib/sysid/benchlog.py
      - omx_lib/sysid/mcap_log.py
      - omx_lib/sim
      - omx_lib/train/dagger.py
      - omx_lib/robot
    params:
      - bench_log
    outs:
      - data/measured

  sysid:
    cmd: python -m pipeline.sysid
    deps:
      - data/measured
      - pipeline/sysid.py
      - omx_lib/sysid
      - omx_lib/report/sysid.py
      - omx_lib/sim/actuator.py
    params:
      - sysid
    outs:
      - models/actuator/identified.yaml:
          cache: false
      - reports/sysid.md:
          cache: false
    plots:
      - reports/figures/sysid_bench_synthetic_left_leg.png:
          cache: false
      - reports/figures/sysid_tracking_synthetic_${bench_log.tracking.motion}.png:
          cache: false
