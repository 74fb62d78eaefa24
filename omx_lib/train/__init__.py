"""Training glue: PPO experts (rsl-rl), later DAgger, distillation and post-training."""
