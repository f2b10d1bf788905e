"""examples/plot_walk.py, headless: it writes a PNG of the walk and reports the ZMP margin of the plan."""
import pathlib
import subprocess
import sys

from PIL import Image

import bipedgen

SCRIPT = pathlib.Path(__file__).parents[1] / "plot_walk.py"


def test_the_script_writes_the_figure_and_the_plans_margin(tmp_path):
    out = tmp_path / "walk.png"
    run = subprocess.run([sys.executable, str(SCRIPT), "--out", str(out)], capture_output=True, text=True, check=True)
    with Image.open(out) as image:
        assert image.format == "PNG" and image.size == (990, 715)
    margin_mm = 1000 * bipedgen.gait_summary()["zmp_margin_min"]
    assert f"smallest ZMP margin {margin_mm:.1f} mm" in run.stdout


def test_a_bad_parameter_file_is_exit_2_with_the_runtime_message(tmp_path):
    run = subprocess.run([sys.executable, str(SCRIPT), "--out", str(tmp_path / "x.png"), "--params", str(tmp_path / "none.yaml")],
                         capture_output=True, text=True)
    assert run.returncode == 2 and "none.yaml: cannot open the parameter file" in run.stderr
    assert not (tmp_path / "x.png").exists()
