stages:
  synth_library:
    cmd: python -m pipeline.synth_library
    deps:
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/bvh.py
    - omx_lib/motion/quat.py
    - omx_lib/motion/synthetic/__init__.py
    - omx_lib/motion/synthetic/acrobatics.py
    - omx_lib/motion/synthetic/body.py
    - omx_lib/motion/synthetic/catalogue.py
    - omx_lib/motion/synthetic/curves.py
    - omx_lib/motion/synthetic/design.py
    - omx_lib/motion/synthetic/jumps.py
    - omx_lib/motion/synthetic/locomotion.py
    - omx_lib/motion/synthetic/rotations.py
    - omx_lib/motion/synthetic/standard.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/synth_library.py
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
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/bvh.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/g1_formats.py
      - omx_lib/motion/loading.py
      - omx_lib/motion/quat.py
      - omx_lib/motion/retarget.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/geometry.py
      - omx_lib/robot/model.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/retarget.py
      params:
      - retarget
      - motions.${key}  # its optional BVH unit and up_axis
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
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/difficulty.py
      - omx_lib/motion/quat.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/geometry.py
      - omx_lib/robot/model.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/score.py
      metrics:
      - data/scores/${key}.json:
          cache: false
  difficulty_report:
    cmd: python -m pipeline.difficulty_report
    deps:
    - data/scores
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/difficulty.py
    - omx_lib/motion/quat.py
    - omx_lib/report/__init__.py
    - omx_lib/report/difficulty.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/geometry.py
    - omx_lib/robot/model.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/difficulty_report.py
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
      - models/shipped_experts
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/metrics.py
      - omx_lib/eval/rollout.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/layout.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/clips.py
      - omx_lib/motion/quat.py
      - omx_lib/policy/__init__.py
      - omx_lib/policy/export.py
      - omx_lib/policy/metadata.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/model.py
      - omx_lib/sim/__init__.py
      - omx_lib/sim/actuator.py
      - omx_lib/sim/actuator_warp.py
      - omx_lib/sim/backends.py
      - omx_lib/sim/config.py
      - omx_lib/sim/env.py
      - omx_lib/sim/fingerprint.py
      - omx_lib/sim/mdp.py
      - omx_lib/sim/obs_layout.py
      - omx_lib/sim/terms.py
      - omx_lib/sim/terrain.py
      - omx_lib/sim/tmath.py
      - omx_lib/train/__init__.py
      - omx_lib/train/expert.py
      - omx_lib/train/ppo.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/train_expert.py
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
      - models/experts/${item}/timing.json:
          cache: false
          persist: true
      metrics:
      - models/experts/${item}/metrics.json:
          cache: false
  experts_report:
    cmd: python -m pipeline.experts_report
    deps:
    - models/experts
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/report/__init__.py
    - omx_lib/report/common.py
    - omx_lib/report/experts.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/experts_report.py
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
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/metrics.py
      - omx_lib/eval/rollout.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/layout.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/clips.py
      - omx_lib/motion/quat.py
      - omx_lib/policy/__init__.py
      - omx_lib/policy/export.py
      - omx_lib/policy/flow.py
      - omx_lib/policy/loaders.py
      - omx_lib/policy/metadata.py
      - omx_lib/policy/mlp.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/model.py
      - omx_lib/sim/__init__.py
      - omx_lib/sim/actuator.py
      - omx_lib/sim/actuator_warp.py
      - omx_lib/sim/backends.py
      - omx_lib/sim/config.py
      - omx_lib/sim/env.py
      - omx_lib/sim/fingerprint.py
      - omx_lib/sim/mdp.py
      - omx_lib/sim/obs_layout.py
      - omx_lib/sim/terms.py
      - omx_lib/sim/terrain.py
      - omx_lib/sim/tmath.py
      - omx_lib/train/__init__.py
      - omx_lib/train/dagger.py
      - omx_lib/train/dagger_data.py
      - omx_lib/train/distributed.py
      - omx_lib/train/ppo.py
      - omx_lib/train/student.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/distill.py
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
      - models/${item}/timing.json:
          cache: false
          persist: true
      metrics:
      - models/${item}/metrics.json:
          cache: false
  distill_report:
    cmd: python -m pipeline.distill_report
    deps:
    - models/flow/metrics.json
    - models/flow/config.json
    - models/flow/curve.csv
    - models/mlp_unified/metrics.json
    - models/mlp_unified/config.json
    - models/mlp_unified/curve.csv
    - models/experts
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/report/__init__.py
    - omx_lib/report/common.py
    - omx_lib/report/distill.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/distill_report.py
    params:
    - expert_motions
    - motions
    outs:
    - reports/distill.md:
        cache: false
    plots:
    - reports/figures/distill_curves.png:
        cache: false
  train_scratch:
    cmd: python -m pipeline.train_scratch
    deps:
    - data/retargeted
    - models/experts
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/quat.py
    - omx_lib/policy/__init__.py
    - omx_lib/policy/export.py
    - omx_lib/policy/metadata.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sim/actuator_warp.py
    - omx_lib/sim/backends.py
    - omx_lib/sim/config.py
    - omx_lib/sim/env.py
    - omx_lib/sim/fingerprint.py
    - omx_lib/sim/mdp.py
    - omx_lib/sim/obs_layout.py
    - omx_lib/sim/terms.py
    - omx_lib/sim/terrain.py
    - omx_lib/sim/tmath.py
    - omx_lib/train/__init__.py
    - omx_lib/train/expert.py
    - omx_lib/train/ppo.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/train_scratch.py
    params:
    - expert_motions
    - motions
    - scratch
    outs:
    - models/scratch/checkpoint.pt:
        persist: true
    - models/scratch/policy.onnx
    - models/scratch/config.json:
        cache: false
    - models/scratch/curve.csv:
        cache: false
    - models/scratch/timing.json:
        cache: false
        persist: true
    metrics:
    - models/scratch/metrics.json:
        cache: false
  evaluate:
    foreach:
    - scratch
    - mlp_unified
    - flow
    do:
      cmd: python -m pipeline.evaluate ${item}
      deps:
      - data/retargeted
      - models/${item}/checkpoint.pt
      - models/${item}/config.json
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/metrics.py
      - omx_lib/eval/policies.py
      - omx_lib/eval/rollout.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/layout.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/clips.py
      - omx_lib/motion/quat.py
      - omx_lib/policy/__init__.py
      - omx_lib/policy/flow.py
      - omx_lib/policy/loaders.py
      - omx_lib/policy/mlp.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/model.py
      - omx_lib/sim/__init__.py
      - omx_lib/sim/actuator.py
      - omx_lib/sim/actuator_warp.py
      - omx_lib/sim/backends.py
      - omx_lib/sim/config.py
      - omx_lib/sim/env.py
      - omx_lib/sim/mdp.py
      - omx_lib/sim/obs_layout.py
      - omx_lib/sim/terms.py
      - omx_lib/sim/terrain.py
      - omx_lib/sim/tmath.py
      - omx_lib/train/__init__.py
      - omx_lib/train/posttrain.py
      - omx_lib/train/ppo.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/evaluate.py
      params:
      - evaluate
      - expert_motions
      - motions
      outs:
      - reports/metrics/${item}.parquet
      metrics:
      - reports/metrics/${item}.json:
          cache: false
  evaluate_posttrain:
    cmd: python -m pipeline.evaluate flow_posttrain
    deps:
    - data/retargeted
    - models/flow/checkpoint.pt
    - models/flow/config.json
    - models/residual/checkpoint.pt
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/metrics.py
    - omx_lib/eval/policies.py
    - omx_lib/eval/rollout.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/clips.py
    - omx_lib/motion/quat.py
    - omx_lib/policy/__init__.py
    - omx_lib/policy/flow.py
    - omx_lib/policy/loaders.py
    - omx_lib/policy/mlp.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sim/actuator_warp.py
    - omx_lib/sim/backends.py
    - omx_lib/sim/config.py
    - omx_lib/sim/env.py
    - omx_lib/sim/mdp.py
    - omx_lib/sim/obs_layout.py
    - omx_lib/sim/terms.py
    - omx_lib/sim/terrain.py
    - omx_lib/sim/tmath.py
    - omx_lib/train/__init__.py
    - omx_lib/train/posttrain.py
    - omx_lib/train/ppo.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/evaluate.py
    params:
    - evaluate
    - expert_motions
    - motions
    outs:
    - reports/metrics/flow_posttrain.parquet
    metrics:
    - reports/metrics/flow_posttrain.json:
        cache: false
  videos:
    cmd: python -m pipeline.videos
    deps:
    - data/retargeted
    - models/scratch/checkpoint.pt
    - models/scratch/config.json
    - models/mlp_unified/checkpoint.pt
    - models/mlp_unified/config.json
    - models/flow/checkpoint.pt
    - models/flow/config.json
    - models/residual/checkpoint.pt
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/metrics.py
    - omx_lib/eval/policies.py
    - omx_lib/eval/rollout.py
    - omx_lib/eval/test_sets.py
    - omx_lib/eval/video.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/clips.py
    - omx_lib/motion/quat.py
    - omx_lib/policy/__init__.py
    - omx_lib/policy/flow.py
    - omx_lib/policy/loaders.py
    - omx_lib/policy/mlp.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sim/actuator_warp.py
    - omx_lib/sim/backends.py
    - omx_lib/sim/config.py
    - omx_lib/sim/env.py
    - omx_lib/sim/mdp.py
    - omx_lib/sim/obs_layout.py
    - omx_lib/sim/terms.py
    - omx_lib/sim/terrain.py
    - omx_lib/sim/tmath.py
    - omx_lib/train/__init__.py
    - omx_lib/train/posttrain.py
    - omx_lib/train/ppo.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/videos.py
    params:
    - evaluate
    - expert_motions
    - motions
    - videos
    outs:
    - reports/videos:
        cache: false
  scalability:
    foreach: ${scalability.library_sizes}
    do:
      cmd: python -m pipeline.experiment scalability ${item}
      deps:
      - data/retargeted
      - models/experts
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/metrics.py
      - omx_lib/eval/policies.py
      - omx_lib/eval/rollout.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/layout.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/clips.py
      - omx_lib/motion/quat.py
      - omx_lib/policy/__init__.py
      - omx_lib/policy/export.py
      - omx_lib/policy/flow.py
      - omx_lib/policy/loaders.py
      - omx_lib/policy/metadata.py
      - omx_lib/policy/mlp.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/model.py
      - omx_lib/sim/__init__.py
      - omx_lib/sim/actuator.py
      - omx_lib/sim/actuator_warp.py
      - omx_lib/sim/backends.py
      - omx_lib/sim/config.py
      - omx_lib/sim/env.py
      - omx_lib/sim/fingerprint.py
      - omx_lib/sim/mdp.py
      - omx_lib/sim/obs_layout.py
      - omx_lib/sim/terms.py
      - omx_lib/sim/terrain.py
      - omx_lib/sim/tmath.py
      - omx_lib/train/__init__.py
      - omx_lib/train/dagger.py
      - omx_lib/train/dagger_data.py
      - omx_lib/train/distributed.py
      - omx_lib/train/experiments.py
      - omx_lib/train/expert.py
      - omx_lib/train/posttrain.py
      - omx_lib/train/ppo.py
      - omx_lib/train/student.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/distill.py
      - pipeline/experiment.py
      params:
      - expert_motions
      - motions
      - dagger
      - scratch
      - flow
      - mlp_unified
      - evaluate
      - experiments
      - scalability.eval_motions
      - scalability.methods
      outs:
      - models/experiments/scalability/${item}:
          persist: true
          cache: false
      metrics:
      - reports/metrics/scalability/${item}.json:
          cache: false
  capacity:
    foreach: ${capacity.sizes}
    do:
      cmd: python -m pipeline.experiment capacity ${key}
      deps:
      - data/retargeted
      - models/experts
      - omx_lib/__init__.py
      - omx_lib/errors.py
      - omx_lib/eval/__init__.py
      - omx_lib/eval/metrics.py
      - omx_lib/eval/policies.py
      - omx_lib/eval/rollout.py
      - omx_lib/eval/test_sets.py
      - omx_lib/io.py
      - omx_lib/layout.py
      - omx_lib/motion/__init__.py
      - omx_lib/motion/canonical.py
      - omx_lib/motion/clips.py
      - omx_lib/motion/quat.py
      - omx_lib/policy/__init__.py
      - omx_lib/policy/export.py
      - omx_lib/policy/flow.py
      - omx_lib/policy/loaders.py
      - omx_lib/policy/metadata.py
      - omx_lib/policy/mlp.py
      - omx_lib/robot/__init__.py
      - omx_lib/robot/g1.py
      - omx_lib/robot/model.py
      - omx_lib/sim/__init__.py
      - omx_lib/sim/actuator.py
      - omx_lib/sim/actuator_warp.py
      - omx_lib/sim/backends.py
      - omx_lib/sim/config.py
      - omx_lib/sim/env.py
      - omx_lib/sim/fingerprint.py
      - omx_lib/sim/mdp.py
      - omx_lib/sim/obs_layout.py
      - omx_lib/sim/terms.py
      - omx_lib/sim/terrain.py
      - omx_lib/sim/tmath.py
      - omx_lib/train/__init__.py
      - omx_lib/train/dagger.py
      - omx_lib/train/dagger_data.py
      - omx_lib/train/distributed.py
      - omx_lib/train/experiments.py
      - omx_lib/train/expert.py
      - omx_lib/train/posttrain.py
      - omx_lib/train/ppo.py
      - omx_lib/train/student.py
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/distill.py
      - pipeline/experiment.py
      params:
      - expert_motions
      - motions
      - dagger
      - scratch
      - flow
      - mlp_unified
      - evaluate
      - experiments
      - capacity.sizes.${key}
      - capacity.methods
      outs:
      - models/experiments/capacity/${key}:
          persist: true
          cache: false
      metrics:
      - reports/metrics/capacity/${key}.json:
          cache: false
  scaling_report:
    cmd: python -m pipeline.scaling_report
    deps:
    - reports/metrics/scalability
    - reports/metrics/capacity
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/report/__init__.py
    - omx_lib/report/common.py
    - omx_lib/report/scaling.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/scaling_report.py
    params:
    - expert_motions
    - motions
    - scalability.library_sizes
    - capacity.sizes
    outs:
    - reports/scaling.md:
        cache: false
    plots:
    - reports/figures/scalability.png:
        cache: false
    - reports/figures/capacity.png:
        cache: false
  table1:
    cmd: python -m pipeline.table1
    deps:
    - reports/metrics/scratch.json
    - reports/metrics/mlp_unified.json
    - reports/metrics/flow.json
    - reports/metrics/flow_posttrain.json
    - models/scratch/metrics.json
    - reports/videos
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/report/__init__.py
    - omx_lib/report/common.py
    - omx_lib/report/table1.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/table1.py
    params:
    - expert_motions
    - motions
    outs:
    - reports/table1.md:
        cache: false
  posttrain:
    cmd: python -m pipeline.posttrain
    deps:
    - models/flow/checkpoint.pt
    - models/flow/config.json
    - models/actuator/identified.yaml
    - omx_lib/__init__.py
    - omx_lib/digest.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/metrics.py
    - omx_lib/eval/resumable.py
    - omx_lib/eval/rollout.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/clips.py
    - omx_lib/motion/quat.py
    - omx_lib/policy/__init__.py
    - omx_lib/policy/export.py
    - omx_lib/policy/flow.py
    - omx_lib/policy/loaders.py
    - omx_lib/policy/metadata.py
    - omx_lib/policy/mlp.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sim/actuator_warp.py
    - omx_lib/sim/backends.py
    - omx_lib/sim/config.py
    - omx_lib/sim/env.py
    - omx_lib/sim/fingerprint.py
    - omx_lib/sim/mdp.py
    - omx_lib/sim/obs_layout.py
    - omx_lib/sim/terms.py
    - omx_lib/sim/terrain.py
    - omx_lib/sim/tmath.py
    - omx_lib/train/__init__.py
    - omx_lib/train/posttrain.py
    - omx_lib/train/ppo.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/posttrain.py
    params:
    - posttrain
    - expert_motions
    outs:
    - models/residual/checkpoint.pt:
        persist: true
    - models/residual/policy.onnx
    - models/residual/config.json:
        cache: false
    - models/residual/curve.csv:
        cache: false
    - models/residual/timing.json:
        cache: false
        persist: true
    metrics:
    - models/residual/metrics.json:
        cache: false
  posttrain_report:
    cmd: python -m pipeline.posttrain_report
    deps:
    - models/residual/metrics.json
    - models/residual/curve.csv
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/quat.py
    - omx_lib/report/__init__.py
    - omx_lib/report/common.py
    - omx_lib/report/posttrain.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sim/actuator_warp.py
    - omx_lib/sim/backends.py
    - omx_lib/sim/config.py
    - omx_lib/sim/env.py
    - omx_lib/sim/mdp.py
    - omx_lib/sim/obs_layout.py
    - omx_lib/sim/terms.py
    - omx_lib/sim/terrain.py
    - omx_lib/sim/tmath.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/posttrain_report.py
    params:
    - expert_motions
    - motions
    outs:
    - reports/posttrain.md:
        cache: false
  ablation_report:
    cmd: python -m pipeline.ablation_report
    deps:
    - reports/ablation
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/report/__init__.py
    - omx_lib/report/ablation.py
    - omx_lib/report/common.py
    - pipeline/__init__.py
    - pipeline/ablation_report.py
    - pipeline/common.py
    params:
    - expert_motions
    - motions
    outs:
    - reports/ablation.md:
        cache: false
  bench_log:
    cmd: python -m pipeline.bench_log
    deps:
    - models/experts/${bench_log.tracking.motion}
    - data/retargeted/${bench_log.tracking.motion}.npz
    - omx_lib/__init__.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/layout.py
    - omx_lib/motion/__init__.py
    - omx_lib/motion/canonical.py
    - omx_lib/motion/quat.py
    - omx_lib/policy/__init__.py
    - omx_lib/policy/flow.py
    - omx_lib/policy/loaders.py
    - omx_lib/policy/mlp.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sim/actuator_warp.py
    - omx_lib/sim/backends.py
    - omx_lib/sim/config.py
    - omx_lib/sim/env.py
    - omx_lib/sim/mdp.py
    - omx_lib/sim/obs_layout.py
    - omx_lib/sim/terms.py
    - omx_lib/sim/terrain.py
    - omx_lib/sim/tmath.py
    - omx_lib/sysid/__init__.py
    - omx_lib/sysid/benchlog.py
    - omx_lib/sysid/mcap_decode.py
    - omx_lib/sysid/mcap_log.py
    - omx_lib/sysid/plant.py
    - omx_lib/train/__init__.py
    - omx_lib/train/ppo.py
    - pipeline/__init__.py
    - pipeline/bench_log.py
    - pipeline/common.py
    params:
    - bench_log
    outs:
    - data/measured
  sysid:
    cmd: python -m pipeline.sysid
    deps:
    - data/measured
    - omx_lib/__init__.py
    - omx_lib/digest.py
    - omx_lib/errors.py
    - omx_lib/eval/__init__.py
    - omx_lib/eval/test_sets.py
    - omx_lib/io.py
    - omx_lib/report/__init__.py
    - omx_lib/report/sysid.py
    - omx_lib/robot/__init__.py
    - omx_lib/robot/g1.py
    - omx_lib/robot/model.py
    - omx_lib/sim/__init__.py
    - omx_lib/sim/actuator.py
    - omx_lib/sysid/__init__.py
    - omx_lib/sysid/identify.py
    - omx_lib/sysid/mcap_decode.py
    - omx_lib/sysid/mcap_log.py
    - omx_lib/sysid/plant.py
    - omx_lib/sysid/replay.py
    - omx_lib/sysid/sparse.py
    - pipeline/__init__.py
    - pipeline/common.py
    - pipeline/sysid.py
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
    - reports/figures/sysid_bench_synthetic_left_leg_proposed.png:
        cache: false
    - reports/figures/sysid_tracking_synthetic_${bench_log.tracking.motion}_proposed.png:
        cache: false
