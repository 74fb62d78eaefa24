# The one-GPU profile (MuJoCo Warp, BeyondMimic-scale batches): dotted params keys and their values.
# tools/gpu_experts.py merges `overrides` (and a run's variant) into params.yaml for each expert run.
overrides:
  expert.backend: warp
  expert.device: cuda:0
  expert.num_envs: 4096
  expert.iterations: 100000  # the time budget (max_train_minutes) stops training
  expert.init_noise_std: 1.0  # BeyondMimic's
  expert.log_every: 5
  expert.checkpoint_every: 25
  expert.torch_threads: 2
variants:
  prior_on: {expert.action_prior: true}
