# The CSV says how it was made: '# ' lines before the header with the version, the scene's path
# and SHA-256, the overrides and the effective settings (README "Outputs"); readers skip them
# (pandas: comment='#').
import csv
import hashlib
import io
import subprocess

import numpy as np
import pytest


def spinup_csv(scenes, rfem_binary, tmp_path):
    out = tmp_path / "traces.csv"
    subprocess.run([rfem_binary, "run", str(scenes / "spinup.toml"), "-q", "--set", "beam.n=12", "-o", str(out)],
                   check=True)
    return out


def test_comment_lines_name_version_scene_hash_and_overrides(scenes, rfem_binary, tmp_path):
    out = spinup_csv(scenes, rfem_binary, tmp_path)
    lines = out.read_text().splitlines()
    comments = []
    for line in lines:
        if not line.startswith("#"):
            break
        comments.append(line)
    assert comments[0].startswith("# rfem 0.")
    assert comments[1] == "# scene: " + str(scenes / "spinup.toml")
    digest = hashlib.sha256((scenes / "spinup.toml").read_bytes()).hexdigest()
    assert comments[2] == "# scene sha256: " + digest
    assert comments[3] == "# overrides: beam.n = 12"
    assert "# setting: beam.n = 12" in comments
    assert lines[len(comments)] == "t,U2,U3,theta,U,kinetic,elastic"


def test_loads_skipping_the_comments(scenes, rfem_binary, tmp_path):
    out = spinup_csv(scenes, rfem_binary, tmp_path)
    # as pandas' comment='#' does: lines starting with '#' are not data
    rows = list(csv.reader(io.StringIO("".join(l for l in open(out) if not l.startswith("#")))))
    assert rows[0] == ["t", "U2", "U3", "theta", "U", "kinetic", "elastic"]
    data = np.array(rows[1:], dtype=float)
    assert data.shape == (3001, 7)
    assert data[-1, 0] == pytest.approx(30.0)
    assert np.abs(data[:, 1]).max() > 0.3  # the spin-up's in-plane tip deflection, ~0.35 m


def test_loads_in_pandas_with_comment(scenes, rfem_binary, tmp_path):
    pandas = pytest.importorskip("pandas")
    out = spinup_csv(scenes, rfem_binary, tmp_path)
    df = pandas.read_csv(out, comment="#")
    assert list(df.columns) == ["t", "U2", "U3", "theta", "U", "kinetic", "elastic"]
    assert len(df) == 3001 and df["t"].iloc[-1] == pytest.approx(30.0)
