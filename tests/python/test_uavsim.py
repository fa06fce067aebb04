"""The uavsim Python module against the command line: the same plans, summaries and pixels.

Run from the source root with PYTHONPATH=build/python and UAVSIM_EXE=build/uavsim (ctest sets
both: tests/python/CMakeLists.txt).
"""
import json
import os
import re
import subprocess
import threading

import numpy as np
import pytest

import uavsim
from conftest import PAPER, masked

EXE = os.environ.get("UAVSIM_EXE", "build/uavsim")

def test_load_scenario_reads_the_paper_scenario():
    sc = uavsim.load_scenario(PAPER)
    assert sc.name == "paper-fig4"
    assert (len(sc.radars), len(sc.sams)) == (14, 6)
    assert [t["id"] for t in sc.targets] == ["T1", "T2", "T3"]
    assert sc.start_km == (0.0, 3500.0)


def test_a_bad_scenario_raises_scenario_error_with_every_problem():
    with open(PAPER) as f:
        d = json.load(f)
    d["planner"]["k"] = 2
    d["uav"]["speed_km_s"] = "fast"
    with pytest.raises(uavsim.ScenarioError) as e:
        uavsim.Scenario.from_dict(d)
    problems = e.value.problems
    assert any("planner.k: 2 is out of range" in p for p in problems), problems
    assert any("uav.speed_km_s" in p for p in problems), problems
    assert isinstance(e.value, ValueError)
    with pytest.raises(uavsim.ScenarioError):
        uavsim.load_scenario("scenarios/no-such-file.json")


@pytest.mark.parametrize("method,k,target", [("paper", 0.5, 1), ("refined", 0.9, 2), ("paper", 0.0, "T3")])
def test_plan_equals_the_command_lines_plan(method, k, target):
    sc = uavsim.load_scenario(PAPER)
    p = uavsim.plan(sc, target=target, method=method, k=k)
    number = target if isinstance(target, int) else int(target[1:])
    cli = json.loads(subprocess.run([EXE, "plan", PAPER, "--json", "--method", method, "--k", str(k),
                                     "--target", str(number)], capture_output=True, check=True, text=True).stdout)
    assert p["status"] == cli["status"] == "found"
    for key in ("cost", "cost_fine", "length_km", "min_radar_margin_km", "k", "method"):
        assert p[key] == cli[key], key
    assert isinstance(p["path"], np.ndarray) and p["path"].shape[1] == 2
    np.testing.assert_array_equal(p["path"], np.array(cli["path"]))
    np.testing.assert_allclose(p["path"][0], sc.start_km)
    np.testing.assert_allclose(p["path"][-1], {t["id"]: t["position_km"] for t in sc.targets}[p["target"]])


def test_plan_rejects_a_bad_target_method_or_k():
    sc = uavsim.load_scenario(PAPER)
    with pytest.raises(ValueError, match="target must be a target number in 1 .. 3"):
        uavsim.plan(sc, target=4)
    with pytest.raises(ValueError, match="which no target of scenario paper-fig4 has"):
        uavsim.plan(sc, target="T9")
    with pytest.raises(ValueError, match="method"):
        uavsim.plan(sc, method="astar")
    with pytest.raises(ValueError, match="k"):
        uavsim.plan(sc, k=1.5)


def test_a_world_stepped_from_python_gives_the_summary_of_uavsim_run(tmp_path):
    world = uavsim.World(uavsim.load_scenario(PAPER))
    assert world.outcome == "running" and world.time == 0.0
    times = []
    while not world.done:
        world.step()
        times.append(world.time)
    assert times[:2] == [4.0, 8.0]
    assert world.outcome == "all_targets_hit"
    assert all(t["hit"] for t in world.targets)
    subprocess.run([EXE, "run", PAPER, "--out", str(tmp_path), "--no-figures", "--quiet"], check=True)
    with open(tmp_path / "summary.json") as f:
        cli = json.load(f)
    # The run folder's record adds the fingerprint of the scenario.json it wrote beside it.
    assert len(cli.pop("scenario_fingerprint")) == 16
    assert masked(world.summary()) == masked(cli)
    assert len(world.replans) == len(cli["replans"]) == 6


def test_run_and_request_weight():
    world = uavsim.World(uavsim.load_scenario(PAPER))
    for _ in range(10):
        world.step()
    world.request_weight(0.9)
    world.step()
    assert world.replans[-1]["reason"] == "weight_changed"
    assert world.replans[-1]["k"] == 0.9
    assert world.run() == "all_targets_hit"
    uav = world.uav
    assert len(uav["position_km"]) == 2 and "heading_deg" in uav


def test_render_is_pixel_identical_to_uavsim_render(tmp_path):
    from PIL import Image  # python3-pil, which python3-matplotlib brings
    world = uavsim.World(uavsim.load_scenario(PAPER))
    while world.time < 6000:
        world.step()
    frame = world.render(640, 480, hud=True, hide=["labels"])
    assert frame.shape == (480, 640, 3) and frame.dtype == np.uint8
    png = tmp_path / "t6000.png"
    subprocess.run([EXE, "render", PAPER, "--at", "6000", "--size", "640x480", "--hide", "labels",
                    "--out", str(png)], check=True, capture_output=True)
    expected = np.asarray(Image.open(png).convert("RGB"))
    assert np.array_equal(frame, expected)
    # The HUD and the layers do change the picture.
    assert not np.array_equal(world.render(640, 480, hud=False, hide=["labels"]), frame)
    with pytest.raises(ValueError, match="hide"):
        world.render(64, 64, hide=["clouds"])


def test_long_calls_release_the_gil():
    world = uavsim.World(uavsim.load_scenario(PAPER))
    counted = 0
    t = threading.Thread(target=world.run)
    t.start()
    while t.is_alive():  # runs only while world.run() has let go of the GIL
        counted += 1
    t.join()
    assert world.outcome == "all_targets_hit"
    assert counted > 1000


def test_help_says_what_plan_returns():
    doc = uavsim.plan.__doc__
    for word in ("cost_fine", "N x 2", "method", "GIL"):
        assert word in doc
    assert "pixel-identical" in uavsim.World.render.__doc__


def test_the_example_of_docs_python_md_runs(tmp_path, monkeypatch):
    with open("docs/python.md") as f:
        text = f.read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "docs/python.md has no python example"
    example = blocks[0]
    monkeypatch.setenv("MPLBACKEND", "Agg")
    out = tmp_path / "k-tradeoff.png"
    source = example.replace('"k-tradeoff.png"', repr(str(out)))
    exec(compile(source, "docs/python.md", "exec"), {"__name__": "__main__"})
    assert out.exists() and out.stat().st_size > 10000


def test_the_geojson_export_draws_over_lon_lat_axes(tmp_path):
    geojson = tmp_path / "paper.geojson"
    subprocess.run([EXE, "run", PAPER, "--no-figures", "--quiet", "--out", str(tmp_path / "run"),
                    "--export", f"geojson={geojson}"], check=True)
    png = tmp_path / "geo.png"
    r = subprocess.run(["/usr/bin/python3", "scripts/geojson_plot.py", str(geojson), str(png)],
                       capture_output=True, text=True, check=True)
    assert "56 features" in r.stdout
    from PIL import Image
    assert Image.open(png).size[0] >= 800
