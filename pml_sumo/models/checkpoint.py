"""Checkpoints: weights as safetensors plus a JSON card (config, data, metrics, command, revision).

Loading rebuilds the model from the card's config, then checks the card against the weights
(file kind and size, sha256, tensor names and shapes) and refuses any mismatch; nothing is ever
unpickled. The weights must be a regular file of the size the card records (`weights_bytes`;
cards written before it: at most `MAX_WEIGHTS_BYTES`), so that hashing always ends.
"""
from __future__ import annotations

import hashlib
import json
import os
import stat
import sys
from dataclasses import asdict
from pathlib import Path
from typing import Any, Callable

import torch
from safetensors import SafetensorError, safe_open
from safetensors.torch import load_file, save_file
from torch import nn

from pml_sumo.errors import CheckpointError, ConfigError, ResumeError
from pml_sumo.utils.provenance import code_revision, file_sha256  # noqa: F401  (re-exported)

WEIGHTS_FILE = "model.safetensors"
CARD_FILE = "card.json"
MAX_WEIGHTS_BYTES = 4 << 30   # weights of a card without `weights_bytes`: larger is refused unread
WEIGHT_KEYS = ("model_type", "config", "tensors", "weights_sha256", "weights_bytes")   # describe the weights


def check_finite_tensors(state: dict[str, torch.Tensor], weights: Path) -> None:
    """Every floating-point tensor of a checkpoint is finite (NaN or inf weights predict NaN)."""
    bad = [k for k, v in state.items() if v.is_floating_point() and not bool(torch.isfinite(v).all())]
    if bad:
        raise CheckpointError(f"{weights}: {len(bad)} tensor(s) hold NaN or inf values (first: {bad[0]}); "
                              "the checkpoint is unusable: retrain it or restore a good copy")


