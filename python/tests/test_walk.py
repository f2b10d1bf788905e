"""plan_gait against `biped gait`'s gait.csv (the same columns, the same numbers), gaits from dicts,
the runtime's messages for bad gaits, and the GIL released while planning."""
import json
import subprocess

import numpy as np
import pytest
import yaml

import bipedgen
from gil_probe import longest_pause


@pytest.fixture(scope="module")
def walk():
    return bipedgen.plan_gait()


def test_the_columns_and_numbers_are_those_of_gait_csv(walk, biped_exe, tmp_path):
    subprocess.run([biped_exe, "gait", "--out", str(tmp_path)], check=True, capture_output=True)
    lines = (tmp_path / "gait.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert list(walk)[: len(header)] == header
    assert list(walk)[len(header):] == ["support_back", "support_front"]
    rows = [line.split(",") for line in lines[1:]]
    assert len(rows) == len(walk["time"])
    for j, name in enumerate(header):
        if name == "phase":
            assert list(walk[name]) == [r[j] for r in rows]
        else:  # 17 significant digits in the CSV: the same doubles
            np.testing.assert_array_equal(walk[name], np.array([float(r[j]) for r in rows]), err_msg=name)
    summary = json.loads((tmp_path / "summary.json").read_text())
    python_summary = bipedgen.gait_summary()
    for key in ("zmp_margin_min", "steps", "samples", "torso_periodicity_residual"):
        assert python_summary[key] == summary[key]


def test_the_zmp_stays_inside_the_support_polygon(walk):
    margin = np.minimum(walk["x_zmp"] - walk["support_back"], walk["support_front"] - walk["x_zmp"])
    assert margin.min() == pytest.approx(bipedgen.gait_summary()["zmp_margin_min"], abs=1e-12)
    assert margin.min() > 0


def test_a_gait_dict_plans_the_same_walk_as_its_file(gait_file, walk):
    as_dict = yaml.safe_load(gait_file.read_text())
    again = bipedgen.plan_gait(None, as_dict)
    np.testing.assert_array_equal(again["x_zmp"], walk["x_zmp"])
    shorter = bipedgen.plan_gait(None, dict(as_dict, steps=2))
    assert shorter["step"].max() == 1 and len(shorter["time"]) < len(walk["time"])


def test_a_bad_gait_raises_the_runtime_message(gait_file):
    as_dict = yaml.safe_load(gait_file.read_text())
    with pytest.raises(ValueError, match="gait dict.*'step_period'"):
        bipedgen.plan_gait(None, dict(as_dict, step_period=-1.0))
    with pytest.raises(ValueError, match="'m3'"):
        bipedgen.plan_gait(dict(bipedgen.load_parameters().values, m3=-1.0))


def test_planning_releases_the_gil(gait_file):
    # a walk of 60 steps: about 0.25 s in plan_walk (plan_gait's and gait_summary's planner, without the
    # GIL); gait_summary's result is small, so the call is that much
    gait = dict(yaml.safe_load(gait_file.read_text()), steps=60)
    duration, pause = longest_pause(lambda: bipedgen.gait_summary(None, gait))
    assert duration > 0.1
    assert pause < 0.2 * duration  # with the GIL held: the whole call
