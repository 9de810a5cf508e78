"""The learned planner's device: 'cpu' by default, 'cuda' only where torch sees a GPU, and a
clear error naming what is valid otherwise (also through `evaluate --device`)."""
from __future__ import annotations

import pytest
import torch

from pml_sumo.agents.pml import planner_device
from pml_sumo.cli import main
from pml_sumo.errors import ConfigError


def test_cpu_is_accepted_and_bad_devices_name_the_valid_ones():
    assert planner_device("cpu") == torch.device("cpu")
    with pytest.raises(ConfigError, match="valid: 'cpu', 'cuda'"):
        planner_device("not-a-device")
    with pytest.raises(ConfigError, match="not supported"):
        planner_device("meta")


@pytest.mark.skipif(torch.cuda.is_available(), reason="checks the message on a machine without a GPU")
def test_cuda_without_a_gpu_is_refused_before_any_episode_runs(tmp_path, capsys):
    with pytest.raises(ConfigError, match="no CUDA GPU"):
        planner_device("cuda")
    out = tmp_path / "out"
    assert main(["evaluate", "--town", "village", "--agent", "pml", "--device", "cuda", "--out", str(out)]) == 2
    assert "no CUDA GPU" in capsys.readouterr().err
    assert not (out / "results.csv").exists()


def test_device_goes_only_to_agents_that_imagine_with_a_model(tmp_path, capsys):
    assert main(["evaluate", "--town", "village", "--agent", "mp", "--device", "cpu:0", "--out", str(tmp_path / "o")]) == 2
    assert "none of the agents ['mp'] imagines with a model" in capsys.readouterr().err
