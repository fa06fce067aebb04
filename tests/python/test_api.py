"""The module's data, exports and self-description: Scenario.radars/.sams/.targets as lists of
dicts, World.track() as a NumPy structured array, export/import_threats through the geo
library, __version__, the stub, and help() naming the errors each function raises."""
import ast
import inspect
import json
import math
import os
import re
import subprocess

import numpy as np
import pytest

import uavsim
from conftest import PAPER

EXE = os.environ.get("UAVSIM_EXE", "build/uavsim")


@pytest.fixture(scope="module")
def paper():
    return uavsim.load_scenario(PAPER)


@pytest.fixture(scope="module")
def paper_run(paper, tmp_path_factory):
    """The paper mission flown to its end, and `uavsim run`'s folder of it (with its exports)."""
    out = tmp_path_factory.mktemp("paper-run")
    subprocess.run([EXE, "run", PAPER, "--out", str(out / "run"), "--no-figures", "--quiet",
                    "--export", f"geojson={out / 'cli.geojson'}", "--export", f"kml={out / 'cli.kml'}",
                    "--export", f"qgc-plan={out / 'cli.plan'}"], check=True)
    world = uavsim.World(paper)
    world.run()
    return world, out


def test_scenario_threats_and_targets_are_lists_of_dicts_as_the_file_spells_them(paper, paper_dict):
    assert isinstance(paper.radars, list) and len(paper.radars) == 14 and len(paper.sams) == 6
    file_radars = paper_dict["threats"]["radars"]
    for got, want in zip(paper.radars, file_radars):
        assert got["id"] == want["id"]
        assert got["position_km"] == tuple(want["position_km"])
        assert got["kill_radius_km"] == want["kill_radius_km"]
        assert got["gain_km4"] == want.get("gain_km4", paper_dict["planner"]["radar_gain_km4"])
    assert set(paper.sams[0]) == {"id", "position_km", "relative_height_km", "gain", "range_km"}
    assert [t["id"] for t in paper.targets] == ["T1", "T2", "T3"]
    assert paper.targets[0]["moves"] == [{"at_s": 3000.0, "to_km": (1150.0, 1650.0)}]
    assert paper.geo_origin_deg == (-18.0, 20.0)
    # They go back into a scenario dict as they are.
    paper_dict["threats"] = {"radars": paper.radars, "sams": paper.sams}
    paper_dict["targets"] = paper.targets
    again = uavsim.Scenario.from_dict(paper_dict)
    assert again.radars == paper.radars and again.sams == paper.sams and again.targets == paper.targets


def test_world_track_is_a_structured_array_of_track_csv(paper_run):
    world, out = paper_run
    track = world.track()
    assert isinstance(track, np.ndarray)
    assert track.dtype.names == ("time_s", "x_km", "y_km", "heading_deg", "target", "plan_id")
    assert track.dtype["plan_id"] == np.int32 and track.dtype["x_km"] == np.float64
    assert len(track) == world.steps
    with open(out / "run" / "track.csv") as f:
        header, *rows = f.read().splitlines()
    assert header == "time_s,x_km,y_km,heading_deg,target,plan_id"
    cells = [r.split(",") for r in rows]
    csv = {name: np.array([float(c[i]) for c in cells]) for i, name in
           enumerate(["time_s", "x_km", "y_km", "heading_deg"])}
    # track.csv rounds (%.3f, %.6f, %.6f, %.4f): equal to within half its last digit.
    for name, digits in (("time_s", 3), ("x_km", 6), ("y_km", 6), ("heading_deg", 4)):
        np.testing.assert_allclose(track[name], csv[name], rtol=0, atol=0.5001 * 10.0**-digits, err_msg=name)
    assert list(track["target"]) == [c[4] for c in cells]
    assert list(track["plan_id"]) == [int(c[5]) for c in cells]
    assert track["target"][-1] == "" and track["target"][0] == "T1"


def test_world_track_makes_a_pandas_table(paper_run):
    pandas = pytest.importorskip("pandas")  # not a dependency of uavsim: checked where present
    world, _ = paper_run
    table = pandas.DataFrame(world.track())
    assert list(table.columns) == ["time_s", "x_km", "y_km", "heading_deg", "target", "plan_id"]
    assert len(table) == world.steps


