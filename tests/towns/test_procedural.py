"""Procedural networks: netgenerate families, seeded and deterministic, lanes and widths in range,
each with a tracks file that loads; the generalisation report counts feasible tracks per network."""
from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from pml_sumo.eval.generalisation import generalisation_lines

from pml_sumo.cli import main
from pml_sumo.errors import ConfigError
from pml_sumo.towns.procedural import NetworkSpec, make_networks, network_specs
from pml_sumo.towns.town import load_town


def test_specs_are_seeded_and_in_range():
    a, b = network_specs("random", 6, seed=3), network_specs("random", 6, seed=3)
    assert a == b and a != network_specs("random", 6, seed=4)
    assert all(1 <= s.lanes <= 4 and 2.75 <= s.lane_width_m <= 4.0 for s in a)
    with pytest.raises(ConfigError, match="lane_width_m=5"):
        NetworkSpec("grid", 0, 0, 2, 5.0)
    with pytest.raises(ConfigError, match="family 'hex'"):
        network_specs("hex", 1)


def test_grid_networks_are_deterministic_and_have_loadable_tracks(tmp_path, capsys):
    assert main(["make-networks", "--family", "grid", "--count", "1", "--seed", "5", "--out", str(tmp_path / "a")]) == 0
    assert "lanes of" in capsys.readouterr().out
    ((spec, net_a, _),) = make_networks("grid", 1, 5, tmp_path / "a")     # reused, not rebuilt
    ((_, net_b, _),) = make_networks("grid", 1, 5, tmp_path / "b")
    assert net_a.read_bytes() == net_b.read_bytes()
    town = load_town(net_a)
    assert town.tracks and "A" in town.tracks
    widths = {round(ln.getWidth(), 2) for e in town.net.getEdges() for ln in e.getLanes()}
    assert widths == {spec.lane_width_m}


def test_generalisation_report_scores_agents_on_the_tracks_mp_completes():
    rows = [("n1.net.xml", "A", 0, "mp", True, 0.0), ("n1.net.xml", "B", 0, "mp", False, 0.0),
            ("n1.net.xml", "A", 0, "pml", True, 0.1), ("n1.net.xml", "B", 0, "pml", False, 0.9)]
    df = pd.DataFrame(rows, columns=["town", "track", "lane", "agent", "success", "mean_deviation_m"])
    df["outcome"] = "done"
    lines = generalisation_lines(df)
    assert lines[0] == "n1: mp completes 1 of 2 track variants; pml 1/1 on those, mean deviation 0.100 m"
    assert lines[-1] == "all networks: mp completes 1 of 2 track variants; pml 1/1 of the feasible ones (0.100 m)"


def test_generalisation_report_groups_networks_by_family():
    from pml_sumo.eval.generalisation import family_lines, family_of

    assert family_of("/x/grid01_s1/grid01_s1.net.xml") == "grid" and family_of("village") == "village"
    rows = [("a/grid00_s0.net.xml", "A", 0, "mp", True, 0.0), ("b/grid01_s1.net.xml", "A", 0, "mp", True, 0.0),
            ("a/grid00_s0.net.xml", "A", 0, "pml", True, 0.1), ("b/grid01_s1.net.xml", "A", 0, "pml", False, 0.5),
            ("c/spider00_s0.net.xml", "A", 0, "mp", False, 0.0), ("c/spider00_s0.net.xml", "A", 0, "pml", True, 0.2)]
    df = pd.DataFrame(rows, columns=["town", "track", "lane", "agent", "success", "mean_deviation_m"])
    assert family_lines(df) == ["family grid: mp completes 2 of 2; pml 1/2 (0.300 m)",
                                "family spider: mp completes 0 of 1; pml 0/0 (nan m)"]


def test_ramps_networks_are_osm_extracts_with_ramps_a_lane_drop_and_a_roundabout(tmp_path):
    """The `ramps` family: an OSM extract the project writes (kept beside the net), imported with
    the OSM options; deterministic in the seed, lane widths as drawn, and it holds what the
    built-in towns lack: motorway links, a carriageway that gains and drops a lane, a roundabout."""
    import sumolib

    ((spec, net_a, _),) = make_networks("ramps", 1, 7, tmp_path / "a")
    ((_, net_b, _),) = make_networks("ramps", 1, 7, tmp_path / "b")
    assert net_a.read_bytes() == net_b.read_bytes()
    assert (net_a.parent / f"{spec.name}.osm").read_text().lstrip().startswith("<?xml")
    assert spec.ramp_radius_m > 0 and spec.roundabout_radius_m > 0
    net = sumolib.net.readNet(str(net_a))
    edges = list(net.getEdges(withInternal=False))
    assert {round(ln.getWidth(), 2) for e in edges for ln in e.getLanes()} == {spec.lane_width_m}
    assert any(e.getType() == "highway.motorway_link" for e in edges)
    motorway = {e.getLaneNumber() for e in edges if e.getType() == "highway.motorway"}
    assert {spec.lanes, spec.lanes + 1} <= motorway                  # a lane added at the merge, then dropped
    assert net.getRoundabouts(), "the extract's roundabout is a SUMO roundabout"
    town = load_town(net_a)
    assert {"A", "B"} <= set(town.tracks)


