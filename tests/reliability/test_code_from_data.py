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
