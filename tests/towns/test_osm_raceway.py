"""OSM roads that cars drive: a raceway-only extract imports by default; closed off, it fails
naming the dropped way type and the option that keeps it."""
from __future__ import annotations

import pytest
from support.paths import FIXTURES

from pml_sumo.errors import OsmImportError
from pml_sumo.towns.osm_import import import_osm

RACEWAY = FIXTURES / "raceway.osm"


def test_a_raceway_only_extract_imports_with_drivable_tracks(tmp_path):
    result = import_osm(RACEWAY, "ring", towns_dir=tmp_path)
    lanes = [ln for e in result.town.net.getEdges() for ln in e.getLanes() if ln.allows("passenger")]
    assert len(lanes) >= 2 and result.summary.road_km > 0.4
    assert "A" in result.town.tracks and "B" in result.town.tracks
    assert result.notes == []


def test_without_road_types_the_failure_names_the_cause_and_the_option(tmp_path):
    with pytest.raises(OsmImportError, match=r"raceway ways are closed to passenger cars.*--road-types raceway"):
        import_osm(RACEWAY, "ring", towns_dir=tmp_path, road_types=())
    with pytest.raises(OsmImportError, match="cannot be opened to cars"):
        import_osm(RACEWAY, "ring", towns_dir=tmp_path, road_types=("runway",))
