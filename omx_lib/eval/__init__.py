"""Tracking evaluation: rollouts over 10 s clips and the appendix's metrics."""
