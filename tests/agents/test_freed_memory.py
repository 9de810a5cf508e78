"""The learned imaginer keeps freed memory in its process: per-decision feature maps are then
served from memory already faulted in, not from fresh pages."""
from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

FAULTS_PER_REUSE = textwrap.dedent("""
    import resource, sys
    import numpy as np
    if sys.argv[1] == "imaginer":
        from pml_sumo.agents.pml import LearnedImaginer
        from pml_sumo.models.forward import PRESETS, ForwardModel
        LearnedImaginer(ForwardModel(PRESETS["cpu"]))
    def faults():
        return resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    def decision():                            # feature maps of a few sizes, 16 MiB in all, then freed
        maps = [np.ones(n) for n in (1 << 20, 1 << 19, 1 << 19)]
        return sum(m.sum() for m in maps)
    decision()
    before = faults()
    for _ in range(5):
        decision()
    print((faults() - before) / 5)
""")


def _faults_per_reuse(mode: str) -> float:
    out = subprocess.run([sys.executable, "-c", FAULTS_PER_REUSE, mode], capture_output=True, text=True, check=True)
    return float(out.stdout.split()[-1])


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's allocator")
def test_learned_imaginer_reuses_freed_memory_instead_of_faulting_fresh_pages():
    pages = (16 << 20) // 4096
    assert _faults_per_reuse("plain") > pages / 4          # glibc gives most of it back and faults it in again
    assert _faults_per_reuse("imaginer") < pages / 20       # kept: (almost) no new page faults