def save_checkpoint(model: nn.Module, out_dir: str | Path, model_type: str, config: dict[str, Any],
                    card: dict[str, Any]) -> Path:
    """Write `model.safetensors` and `card.json` into `out_dir` (atomically, file by file)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    tmp = out / (WEIGHTS_FILE + ".tmp")
    save_file(state, str(tmp), metadata={"model_type": model_type})
    os.replace(tmp, out / WEIGHTS_FILE)
    full = {
        "model_type": model_type,
        "config": config,
        "tensors": {k: list(v.shape) for k, v in state.items()},
        "weights_sha256": file_sha256(out / WEIGHTS_FILE),
        "weights_bytes": (out / WEIGHTS_FILE).stat().st_size,
        "code_revision": code_revision(),
        "command": card.pop("command", " ".join(sys.argv)),
        **card,
    }
    tmp_card = out / (CARD_FILE + ".tmp")
    tmp_card.write_text(json.dumps(full, indent=2, sort_keys=False, default=_json_default))
    os.replace(tmp_card, out / CARD_FILE)
    return out


def _json_default(value: Any) -> Any:
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def read_card(ckpt_dir: str | Path) -> dict[str, Any]:
    path = Path(ckpt_dir) / CARD_FILE
    if not path.exists():
        raise CheckpointError(f"no model card {path}; a checkpoint is a folder with {WEIGHTS_FILE} and {CARD_FILE}")
    try:
        card = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CheckpointError(f"model card {path} is not valid JSON: {exc}") from None
    if not isinstance(card, dict):
        raise CheckpointError(f"model card {path} must hold a JSON object, got {type(card).__name__}")
    for key, kind in (("model_type", str), ("config", dict), ("weights_sha256", str)):
        if key not in card:
            raise CheckpointError(f"model card {path} lacks key {key!r} (a card has model_type, config, "
                                  "tensors, weights_sha256)")
        if not isinstance(card[key], kind):
            raise CheckpointError(f"model card {path}: {key} {card[key]!r} must be a JSON {kind.__name__}")
    size = card.get("weights_bytes")
    if size is not None and (isinstance(size, bool) or not isinstance(size, int) or size < 0):
        raise CheckpointError(f"model card {path}: weights_bytes {size!r} must be a whole number of bytes >= 0")
    if "history" in card and not (isinstance(card["history"], list)
                                  and all(isinstance(h, dict) for h in card["history"])):
        raise CheckpointError(f"model card {path}: history must be a list of per-epoch objects")
    return card


def update_card(ckpt_dir: str | Path, fields: dict[str, Any]) -> None:
    """Add or replace top-level fields of a card (weights untouched; their sha256 still checks)."""
    card = read_card(ckpt_dir)
    for protected in WEIGHT_KEYS:
        if protected in fields:
            raise CheckpointError(f"card field {protected!r} describes the weights and cannot be updated")
    card.update(fields)
    path = Path(ckpt_dir) / CARD_FILE
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(card, indent=2, default=_json_default))
    os.replace(tmp, path)


def load_checkpoint(ckpt_dir: str | Path, model_type: str,
                    build: Callable[[dict[str, Any]], nn.Module]) -> tuple[nn.Module, dict[str, Any]]:
    """Rebuild a model from its card and load its weights; refuse a mismatched or corrupted checkpoint."""
    ckpt = Path(ckpt_dir)
    card = read_card(ckpt)
    if card.get("model_type") != model_type:
        raise CheckpointError(f"checkpoint {ckpt} holds a {card.get('model_type')!r} model, expected {model_type!r}")
    weights = ckpt / WEIGHTS_FILE
    digest = _checked_sha256(weights, card.get("weights_bytes"))
    if digest != card["weights_sha256"]:
        raise CheckpointError(f"{weights} is corrupted or was replaced: sha256 {digest[:12]}... does not match "
                              f"the card's {str(card['weights_sha256'])[:12]}...")
    try:
        state = load_file(str(weights))
    except (SafetensorError, OSError, ValueError) as exc:
        raise CheckpointError(f"cannot read {weights}: {exc}") from exc
    check_finite_tensors(state, weights)
    try:
        model = build(card["config"])
    except (TypeError, ValueError, KeyError) as exc:
        raise CheckpointError(f"model card {ckpt / CARD_FILE}: config does not describe a {model_type!r} model "
                              f"({type(exc).__name__}: {exc})") from None
    expected = {k: list(v.shape) for k, v in model.state_dict().items()}
    got = {k: list(v.shape) for k, v in state.items()}
    if expected != got:
        missing = sorted(set(expected) - set(got))[:3]
        extra = sorted(set(got) - set(expected))[:3]
        wrong = [k for k in expected if k in got and expected[k] != got[k]][:3]
        raise CheckpointError(f"checkpoint {ckpt} does not fit the model its card describes: missing {missing}, "
                              f"unexpected {extra}, wrong shapes {[(k, got[k], expected[k]) for k in wrong]}")
    model.load_state_dict(state)
    model.eval()
    return model, card


def _checked_sha256(weights: Path, size: int | None) -> str:
    """sha256 of the weights file once it is a regular file of the card's size (bounded read)."""
    try:
        st = weights.stat()
    except FileNotFoundError:
        raise CheckpointError(f"checkpoint {weights.parent} has no {WEIGHTS_FILE}") from None
    except OSError as exc:
        raise CheckpointError(f"cannot read {weights}: {exc.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        raise CheckpointError(f"{weights} is not a regular file (a device, pipe or directory"
                              f"{', through a symlink' if weights.is_symlink() else ''}); a checkpoint's weights are a file")
    if size is not None and st.st_size != size:
        raise CheckpointError(f"{weights} is {st.st_size} bytes, the card says {size}: it is corrupted or was replaced "
                              "(its sha256 cannot match the card's)")
    limit = MAX_WEIGHTS_BYTES if size is None else size
    if st.st_size > limit:
        raise CheckpointError(f"{weights} is {st.st_size} bytes, more than the {limit} a card without "
                              "weights_bytes allows; it is not a model of this project")
    h = hashlib.sha256()
    with open(weights, "rb") as fh:
        data = fh.read(1 << 20)
        read = 0
        while data and read <= limit:
            h.update(data)
            read += len(data)
            data = fh.read(1 << 20)
    if read > limit:
        raise CheckpointError(f"{weights} grew past {limit} bytes while it was read")
    return h.hexdigest()


def save_optimizer_state(opt: torch.optim.Optimizer, path: Path) -> None:
    """Optimizer moments as safetensors (tensors) plus JSON metadata (scalars such as step counts)."""
    tensors, steps = {}, {}
    for i, st in opt.state_dict()["state"].items():
        for k, v in st.items():
            if torch.is_tensor(v) and v.ndim > 0:
                tensors[f"{i}.{k}"] = v.contiguous()
            else:
                steps[f"{i}.{k}"] = float(v)
    save_file(tensors, str(path), metadata={"scalars": json.dumps(steps)})


def load_optimizer_state(opt: torch.optim.Optimizer, path: Path) -> None:
    """Restore what `save_optimizer_state` wrote into an optimizer over the same parameters."""
    with safe_open(str(path), framework="pt") as f:
        scalars = json.loads(f.metadata()["scalars"])
        tensors = {k: f.get_tensor(k) for k in f.keys()}
    state: dict[int, dict[str, Any]] = {}
    for k, v in tensors.items():
        i, name = k.split(".", 1)
        state.setdefault(int(i), {})[name] = v
    for k, v in scalars.items():
        i, name = k.split(".", 1)
        state.setdefault(int(i), {})[name] = torch.tensor(v)
    sd = opt.state_dict()
    sd["state"] = state
    opt.load_state_dict(sd)

OPTIMIZER_FILE = "optimizer.safetensors"


def resume_or_start(last_dir: Path, build: Callable[[], nn.Module],
                    load: Callable[[Path], tuple[nn.Module, dict[str, Any]]], config: dict[str, Any],
                    lr: float, inputs: dict[str, Any] | None = None, force: bool = False,
                    ) -> tuple[nn.Module, torch.optim.Optimizer, list[dict[str, Any]], dict[str, Any] | None]:
    """`(model, Adam, history, previous card)`: resumed from `last_dir` if it holds a checkpoint, else fresh
    (previous card None).

    A checkpoint of another model config is refused rather than overwritten. `inputs` (data
    fingerprint, training options) must equal those the checkpoint recorded, and its optimizer state
    must be there, unless `force`: a resumed run never silently continues on other data or with a
    fresh Adam. Models are put in channels-last layout (faster convolutions on CPU).
    """
    history: list[dict[str, Any]] = []
    previous = None
    if (Path(last_dir) / CARD_FILE).exists():
        model, previous = load(Path(last_dir))
        if previous["config"] != config:
            raise ConfigError(f"{last_dir} was trained with config {previous['config']}, not {config}; "
                              "use another --out to start afresh")
        history = list(previous.get("history", []))
        recorded = previous.get("inputs")
        if recorded is None and "data" in previous:   # cards from before `inputs` was recorded
            recorded = {"data_fingerprint": (previous.get("data") or {}).get("fingerprint")}
        if inputs is not None and recorded is not None and not force:
            diff = {k: (recorded.get(k), inputs.get(k)) for k in sorted(set(recorded) | set(inputs))
                    if k in inputs and recorded.get(k) != inputs.get(k)}
            if diff:
                raise ResumeError(f"{last_dir} was trained with other inputs (recorded, now): {_short(diff)}; "
                                  "pass --force-resume to continue it anyway, or choose a new --out")
        if history and not (Path(last_dir) / OPTIMIZER_FILE).exists() and not force:
            raise ResumeError(f"{last_dir} has {len(history)} epoch(s) but no {OPTIMIZER_FILE}; resuming would "
                              "restart Adam from scratch: pass --force-resume to accept that, or choose a new --out")
    else:
        model = build()
    model = model.to(memory_format=torch.channels_last)
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    if history and (Path(last_dir) / OPTIMIZER_FILE).exists():
        try:
            load_optimizer_state(opt, Path(last_dir) / OPTIMIZER_FILE)
        except Exception as exc:  # any failure to restore means the file does not fit this model
            raise CheckpointError(f"cannot restore {Path(last_dir) / OPTIMIZER_FILE}: {type(exc).__name__}: "
                                  f"{str(exc).splitlines()[0] if str(exc) else ''}") from None
    return model, opt, history, previous


# training options added after cards were first written: left out of a run's inputs at these
# values, so that runs from before them still resume
LATER_OPTION_DEFAULTS = {"lr_schedule": "constant", "distill_from": "", "distill_weight": 0.0, "init_from": "",
                         "distill_candidates": 0, "distill_near": 0.0}


def resume_inputs(fingerprint: str, cfg: Any) -> dict[str, Any]:
    """What a resumed run must share with the run it continues: the data and the training options
    (all but `epochs`, which a resume may extend, and `threads`)."""
    return {"data_fingerprint": fingerprint,
            "train": {k: v for k, v in asdict(cfg).items() if k not in ("epochs", "threads")
                      and not (k in LATER_OPTION_DEFAULTS and v == LATER_OPTION_DEFAULTS[k])}}


def resumed_inputs_log(previous: dict[str, Any] | None, inputs: dict[str, Any], epoch: int) -> list[dict[str, Any]]:
    """The card's `resumed_with` list: earlier entries plus one when a forced resume changed the inputs."""
    log = list((previous or {}).get("resumed_with", []))
    if previous is not None and previous.get("inputs", inputs) != inputs:
        log.append({"at_epoch": epoch, "previous_inputs": previous.get("inputs"),
                    "previous_data": previous.get("data")})
    return log


def _short(diff: dict[str, Any], limit: int = 400) -> str:
    text = ", ".join(f"{k}: {a!r} -> {b!r}" for k, (a, b) in diff.items())
    return text if len(text) <= limit else text[:limit] + " ..."
