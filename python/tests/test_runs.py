# Runs from Python: the same traces as the command line, partial results of failed runs,
# many runs on threads, cancelling.
import os
import sys
import subprocess
import threading
import time

import numpy as np
import pytest

import rfem


def read_csv(path):
    # the '#' provenance lines, then the header: numpy's skiprows counts comment lines too
    lines = [l for l in open(path) if not l.startswith("#")]
    return np.loadtxt(lines[1:], delimiter=",")


def test_spinup_peak(scenes):
    r = rfem.run(rfem.load(str(scenes / "spinup.toml")))
    assert r.ok and r.status == "ok" and r.method == "gauss6"
    assert abs(r.U2).max() == pytest.approx(0.34861, abs=5e-6)
    assert len(r) == 3001 and r.t[-1] == pytest.approx(30.0)
    assert r.stats.steps > 0 and r.stats.cpu_seconds > 0


@pytest.mark.parametrize("name", ["spinup.toml", "deployment.toml", "uniform_spinup.toml"])
def test_traces_equal_the_command_line_csv(scenes, rfem_binary, tmp_path, name):
    csv = tmp_path / "cli.csv"
    subprocess.run([rfem_binary, "run", str(scenes / name), "-q", "--set", "time.end=3", "-o", str(csv)], check=True)
    cli = read_csv(csv)
    r = rfem.run(rfem.load(str(scenes / name), {"time.end": 3}))
    ours = np.column_stack([r.t, r.U2, r.U3, r.theta, r.U, r.kinetic, r.elastic])
    assert ours.shape == cli.shape
    # the CSV prints 10 significant digits: the same run to that precision, or to_csv's bytes
    assert np.allclose(ours, cli, rtol=1e-9, atol=1e-15)
    out = tmp_path / "py.csv"
    r.to_csv(str(out))
    assert out.read_bytes() == csv.read_bytes(), "to_csv writes exactly the command line's CSV"


def test_keep_states_gives_coordinates_consistent_with_the_tip(scenes):
    scene = rfem.load(str(scenes / "spinup.toml"), {"time.end": 1, "beam.n": 3})
    r = rfem.run(scene, keep_states=True)
    model = rfem.Model(scene)
    assert r.q.shape == (len(r), model.dofs) and r.qdot.shape == r.q.shape
    for k in (0, 50, len(r) - 1):
        assert model.tip_outputs(r.q[k]) == (r.U2[k], r.U3[k], r.theta[k], r.U[k])
    with pytest.raises(ValueError):
        rfem.run(scene).q


def test_a_diverged_run_returns_its_partial_traces(scenes):
    scene = rfem.load(str(scenes / "spinup.toml"), {"model.variant": "linear", "beam.n": 3})
    r = rfem.run(scene)
    assert r.status == "diverged" and not r.ok
    assert "physical instability" in r.message
    assert 0 < len(r) < 3001 and np.all(np.isfinite(r.U2))
    with pytest.raises(rfem.RunError) as e:
        rfem.run(scene, check=True)
    assert e.value.result.status == "diverged"


def test_run_many_equals_sequential_runs_and_is_faster(scenes):
    base = rfem.load(str(scenes / "spinup.toml"), {"time.end": 6})
    scenes8 = [base.with_overrides({"base.joints[1].profile.rate": 2.0 + k}) for k in range(8)]
    t0 = time.perf_counter()
    sequential = [rfem.run(s) for s in scenes8]
    t1 = time.perf_counter()
    parallel = rfem.run_many(scenes8, jobs=2)
    t2 = time.perf_counter()
    for a, b in zip(sequential, parallel):
        assert np.array_equal(a.U2, b.U2) and np.array_equal(a.theta, b.theta)
    if os.cpu_count() and os.cpu_count() >= 2:
        assert t2 - t1 < t1 - t0, f"2 threads {t2 - t1:.3f} s, one after another {t1 - t0:.3f} s"


def test_cancel_from_another_thread_stops_within_a_tenth_of_a_second(scenes):
    scene = rfem.load(str(scenes / "spinup.toml"), {"solver.method": "newmark", "solver.dt": 1e-4, "time.end": 30})
    token = rfem.CancelToken()
    asked = []
    timer = threading.Timer(0.3, lambda: (asked.append(time.perf_counter()), token.cancel()))
    timer.start()
    r = rfem.run(scene, cancel=token)
    stopped = time.perf_counter()
    timer.join()
    assert r.status == "cancelled"
    assert 0 < len(r) < 3001, "the samples so far are kept"
    assert stopped - asked[0] < 0.1


def test_to_pandas_when_installed(scenes):
    pandas = pytest.importorskip("pandas")
    r = rfem.run(rfem.load(str(scenes / "spinup.toml"), {"time.end": 0.5}))
    df = r.to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == ["t", "U2", "U3", "theta", "U", "kinetic", "elastic"]


def test_estimate_matches_the_run_and_refuses_what_cannot_fit(scenes, tmp_path):
    scene = rfem.load(str(scenes / "spinup.toml"), {"time.end": 3})
    e = rfem.estimate(scene)
    r = rfem.run(scene)
    out = tmp_path / "t.csv"
    r.to_csv(str(out))
    assert e["rows"] == len(r)
    assert abs(e["csv_bytes"] - out.stat().st_size) < 0.02 * out.stat().st_size
    assert e["steps"] == r.stats.steps and e["step_size"] == pytest.approx(0.05)
    huge = rfem.load(str(scenes / "spinup.toml"), {"beam.n": 1000000})
    assert rfem.estimate(huge, keep_states=True)["refusals"], "288 GB of kept states"
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match="memory"):
        rfem.run(huge, keep_states=True)
    assert time.perf_counter() - t0 < 1.0, "refused before it starts"


def test_ctrl_c_cancels_the_run_and_keeps_its_samples(scenes):
    script = f"""
import os, signal, threading, rfem
scene = rfem.load({str(scenes / 'spinup.toml')!r}, {{"solver.method": "newmark", "solver.dt": 1e-4}})
threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    rfem.run(scene)
    print("not interrupted")
except KeyboardInterrupt as e:
    print("interrupted", e.result.status, len(e.result))
"""
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60,
                         env=dict(os.environ))
    words = out.stdout.split()
    assert words[:2] == ["interrupted", "cancelled"], out.stdout + out.stderr
    assert 0 < int(words[2]) < 3001