@pytest.mark.parametrize("fmt,cli", [("geojson", "cli.geojson"), ("kml", "cli.kml"), ("qgc-plan", "cli.plan")])
def test_export_of_a_world_writes_what_uavsim_run_export_writes(paper_run, tmp_path, fmt, cli):
    world, out = paper_run
    line = uavsim.export(world, fmt, tmp_path / "world.out")
    assert line.startswith(str(tmp_path / "world.out") + ": " + fmt + " of paper-fig4")
    assert (tmp_path / "world.out").read_bytes() == (out / cli).read_bytes()
    uavsim.export(out / "run", fmt, str(tmp_path / "dir.out"))  # the run's folder, as `uavsim export`
    assert (tmp_path / "dir.out").read_bytes() == (out / cli).read_bytes()


def test_export_checks_its_arguments(paper_run, paper, tmp_path):
    world, out = paper_run
    with pytest.raises(ValueError, match=r"^format must be one of 'geojson', 'kml', 'qgc-plan', got 'shp'"):
        uavsim.export(world, "shp", tmp_path / "x")
    with pytest.raises(ValueError, match=r"^tolerance_m must be a number in \[0.01, 1000000\], got 0"):
        uavsim.export(world, "qgc-plan", tmp_path / "x", tolerance_m=0)
    with pytest.raises(ValueError, match=r"^track must be one of 'flown', 'planned'"):
        uavsim.export(world, "qgc-plan", tmp_path / "x", track="both")
    with pytest.raises(TypeError, match=r"^run_or_world must be a uavsim\.World or the folder"):
        uavsim.export(paper, "kml", tmp_path / "x")
    with pytest.raises(ValueError, match=r"^run_or_world: the World has not been stepped yet"):
        uavsim.export(uavsim.World(paper), "kml", tmp_path / "x")
    with pytest.raises(uavsim.ScenarioError, match=r"no-run/summary.json: cannot read the file: No such file or directory \(is this the --out folder of uavsim run\?\)"):
        uavsim.export(tmp_path / "no-run", "kml", tmp_path / "x")
    with pytest.raises(OSError, match=r"no-such-folder"):
        uavsim.export(world, "kml", tmp_path / "no-such-folder" / "x.kml")
    assert not (tmp_path / "x").exists()


def test_export_of_a_scenario_without_geo_says_so(paper_dict, tmp_path):
    del paper_dict["geo"]
    world = uavsim.World(uavsim.Scenario.from_dict(paper_dict))
    world.step()
    with pytest.raises(uavsim.ScenarioError, match=r"^World of paper-fig4: geo: missing: the scenario has no geo origin"):
        uavsim.export(world, "geojson", tmp_path / "x.geojson")


LAYER = {"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [25.0, -8.0]},
     "properties": {"kind": "radar", "id": "R1", "kill_radius_km": 40}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [30.0, -5.0]},
     "properties": {"kind": "sam", "id": "S1", "relative_height_km": 1.5, "range_km": 30}},
]}


def test_import_threats_gives_what_uavsim_import_threats_prints(paper, paper_dict, tmp_path):
    layer = tmp_path / "layer.geojson"
    layer.write_text(json.dumps(LAYER))
    threats = uavsim.import_threats(layer, paper)  # the paper's origin, (-18, 20)
    cli = json.loads(subprocess.run([EXE, "import-threats", str(layer), "--origin", "-18,20"],
                                    check=True, capture_output=True, text=True).stdout)
    assert threats == cli
    assert [r["id"] for r in threats["radars"]] == ["R1"] and [s["id"] for s in threats["sams"]] == ["S1"]
    assert threats == uavsim.import_threats(str(layer), (-18, np.float64(20)))
    # The dict goes into a scenario as its threats.
    paper_dict["threats"] = threats
    assert uavsim.Scenario.from_dict(paper_dict).radars[0]["id"] == "R1"


