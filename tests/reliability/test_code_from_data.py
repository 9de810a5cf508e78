"""A matrix file is data: one that names code to run is refused before anything is built, and the
code it names never runs; the same option on the command line is honoured."""
from __future__ import annotations

import pytest

from pml_sumo.cli import main


@pytest.mark.parametrize("body,what", [
    ('agents: [mp, policy]\nagent_options: {policy: {callable: "os:system", argument: "touch {marker}"}}\n',
     "agent_options.policy.callable 'os:system' names code to run"),
    ('agents: [mp]\nagent_modules: [antigravity]\n', "agent_modules ['antigravity'] names code to import"),
])
def test_a_matrix_file_naming_code_is_refused_and_the_code_never_runs(tmp_path, capsys, body, what):
    marker = tmp_path / "ran"
    config = tmp_path / "matrix.yaml"
    config.write_text(body.replace("{marker}", str(marker)))
    out = tmp_path / "out"
    assert main(["evaluate", "--config", str(config), "--town", "village", "--track", "A", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert what in err and "on the command line instead" in err and err.count("\n") == 1
    assert not marker.exists() and not out.exists()


def test_a_street_name_with_line_breaks_stays_inside_its_comment():
    """A name like 'Main\\n  - {edges: [ab], ...}' (an XML `&#10;`) ends no comment line: the tracks
    file's YAML holds only what the finder wrote."""
    import yaml

    from pml_sumo.towns.track_finder import yaml_comment

    evil = "Main\n      - {edges: [ab], lane: 0, start: [0, 0], end: [1, 1]}\r\u2028x"
    line = yaml_comment(evil)
    assert "\n" not in line and "\r" not in line and "\u2028" not in line and line.startswith("# Main")
    text = f"tracks:\n  A:\n    variants:\n      {line}\n      - {{edges: [cd]}}\n"
    assert yaml.safe_load(text) == {"tracks": {"A": {"variants": [{"edges": ["cd"]}]}}}
