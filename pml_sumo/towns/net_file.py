"""Checks that a path names a SUMO network file before sumolib reads it: a folder, an OSM extract, a
routes file or a pre-1.0 net is refused in one line naming the path."""
from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from pathlib import Path

from pml_sumo.errors import NetworkFileError

NET_SUFFIXES = (".net.xml", ".net.xml.gz", ".xml", ".xml.gz")
OSM_SUFFIXES = (".osm", ".osm.xml", ".osm.gz", ".osm.xml.gz", ".osm.pbf")


def looks_like_path(text: str) -> bool:
    """Whether a town argument is a path (not a town name)."""
    return os.sep in text or text.endswith(NET_SUFFIXES) or text.endswith(OSM_SUFFIXES)


def check_net_path(path: Path) -> None:
    """`path` must be an existing file that is not an OpenStreetMap extract."""
    try:
        path.stat()
    except FileNotFoundError:
        pass
    except OSError as exc:   # a name over the OS limit, a loop of links, a file in the path
        raise NetworkFileError(f"cannot read network file {path}: {exc.strerror}") from None
    if path.is_dir():
        raise NetworkFileError(f"network file {path} is a folder; give a SUMO .net.xml file")
    if not path.exists():
        raise NetworkFileError(f"network file {path} does not exist (give a SUMO .net.xml file or a town name)")
    if path.name.endswith(OSM_SUFFIXES):
        raise NetworkFileError(f"{path} is an OpenStreetMap file, not a SUMO network; "
                               f"make it a town with `pml-sumo import-osm {path}`")


def _first_element(path: Path) -> tuple[str, dict[str, str]]:
    """Tag and attributes of the root element of an XML file (gzipped or not)."""
    try:
        with path.open("rb") as raw:
            gzipped = raw.read(2) == b"\x1f\x8b"
        with (gzip.open(path, "rb") if gzipped else path.open("rb")) as f:
            for _, elem in ET.iterparse(f, events=("start",)):
                return elem.tag, dict(elem.attrib)
    except (ET.ParseError, OSError, EOFError) as exc:
        raise NetworkFileError(f"cannot read SUMO network {path}: not XML ({exc})") from exc
    raise NetworkFileError(f"cannot read SUMO network {path}: the file is empty")


def check_net_file(path: Path) -> None:
    """`path` must be a SUMO network file (root `<net>`) of version 1.0 or later."""
    check_net_path(path)
    tag, attrs = _first_element(path)
    if tag != "net":
        raise NetworkFileError(f"{path} is not a SUMO network: its root element is <{tag}>, not <net> "
                               "(a routes or additional file? give the .net.xml that netconvert writes)")
    version = attrs.get("version", "")
    major = version.split(".", 1)[0]
    if not major.isdigit() or int(major) < 1:
        raise NetworkFileError(f"{path} is a SUMO network of version {version or 'unknown (no version)'!r}; "
                               "pml_sumo reads version 1.0 and later: upgrade it with `netconvert "
                               f"--sumo-net-file {path.name} -o new.net.xml`")