def test_import_threats_checks_its_arguments_and_the_layer(paper_dict, tmp_path):
    layer = tmp_path / "layer.geojson"
    layer.write_text(json.dumps(LAYER))
    with pytest.raises(ValueError, match=r"^origin\[0\] \(latitude\) must be a number in \[-90, 90\], got 91"):
        uavsim.import_threats(layer, (91, 0))
    with pytest.raises(TypeError, match=r"^origin must be \(latitude, longitude\)"):
        uavsim.import_threats(layer, "-18,20")
    del paper_dict["geo"]
    with pytest.raises(ValueError, match=r"scenario paper-fig4 has no geo origin"):
        uavsim.import_threats(layer, uavsim.Scenario.from_dict(paper_dict))
    with pytest.raises(TypeError, match=r"^path must be a path"):
        uavsim.import_threats(3, (0, 0))
    bad = json.loads(json.dumps(LAYER))
    bad["features"][0]["properties"]["kill_radius_km"] = -1
    layer.write_text(json.dumps(bad))
    with pytest.raises(uavsim.ScenarioError, match=r"features\[0\]\.properties\.kill_radius_km"):
        uavsim.import_threats(layer, (-18, 20))


def test_version_is_the_projects_version():
    with open("CMakeLists.txt") as f:
        version = re.search(r"project\(uavsim VERSION ([0-9.]+)", f.read()).group(1)
    assert uavsim.__version__ == version


PUBLIC_CALLS = ["load_scenario", "plan", "export", "import_threats", "Scenario.from_dict", "World",
                "World.run", "World.request_weight", "World.render"]


@pytest.mark.parametrize("name", PUBLIC_CALLS)
def test_help_names_the_errors_each_function_raises(name):
    obj = uavsim
    for part in name.split("."):
        obj = getattr(obj, part)
    doc = obj.__doc__
    assert "Raises:" in doc, name
    raised = set(re.findall(r"^\s+(\w+Error|KeyboardInterrupt):", doc.split("Raises:")[1], re.M))
    assert raised, name
    if name.startswith("World."):
        assert "RuntimeError" in raised, name  # the busy World


def test_the_stub_beside_the_module_names_what_the_module_has():
    stub_path = os.path.join(os.path.dirname(uavsim.__file__), "uavsim.pyi")
    with open(stub_path) as f:
        tree = ast.parse(f.read())
    top = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    top |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {n for n in dir(uavsim) if not n.startswith("_")} | {"__version__"}
    assert top - {"_Path"} == public
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        members = {n.name for n in cls.body if isinstance(n, (ast.FunctionDef, ast.AnnAssign)) and hasattr(n, "name")}
        members |= {n.target.id for n in cls.body if isinstance(n, ast.AnnAssign)}
        real = {n for n in dir(getattr(uavsim, cls.name)) if not n.startswith("_")}
        if cls.name == "ScenarioError":
            real = {"problems"}  # BaseException's own (args, with_traceback, ...) aside
        assert members - {"__init__"} == real, cls.name
    # Each stubbed function takes the arguments the module's takes, by name.
    for fn in (n for n in tree.body if isinstance(n, ast.FunctionDef)):
        stub_args = [a.arg for a in fn.args.args + fn.args.kwonlyargs]
        signature = getattr(uavsim, fn.name).__doc__.splitlines()[0]
        assert signature.startswith(fn.name + "("), signature
        for a in stub_args:
            assert re.search(r"\b" + a + r"\b", signature), (fn.name, a)


def test_methods_lists_the_registry_as_uavsim_methods_does(paper):
    rows = uavsim.methods()
    listed = json.loads(subprocess.run([EXE, "methods", "--json"], check=True,
                                       capture_output=True, text=True).stdout)
    assert rows == listed
    names = [r["name"] for r in rows]
    assert names[:4] == ["paper", "refined", "grid", "rrtstar"]
    assert all(r["description"] for r in rows)
    with pytest.raises(ValueError) as refused:
        uavsim.plan(paper, method="astar")
    for name in names:
        assert name in str(refused.value)
    assert "uavsim.methods()" in uavsim.plan.__doc__
