"""Batched G1 tracking environment over two physics backends (MuJoCo Batch on CPU, MuJoCo Warp on GPU)."""
