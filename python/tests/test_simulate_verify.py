"""simulate (MuJoCo) and verify (the generator's paper check) against their command lines; simulate
releases the GIL."""
import json
import subprocess

import pytest

import bipedgen
from gil_probe import longest_pause


@pytest.mark.skipif(not bipedgen.has_mujoco, reason="built without MuJoCo")
def test_simulate_returns_the_summary_of_biped_simulate(biped_exe, tmp_path):
    summary = bipedgen.simulate(steps=2, controller="generated", out=str(tmp_path / "py"))
    subprocess.run([biped_exe, "simulate", "--steps", "2", "--controller", "generated", "--out", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    cli = json.loads((tmp_path / "cli" / "simulation_summary.json").read_text())
    assert summary == cli
    assert json.loads((tmp_path / "py" / "simulation_summary.json").read_text()) == cli
    assert summary["planned_torso"]["steps_completed"] == 2 and not summary["planned_torso"]["fell"]


@pytest.mark.skipif(not bipedgen.has_mujoco, reason="built without MuJoCo")
def test_simulate_writes_the_animation(tmp_path):
    from PIL import Image

    bipedgen.simulate(steps=1, video=str(tmp_path / "walk.gif"))
    with Image.open(tmp_path / "walk.gif") as gif:
        assert gif.n_frames in (28, 29)  # 1.4 s at 20 frames per second
    with pytest.raises(ValueError, match="directory does not exist"):
        bipedgen.simulate(steps=1, video=str(tmp_path / "absent" / "walk.gif"))


@pytest.mark.skipif(not bipedgen.has_mujoco, reason="built without MuJoCo")
def test_simulate_rejects_bad_options():
    with pytest.raises(ValueError, match="push: the time must be within the walk"):
        bipedgen.simulate(steps=1, push=[100.0, 10.0])
    with pytest.raises(ValueError, match="controller"):
        bipedgen.simulate(steps=1, controller="pid")


@pytest.mark.skipif(not bipedgen.has_mujoco, reason="built without MuJoCo")
def test_simulate_releases_the_gil():
    duration, pause = longest_pause(lambda: bipedgen.simulate(steps=2))  # two replays of 2.8 s in MuJoCo
    assert duration > 0.1
    assert pause < 0.2 * duration  # with the GIL held: the whole call


@pytest.mark.skipif(not hasattr(bipedgen, "verify"), reason="built without the generator")
def test_verify_is_the_table_of_bipedgen_verify(generator_exe):
    table = bipedgen.verify()
    cli = json.loads(subprocess.run([generator_exe, "verify", "--json"], check=True, capture_output=True, text=True).stdout)
    assert table == cli["checks"]
    verdicts = {row["id"]: row["verdict"] for row in table}
    assert verdicts["A2"] == "mismatch" and verdicts["A1"] == "match"
    assert all(row["numeric_agrees"] for row in table)
