# The one-GPU profile (MuJoCo Warp, BeyondMimic-scale batches): dotted params keys and their values.
# tools/gpu_experts.py merges `overrides` (and a run's variant) into params.yaml for each expert run.
overrides:
  expert.source: train  # the GPU profile makes the shipped experts; it never loads them
  expert.backend: warp
  expert.device: cuda:0
  expert.num_envs: 4096
  expert.iterations: 100000  # the time budget (max_train_minutes) stops training
  expert.init_noise_std: 0.5  # BeyondMimic: 1.0; on the CPU budget 1.0's action-rate penalty (-5.8/s) outweighs the tracking reward (<= 5/s) and PPO first learns to end episodes; on one H200 walk reached 90 % at 15.7 M steps with either (one seed, RESULTS session 18)
  expert.log_every: 5
  expert.checkpoint_every: 25
  expert.torch_threads: 2
variants:  # the learning-speed options, each switched from the profile's choice in turn (issue 15's steps-to-success runs)
  prior_on: {expert.action_prior: true}
  no_adaptive: {expert.adaptive_sampling: false}
  curriculum_on: {expert.termination_curriculum_iterations: 100}
  init_std_1: {expert.init_noise_std: 1.0}
  finetune: {expert.init: shipped}  # from the shipped expert's weights, after its reference moved
