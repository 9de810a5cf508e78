"""Markers for tests of one numeric path: bf16 runs only where this CPU runs it."""
from __future__ import annotations

import pytest

from pml_sumo.models.precision import numeric_support

_SUPPORT = numeric_support()

requires_bf16 = pytest.mark.skipif(
    not _SUPPORT.bf16_inference,
    reason=f"this CPU ({_SUPPORT.label()}) cannot run the bf16 oneDNN path: {_SUPPORT.probe_error}")
