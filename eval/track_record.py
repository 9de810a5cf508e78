"""Which track geometry a results folder's rows were driven on: `OUT/tracks.json` maps
"town|track|lane" to a fingerprint of the lane variant (its edges, lanes and centreline). Episode
ids name a track by its id only, so a resume checks the fingerprints: rows of a track whose
geometry has changed since (another `--tracks` file, an edited network) are never reused; the run
is refused before anything in the folder changes."""
from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any, Callable, Iterable

from pml_sumo.errors import ResultsFileError, ResumeError

TRACKS_RECORD = "tracks.json"


def variant_fingerprint(variant: Any) -> str:
    """A hash of a lane variant's edges, lane ids and centreline (to the centimetre)."""
    body = {"edges": list(variant.edges), "lanes": list(variant.lane_ids),
            "centreline": [[round(float(v), 2) for v in p] for p in variant.centreline_xyz]}
    return hashlib.sha256(json.dumps(body, separators=(",", ":")).encode()).hexdigest()[:16]


def track_key(town: str, track: str, lane: int) -> str:
    return f"{town}|{track}|{int(lane)}"


def fingerprints(scenarios: Iterable[Any], variant_of: Callable[[Any], Any]) -> dict[str, str]:
    """{track key: fingerprint} of every track lane the scenarios drive."""
    out: dict[str, str] = {}
    for sc in scenarios:
        key = track_key(sc.town, sc.track, sc.lane)
        if key not in out:
            out[key] = variant_fingerprint(variant_of(sc))
    return out


def read_record(out_dir: Path) -> dict[str, str]:
    path = Path(out_dir) / TRACKS_RECORD
    if not path.exists():
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ResultsFileError(f"{path} is not a track record (JSON of track -> fingerprint): {exc}; "
                               "restore it or use another --out") from None
    if not isinstance(data, dict) or not all(isinstance(v, str) for v in data.values()):
        raise ResultsFileError(f"{path} is not a track record (JSON of track -> fingerprint); "
                               "restore it or use another --out")
    return data


def check_resume(out_dir: Path, now: dict[str, str], rows: Any) -> dict[str, str]:
    """Refuse (ResumeError) a track whose recorded geometry differs from `now` while `rows` (the
    folder's results) hold rows of it; the record to write (the old one updated with `now`)."""
    recorded = read_record(out_dir)
    if len(rows):
        counts: dict[str, int] = {}
        for town, track, lane in zip(rows["town"], rows["track"], rows["lane"]):
            key = track_key(str(town), str(track), int(lane))
            counts[key] = counts.get(key, 0) + 1
        for key, fp in now.items():
            if key in recorded and recorded[key] != fp and counts.get(key):
                town, track, lane = key.split("|")
                raise ResumeError(f"{out_dir}: track {track} lane {lane} of {town} is not the one its {counts[key]} "
                                  f"row(s) in results.csv were driven on (geometry {fp}, recorded "
                                  f"{recorded[key]}: another --tracks file or network?); evaluate into a new --out")
    return {**recorded, **now}


def write_record(out_dir: Path, record: dict[str, str]) -> None:
    path = Path(out_dir) / TRACKS_RECORD
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, path)
