"""DVC stage scripts: each parses params, calls omx_lib and writes its outputs atomically.

Importing this package (every stage does, first) pins the instruction set of the numeric libraries
to AVX2 before any of them loads: torch's ATen kernels, MKL, oneDNN, numpy and the OpenBLAS under
numpy and scipy pick code paths by the CPU they find, so without it one stage on two hosts of one
machine kind, one with AVX-512 and one without, rounds differently and its results drift apart from
the first training iteration. (OpenBLAS picks its SkylakeX kernels on some AVX-512 hosts and its
Haswell ones on others: the synthetic library's BVH text differed by one digit between two such
hosts, and every stage after it.)
"""

import os

REPRODUCIBLE_CPU_ENV = {
    "ATEN_CPU_CAPABILITY": "avx2",
    "MKL_CBWR": "AVX2,STRICT",
    "ONEDNN_MAX_CPU_ISA": "AVX2",
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
    "OPENBLAS_CORETYPE": "Haswell",
}
for _key, _value in REPRODUCIBLE_CPU_ENV.items():
    os.environ.setdefault(_key, _value)
