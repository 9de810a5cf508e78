"""The numeric path: 'auto' chooses what this CPU runs, 'bf16' where it cannot is refused in one
line naming the CPU and the option that works, the environment forces the portable path, and
the fp32 fallback decides as the bf16 path does."""
from __future__ import annotations

import numpy as np
import pytest
from support.numeric import requires_bf16

from pml_sumo.errors import ConfigError
from pml_sumo.models import precision as prec
from pml_sumo.models.precision import NumericSupport, resolve_precision

AVX2 = NumericSupport("AVX2", bf16_inference=False, bf16_native=False, amx=False, avx512_bf16=False,
                      probe_error="mkldnn_reorder_conv2d_weight: bf16 path needs the cpu support avx512bw")
AVX512 = NumericSupport("AVX512", bf16_inference=True, bf16_native=False, amx=False, avx512_bf16=False)
AMX = NumericSupport("AVX512", bf16_inference=True, bf16_native=True, amx=True, avx512_bf16=True)


@pytest.fixture
def cpu(monkeypatch):
    """Pretend this CPU is `support` (`cpu(AVX2)`), with no precision forced by the environment."""
    monkeypatch.delenv(prec.PRECISION_ENV_VAR, raising=False)

    def use(support: NumericSupport) -> None:
        monkeypatch.setattr(prec, "numeric_support", lambda: support)
    return use


@pytest.mark.parametrize("support,inference,training", [(AVX2, "fp32", "fp32"), (AVX512, "bf16", "fp32"),
                                                        (AMX, "bf16", "bf16")])
def test_auto_takes_bf16_only_where_it_runs(cpu, support, inference, training):
    cpu(support)
    assert resolve_precision("auto", "inference") == inference
    assert resolve_precision("auto", "training") == training   # emulated bf16 trains ~30x slower
    assert resolve_precision("fp32", "training") == "fp32"


def test_bf16_on_a_cpu_without_it_is_refused_naming_the_cpu_and_the_option(cpu):
    cpu(AVX2)
    with pytest.raises(ConfigError) as err:
        resolve_precision("bf16", "inference")
    message = str(err.value)
    assert "\n" not in message and "AVX2" in message and "precision='fp32'" in message
    cpu(AVX512)
    with pytest.raises(ConfigError, match="emulates bf16"):
        resolve_precision("bf16", "training")
    with pytest.raises(ConfigError, match="not one of"):
        resolve_precision("fp16")


def test_the_environment_forces_the_portable_path(cpu, monkeypatch):
    cpu(AMX)
    monkeypatch.setenv(prec.PRECISION_ENV_VAR, "fp32")
    assert resolve_precision("auto", "inference") == "fp32"
    assert resolve_precision("bf16", "inference") == "bf16"   # an explicit request stays explicit
    monkeypatch.setenv(prec.PRECISION_ENV_VAR, "half")
    with pytest.raises(ConfigError, match="PML_SUMO_PRECISION='half'"):
        resolve_precision("auto")


def test_this_machine_resolves_to_a_path_that_runs():
    """Whatever the CPU, 'auto' builds an imaginer whose decision runs (the crash on AVX2 CPUs)."""
    from pml_sumo.agents.pml import LearnedImaginer
    from pml_sumo.models.forward import PRESETS, ForwardModel

    imaginer = LearnedImaginer(ForwardModel(PRESETS["cpu"]).eval())
    assert imaginer.precision in ("bf16", "fp32")
    n = PRESETS["cpu"].image_size_px
    out = imaginer.imagine_encoded(imaginer.encode_masks(np.zeros((2, n, n), np.uint8)), np.zeros(3, np.float32))
    assert out.shape == (2, 3, n, n) and np.isfinite(out).all()


def test_as_avx2_runs_a_command_as_on_a_cpu_without_avx512():
    """`tools/as_avx2` caps torch and oneDNN at AVX2: the bf16 probe is refused as on such a CPU
    (also where this CPU has AVX-512 BF16), 'auto' takes fp32 and the label says so."""
    import subprocess
    import sys

    from support.paths import REPO_ROOT

    code = ("from pml_sumo.models.precision import numeric_support, resolve_precision; s = numeric_support(); "
            "print(s.cpu_capability, s.bf16_inference, resolve_precision('auto'), s.label(), sep='|')")
    out = subprocess.run([str(REPO_ROOT / "tools" / "as_avx2"), sys.executable, "-c", code], capture_output=True,
                         text=True, check=True).stdout.strip().splitlines()[-1]
    capability, bf16, precision, label = out.split("|")
    assert capability in ("AVX2", "DEFAULT") and bf16 == "False" and precision == "fp32"
    assert label.endswith("oneDNN capped at AVX2")


@requires_bf16
def test_fp32_fallback_decides_as_the_bf16_path(shipped_forward_dir, monkeypatch):
    """The shipped model's scores on both paths within 0.02 (1 - SSIM) and the chosen candidate the
    same or its neighbour for every mask of a drive (the tolerance docs/design.md states)."""
    from pml_sumo.agents.pml import FINE_CANDIDATES, LearnedImaginer
    from pml_sumo.driving.reference import ReferencePath
    from pml_sumo.models.loading import load_forward_model
    from pml_sumo.towns.town import load_town
    from pml_sumo.utils.ssim import references, ssim_to_references
    from pml_sumo.views.ego_view import EgoView
    from pml_sumo.views.preferences import route_poses

    monkeypatch.delenv(prec.PRECISION_ENV_VAR, raising=False)
    model, _ = load_forward_model(shipped_forward_dir)
    town = load_town("village")
    view = EgoView(town, image_size_px=model.config.image_size_px)
    path = ReferencePath.from_polyline(town.variant("B", 0).centreline_xyz)
    s = np.linspace(5.0, path.length_m - 10.0, 24)
    states = route_poses([path] * len(s), s)
    states[:, 3] = 8.3
    rng = np.random.default_rng(0)
    states[:, 1] += rng.uniform(-0.5, 0.5, len(s))    # off the centre, so the candidates differ
    states[:, 2] += rng.uniform(-0.1, 0.1, len(s))
    masks = view.render(states)
    ahead = route_poses([path] * len(s), s + 3.0)
    prefs = view.render(ahead).astype(np.float32) / 255.0
    cands = np.asarray(FINE_CANDIDATES, np.float32)
    scores = {}
    for p in ("fp32", "bf16"):
        imaginer = LearnedImaginer(model, precision=p)
        futures = imaginer.imagine_encoded(imaginer.encode_masks(masks), cands)
        scores[p] = 1.0 - ssim_to_references(futures, references(prefs))
    assert np.abs(scores["fp32"] - scores["bf16"]).max() < 0.02
    chosen = {p: v.argmin(axis=1) for p, v in scores.items()}
    assert np.abs(chosen["fp32"] - chosen["bf16"]).max() <= 1


def test_models_of_few_channels_train_without_onednn_on_avx2(cpu):
    """oneDNN's fp32 convolution backward corrupts the heap on AVX2 CPUs for convolutions of fewer
    than 8 channels (a width-0.1 model aborted the process): training such a model there runs
    torch's own kernels; the shipped width trains with oneDNN everywhere."""
    from pml_sumo.models.forward import ForwardModel, ForwardModelConfig
    from pml_sumo.models.precision import onednn_trains

    thin, shipped = ForwardModel(ForwardModelConfig(image_size_px=32, width=0.1)), ForwardModel(ForwardModelConfig(width=0.5))
    cpu(AVX2)
    assert not onednn_trains(thin) and onednn_trains(shipped)
    cpu(AVX512)
    assert onednn_trains(thin)