def test_the_generalisation_suite_passes_agent_options_and_episode_options_on(monkeypatch, tmp_path):
    """`--agent-option`, `--agent-module`, `--start` ... reach the suite's matrix (they were dropped)."""
    import pml_sumo.eval.generalisation as gen

    seen = {}

    def fake_run_matrix(matrix, out, **kwargs):
        seen["matrix"] = matrix
        Path(out).mkdir(parents=True, exist_ok=True)
        rows = [(matrix.towns[0], "A", 0, a, True, 0.0) for a in matrix.agents]
        df = pd.DataFrame(rows, columns=["town", "track", "lane", "agent", "success", "mean_deviation_m"])
        df["outcome"] = "done"
        return df

    monkeypatch.setattr(gen, "suite_networks", lambda **_: [tmp_path / "grid00_s0.net.xml"])
    monkeypatch.setattr(gen, "run_matrix", fake_run_matrix)
    assert main(["evaluate", "--suite", "generalisation", "--agent", "mp", "--agent", "bc", "--track", "A",
                 "--agent-option", "bc:model_dir=somewhere", "--start", "ideal", "--out", str(tmp_path / "o")]) == 0
    m = seen["matrix"]
    assert m.agent_options == (("bc", (("model_dir", "somewhere"),)),)
    assert m.start == "ideal" and m.tracks == ("A",)


def test_a_suite_is_a_matrix_and_its_run_returns_rows_and_a_report(monkeypatch, tmp_path):
    """`suite_matrix` builds the suite's matrix (its networks, tracks and agents; `mp` required),
    `run_suite` runs it and returns the rows, the report lines and the report file."""
    import pml_sumo.eval.generalisation as gen

    from pml_sumo.errors import ConfigError

    nets = [tmp_path / "grid00_s0.net.xml", tmp_path / "ramps00_s0.net.xml"]
    monkeypatch.setattr(gen, "suite_networks", lambda **_: nets)
    m = gen.suite_matrix("test", tracks=["A"], seeds=[4])
    assert m.towns == tuple(str(p) for p in nets) and m.agents == gen.TEST_AGENTS and m.seeds == (4,)
    with pytest.raises(ConfigError, match="needs agent 'mp'"):
        gen.suite_matrix("validation", agents=["pml"])

    def fake_run_matrix(matrix, out, **kwargs):
        Path(out).mkdir(parents=True, exist_ok=True)
        rows = [(t, "A", 0, a, a == "mp", 0.1) for t in matrix.towns for a in matrix.agents]
        return pd.DataFrame(rows, columns=["town", "track", "lane", "agent", "success", "mean_deviation_m"]).assign(outcome="done")

    monkeypatch.setattr(gen, "run_matrix", fake_run_matrix)
    df, lines, report = gen.run_suite(m, "test", tmp_path / "out", workers=1)
    assert len(df) == 2 * len(gen.TEST_AGENTS)
    assert report == tmp_path / "out" / "test.md" and report.read_text().startswith("# Test networks: blind test suite")
    assert any("mp completes 2 of 2" in line for line in lines)


def test_generalisation_report_counts_each_track_kind_on_the_tracks_mp_completes():
    from pml_sumo.eval.generalisation import kind_lines

    rows = [("a.net.xml", "A", 0, "straight", "mp", True, 0.0), ("a.net.xml", "JB", 0, "junction", "mp", True, 0.0),
            ("a.net.xml", "JB", 1, "junction", "mp", False, 0.0), ("a.net.xml", "A", 0, "straight", "pml", True, 0.1),
            ("a.net.xml", "JB", 0, "junction", "pml", False, 0.7), ("a.net.xml", "JB", 1, "junction", "pml", True, 0.3)]
    df = pd.DataFrame(rows, columns=["town", "track", "lane", "track_kind", "agent", "success", "mean_deviation_m"])
    # the junction variant mp fails is not counted, though pml completes it
    assert kind_lines(df) == ["kind junction: mp completes 1 of 2; pml 0/1 (0.700 m)",
                              "kind straight: mp completes 1 of 1; pml 1/1 (0.100 m)"]
    assert kind_lines(df.drop(columns="track_kind")) == []
