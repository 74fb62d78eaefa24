# The CPU fallback for an expert of the default motions (issue: GPU machines scarce): one physics
# thread and one torch thread, beside other work, resumable; same PPO and env as the GPU profile.
overrides:
  expert.source: train  # the fallback makes shipped experts; it never loads them
  expert.num_envs: 256
  expert.iterations: 100000  # the time budget (max_train_minutes) stops training
  expert.init_noise_std: 0.5  # BeyondMimic: 1.0; at 1.0 the action-rate penalty of the noise (-5.8/s) outweighs the tracking reward (<= 5/s) and PPO first learns to end episodes (benchmarks/RESULTS.md)
  expert.log_every: 10
  expert.checkpoint_every: 20
  expert.nthread: 1
  expert.torch_threads: 1
variants:
  prior_on: {expert.action_prior: true}
  finetune: {expert.init: shipped}  # from the shipped expert's weights, after its reference moved
