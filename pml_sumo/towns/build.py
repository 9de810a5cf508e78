"""Build SUMO networks from plain-XML sources with netconvert, atomically."""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import sumo  # the eclipse-sumo wheel

from pml_sumo.errors import NetworkBuildError

# Options shared by every built-in town: right-hand traffic, priority junctions, no U-turns,
# coordinates kept as written, internal junction lanes on (turn geometry lives there).
NETCONVERT_OPTIONS = [
    "--no-turnarounds", "true",
    "--offset.disable-normalization", "true",
    "--junctions.corner-detail", "8",
    "--default.junctions.radius", "8",
    "--tls.guess", "false",
    "--write-license", "false",
    "--output.street-names", "false",
]


def find_sumo_binary(name: str) -> str:
    """Path of a SUMO binary (`netconvert`, `sumo`): PATH first, then the eclipse-sumo wheel."""
    found = shutil.which(name)
    if found:
        return found
    try:
        candidate = Path(sumo.SUMO_HOME) / "bin" / name
        if candidate.exists():
            return str(candidate)
    except ImportError:
        pass
    raise NetworkBuildError(f"SUMO binary {name!r} not found on PATH nor in the eclipse-sumo package; "
                            "install it with `pip install eclipse-sumo`")


def run_netconvert(args: list[str], output_path: Path) -> Path:
    """Run netconvert writing `output_path` atomically; raise NetworkBuildError with its message.

    netconvert runs in the output's folder and is told the output by its name, so the options it
    records in the net's header hold no absolute path of this machine where `args` hold none."""
    output_path = Path(output_path)
    output_path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=output_path.name + ".", suffix=".tmp", dir=output_path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    cmd = [find_sumo_binary("netconvert"), *args, "--output-file", tmp.name]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp.parent)
        if proc.returncode != 0 or not tmp.exists() or tmp.stat().st_size == 0:
            message = (proc.stderr or proc.stdout).strip()
            raise NetworkBuildError(f"netconvert failed for {output_path.name} (exit {proc.returncode}): {message}")
        tmp.chmod(0o644)
        tmp.replace(output_path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return output_path


def build_from_sources(source_dir: Path, name: str, output_dir: Path | None = None) -> Path:
    """Build `<name>.net.xml` from `<name>.nod.xml`, `.edg.xml` (and `.con.xml` if present)."""
    source_dir = Path(source_dir)
    nodes, edges, cons = (source_dir / f"{name}{ext}" for ext in (".nod.xml", ".edg.xml", ".con.xml"))
    for required in (nodes, edges):
        if not required.exists():
            raise NetworkBuildError(f"missing network source {required}")
    out = Path(output_dir or source_dir) / f"{name}.net.xml"
    out.parent.mkdir(parents=True, exist_ok=True)

    def relative(path: Path) -> str:     # from the folder netconvert runs in (the output's)
        return os.path.relpath(path.resolve(), out.parent.resolve())

    args = ["--node-files", relative(nodes), "--edge-files", relative(edges)]
    if cons.exists():
        args += ["--connection-files", relative(cons)]
    return run_netconvert(args + NETCONVERT_OPTIONS, out)
