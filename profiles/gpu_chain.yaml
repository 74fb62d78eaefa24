# The whole study on one GPU (MuJoCo Warp): the campaign library (the synthetic standard and extreme
# sets, the synthetic unseen set held out, and the real clips of ../shared/fixtures/motions/ read from
# there), an expert per training motion, the paper-size flow student and the MLP baseline, the
# from-scratch baseline at the experts' summed budget, post-training, Table 1, Q2/Q3 and the videos.
#
#     python tools/params_profile.py profiles/gpu_chain.yaml && dvc repro     # git checkout params.yaml undoes it
#
# Every training stage resumes from its checkpoint, so an interrupted `dvc repro` is run again. The time
# budgets below count the training of every run of a stage (a resumed stage gets what is left of its
# budget). On a GPU machine without DVC, tools/gpu_chain.py runs the same stages in calls of a
# few minutes (README). Variant three_shipped ran on H200s: experts, flow student and its evaluation on
# 2026-12-22 (reports/gpu/); every stage through Table 1 on 2026-12-24 (reports/gpu_chain/), and the
# students with DAgger seeds 1 and 2 (reports/gpu_students_over_seeds.md). The whole profile has not run on a GPU.
overrides:
  motions.cmu_walk: {source: ../shared/fixtures/motions/cmu_12_01_walk.bvh, format: bvh, fps: 0, set: real}
  motions.lafan_dance: {source: ../shared/fixtures/motions/lafan1_dance1_subject2__bvhtools_test2.bvh, format: bvh, fps: 0, set: real}
  motions.lafan_fight: {source: ../shared/fixtures/motions/fight1_subject2.csv, format: g1_csv, fps: 30, set: real}
  motions.gangnam: {source: ../shared/fixtures/motions/G1_gangnam_style_V01.bvh_60hz.csv, format: g1_csv, fps: 60, set: real}
  motions.take_102: {source: ../shared/fixtures/motions/G1_Take_102.bvh_60hz.npz, format: npz, fps: 0, set: real}
  expert_motions: [walk, jog, turn_in_place, squat, side_step, arm_dance, jump, spin_jump, kick, cartwheel,
    forward_roll, kip_up, cmu_walk, lafan_dance, lafan_fight, gangnam, take_102]
  expert.source: shipped  # walk, squat and jump have shipped experts trained under profiles/gpu.yaml (this profile's expert keys): the chain evaluates them instead of training them again
  expert.backend: warp
  expert.device: cuda:0
  expert.num_envs: 4096
  expert.iterations: 100000  # the time budget stops training
  expert.max_train_minutes: 6.0  # walk reached 90 % training success in 2.6 min of one H100 (RESULTS, session 9)
  expert.init_noise_std: 0.5
  expert.log_every: 5
  expert.checkpoint_every: 25
  expert.torch_threads: 2
  dagger.backend: warp
  dagger.device: cuda:0
  dagger.num_envs: 4096
  dagger.rounds: 10
  dagger.batch_size: 4096
  dagger.epochs: 5
  dagger.matmul_precision: high  # TF32: the flow student's training step 1.59x faster than float32 on an H100 (RESULTS, session 23)
  flow.preset: paper
  scratch.backend: warp
  scratch.device: cuda:0
  scratch.num_envs: 4096
  scratch.env_steps: 0  # the sum of the experts' env steps: the paper's matched comparison
  posttrain.backend: warp
  posttrain.device: cuda:0
  posttrain.num_envs: 4096
  posttrain.iterations: 100000
  posttrain.max_train_minutes: 20.0
  # Table 4's episodes: 100 per clip and condition (the CPU default and the paper: 10). The test sets hold one clip per
  # motion, so 10 gave 30 episodes a row, whose 95 % intervals (~25 points wide) could not tell any two rows apart
  # (RESULTS, sessions 29-31). The rollouts of one evaluation run side by side, so on a GPU 100 should cost about what 10
  # do (not measured yet).
  posttrain.eval_rollouts: 100
  evaluate.backend: warp
  evaluate.device: cuda:0
  experiments.dagger: {num_envs: 4096, rounds: 5, steps_per_round: 250, epochs: 5, batch_size: 4096}
  experiments.scratch: {env_steps: 0, num_envs: 4096}
  scalability.library_sizes: [1, 6, 12, 17]
  scalability.eval_motions: 1
  capacity.sizes:  # over the `flow` section, whose preset is now the paper's
    small: {preset: small}
    medium: {preset: small, token_mlp: [256, 256], embed_dim: 512, head_mlp: [1024, 1024]}
    paper: {preset: paper}
variants:
  # The chain sized for one session's device time (~25 minutes of one GPU): the default synthetic
  # library without the real clips (../shared does not travel to the GPU machine), the three motions
  # with shipped GPU experts (standard walk and squat, extreme jump), short training budgets.
  three_shipped: &three_shipped
    motions.cmu_walk: null
    motions.lafan_dance: null
    motions.lafan_fight: null
    motions.gangnam: null
    motions.take_102: null
    expert_motions: [walk, squat, jump]
    scratch.max_train_minutes: 2.0
    posttrain.max_train_minutes: 3.0
  # The same chain with other DAgger seeds (the same shipped experts, the same evaluation seed): the
  # students' spread over seeds, which comparing flow and MLP needs (RESULTS, session 26). Run in a work
  # folder of its own with the stages distill@flow evaluate@flow distill@mlp_unified evaluate@mlp_unified.
  three_shipped_seed1: {<<: *three_shipped, dagger.seed: 1}
  three_shipped_seed2: {<<: *three_shipped, dagger.seed: 2}
  # The from-scratch baseline at the paper's matched budget, the shipped experts' summed env steps (128.8 M;
  # three_shipped's 2 minutes gave it 5 %, of which Warp's compilation took ~80 s): 1 310 PPO iterations,
  # ~0.76 s each on an H100, ~0.53 s on an H200 (2026-12-24, RESULTS sessions 28-29). On the finished three_shipped
  # chain: --state its parts, the stages through table1, and --again train_scratch evaluate@scratch table1
  # (it ran so on 2026-12-24: reports/gpu_chain/).
  three_shipped_scratch_matched: {<<: *three_shipped, scratch.max_train_minutes: 0.0}
  # Table 4's rows on one carried flow base (README, "Post-training variants on one distilled base"): every variant
  # trains the same 100 PPO iterations (9.8 M env steps). three_shipped's 3-minute budget gave +MC 134 iterations and
  # +MC+ADR 64 (its terrain env is slower), so the rows differed in training as well as in their flags. 100
  # iterations take ~2.2 min (MC) to ~4.7 min (ADR) of an H100 (RESULTS, sessions 30-31).
  three_shipped_table4: {<<: *three_shipped, posttrain.iterations: 100, posttrain.max_train_minutes: 0.0}
