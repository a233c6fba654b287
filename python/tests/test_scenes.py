# Scenes from Python: the loader's validation and messages, overrides, round trips.
import pytest

import rfem


def test_load_and_overrides(scenes):
    s = rfem.load(str(scenes / "spinup.toml"))
    assert s.n == 6 and s.method == "gauss6" and s.variant == "nonlinear"
    assert s.end_time == 30.0 and s.output_dt == 0.01 and s.length == pytest.approx(8.0)
    s.set("beam.n", 12)
    s.set("model.variant", "exact")
    s.set("base.joints[1].profile.duration", 20.0)
    assert s.n == 12 and s.variant == "exact"
    t = s.with_overrides({"beam.n": 3, "time.end": 1.5})
    assert (t.n, t.end_time, s.n) == (3, 1.5, 12)


def test_to_toml_round_trips(scenes):
    s = rfem.load(str(scenes / "deployment.toml"))
    text = s.to_toml()
    assert rfem.Scene.from_toml(text).to_toml() == text


def test_errors_carry_file_line_column_key(scenes, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((scenes / "spinup.toml").read_text().replace("n = 6", "n = -6", 1))
    with pytest.raises(rfem.SceneError) as e:
        rfem.load(str(bad))
    assert e.value.file == str(bad)
    assert e.value.key == "beam.n"
    assert e.value.line > 0 and e.value.column > 0
    assert "must be an integer in [0, 1000000]" in str(e.value)
    assert str(e.value).startswith(f"{bad}:{e.value.line}:{e.value.column}: beam.n")
    assert isinstance(e.value, ValueError)


def test_set_validates_as_the_command_line(scenes):
    s = rfem.load(str(scenes / "spinup.toml"))
    with pytest.raises(rfem.SceneError) as e:
        s.set("solver.rtol", 2.0)
    assert e.value.key == "solver.rtol" and e.value.line == 0
    assert "(--set solver.rtol)" in str(e.value) and "must be a number in (0, 1)" in str(e.value)
    assert s.n == 6, "a refused edit leaves the scene unchanged"
    with pytest.raises(rfem.SceneError) as e:
        s.set("beam.segmnts[0].E", 1e11)
    assert "beam.segmnts" in str(e.value)
    with pytest.raises(rfem.SceneError):
        rfem.load(str(scenes / "no_such_scene.toml"))
