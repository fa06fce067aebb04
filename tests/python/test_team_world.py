"""uavsim.World on a team's scenario (docs/python.md, "A team"): flown by the team's world to the
summary, tracks and allocations `uavsim run` writes and the frames `uavsim render` draws; each
UAV's data agrees with the scenario and the summary; the members of the other kind of World say
what to read instead."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import uavsim
from conftest import PAPER, masked

EXE = os.environ.get("UAVSIM_EXE", "build/uavsim")
THREE = "scenarios/team-paper-three-uavs.json"
LOSS = "scenarios/team-popup-loss.json"


@pytest.fixture(scope="module", params=[THREE, LOSS])
def team_run(request, tmp_path_factory):
    """A team's scenario flown by World.run() and by `uavsim run` (its --out folder)."""
    out = tmp_path_factory.mktemp("team-run")
    subprocess.run([EXE, "run", request.param, "--out", str(out), "--no-figures", "--quiet"], check=True)
    scenario = uavsim.load_scenario(request.param)
    world = uavsim.World(scenario)
    outcome = world.run()
    with open(out / "summary.json") as f:
        cli = json.load(f)
    return scenario, world, outcome, cli, out


@pytest.fixture(scope="module")
def three():
    return uavsim.load_scenario(THREE)


def test_a_team_world_runs_to_the_summary_of_uavsim_run(team_run):
    scenario, world, outcome, cli, _ = team_run
    assert scenario.is_team and world.is_team
    assert outcome == world.outcome == cli["outcome"] == "all_targets_hit"
    assert world.done
    summary = world.summary()
    for key in ("makespan_s", "total_cost", "targets_hit", "uavs_lost", "min_separation_km", "allocations"):
        assert summary["team"][key] == cli["team"][key], key
    assert summary["final_state_hash"] == cli["final_state_hash"]
    assert summary["steps"] == cli["steps"] == world.steps
    assert summary["team"]["targets_hit"] == 6 and summary["team"]["uavs"] == 3
    # And everything else, the wall-clock timings and the run folder's fingerprint aside.
    assert len(cli.pop("scenario_fingerprint")) == 16
    assert masked(summary) == masked(cli)


def test_stepping_a_team_world_to_its_end_is_running_it(three):
    world = uavsim.World(three)
    assert world.outcome == "running" and world.time == 0.0 and world.steps == 0
    times = []
    while not world.done:
        world.step()
        times.append(world.time)
    assert times[:2] == [4.0, 8.0]
    steps = world.steps
    world.step()  # nothing once done
    assert world.steps == steps
    reference = uavsim.World(three)
    assert reference.run() == world.outcome == "all_targets_hit"
    assert masked(world.summary()) == masked(reference.summary())


def read_track_csv(path):
    with open(path) as f:
        header, *rows = f.read().splitlines()
    assert header == "time_s,x_km,y_km,heading_deg,target,plan_id"
    return [r.split(",") for r in rows]


def test_each_uav_flies_from_its_start_and_its_track_is_its_track_csv(team_run):
    scenario, world, _, cli, out = team_run
    uavs = world.uavs
    assert [u["id"] for u in uavs] == [u["id"] for u in scenario.uavs] == [u["id"] for u in cli["uavs"]]
    dt = world.summary()["dt_s"]
    for uav, spec, section in zip(uavs, scenario.uavs, cli["uavs"]):
        track = world.track(uav["id"])
        assert track.dtype.names == ("time_s", "x_km", "y_km", "heading_deg", "target", "plan_id")
        # The first sample is one step from the start, at most a step's flight away from it.
        assert track["time_s"][0] == dt
        first = math.dist((track["x_km"][0], track["y_km"][0]), spec["start_km"])
        assert first <= spec["speed_km_s"] * dt + 1e-9, (uav["id"], first)
        assert np.all(np.diff(track["time_s"]) > 0)
        # Where it is now is where its track ends, and how far it flew is its summary's.
        assert uav["position_km"] == (track["x_km"][-1], track["y_km"][-1])
        assert uav["distance_flown_km"] == section["track"]["length_km"]
        assert uav["status"] == section["status"] and uav["status_reason"] == section["status_reason"]
        assert uav["route"] == []  # every target hit: nothing left for anyone
        cells = read_track_csv(out / f"track-{uav['id']}.csv")
        assert len(cells) == len(track)
        for i, (name, digits) in enumerate((("time_s", 3), ("x_km", 6), ("y_km", 6), ("heading_deg", 4))):
            np.testing.assert_allclose(track[name], [float(c[i]) for c in cells], rtol=0,
                                       atol=0.5001 * 10.0**-digits, err_msg=(uav["id"], name))
        assert list(track["target"]) == [c[4] for c in cells]
        assert list(track["plan_id"]) == [int(c[5]) for c in cells]


def test_the_destroyed_uav_stops_where_the_pop_up_caught_it_and_the_others_take_its_targets():
    world = uavsim.World(uavsim.load_scenario(LOSS))
    routes_before = None
    while world.time < 6000:
        world.step()
        routes_before = {u["id"]: u["route"] for u in world.uavs}
    assert routes_before["UAV-3"], "UAV-3 had targets when the radar popped up"
    world.step()
    assert world.run() == "all_targets_hit"
    lost = world.uavs[2]
    assert lost["id"] == "UAV-3" and lost["status"] == "destroyed" and "radar P1" in lost["status_reason"]
    assert world.track("UAV-3")["time_s"][-1] <= 6000 + 4
    causes = [a["cause"] for a in world.allocations]
    after = next(i for i, c in enumerate(causes) if "UAV-3 destroyed" in c)
    assert world.allocations[after]["time_s"] == 6000
    assert all("UAV-3" not in a["routes"] and "UAV-3" not in a["uavs"] for a in world.allocations[after:])
    # UAV-3's targets of then were struck by the others.
    struck = {t["id"]: t["attacked_by"] for t in world.targets}
    for target in routes_before["UAV-3"]:
        assert struck[target] and "UAV-3" not in struck[target], (target, struck[target])


def test_allocations_are_allocations_json(team_run):
    _, world, _, _, out = team_run
    with open(out / "allocations.json") as f:
        cli = json.load(f)
    allocations = world.allocations
    assert masked(allocations) == masked(cli["allocations"])
    assert allocations[0]["cause"] == "start" and allocations[0]["time_s"] == 0
    assert set(allocations[0]["routes"]) == {"UAV-1", "UAV-2", "UAV-3"}
    assert sorted(t for r in allocations[0]["routes"].values() for t in r) == ["T1", "T2", "T3", "T4", "T5", "T6"]


def test_separation_is_the_summarys_and_no_sample_comes_closer(team_run):
    _, world, _, cli, _ = team_run
    sep = world.separation
    assert sep["min_km"] == cli["team"]["min_separation_km"]
    assert sep["wanted_km"] == cli["team"]["min_separation_wanted_km"] == 2.0
    assert [dict(c, uavs=list(c["uavs"])) for c in sep["conflicts"]] == cli["team"]["separation_conflicts"] == []
    assert len(sep["uavs"]) == 2 and set(sep["uavs"]) <= {"UAV-1", "UAV-2", "UAV-3"}
    # Measured at every sub-step and exactly between them: never above the distance of the two
    # tracks' samples of one time, and within two steps' flight (0.25 km/s, 4 s) of their
    # distance at sep["at_s"], the tracks taken straight between their samples.
    tracks = {u["id"]: world.track(u["id"]) for u in world.uavs}
    a, b = (tracks[i] for i in sep["uavs"])
    _, ia, ib = np.intersect1d(a["time_s"], b["time_s"], return_indices=True)
    sampled = np.hypot(a["x_km"][ia] - b["x_km"][ib], a["y_km"][ia] - b["y_km"][ib])
    assert sep["min_km"] <= sampled.min() + 1e-9
    at = [(np.interp(sep["at_s"], t["time_s"], t["x_km"]), np.interp(sep["at_s"], t["time_s"], t["y_km"]))
          for t in (a, b)]
    assert abs(math.dist(*at) - sep["min_km"]) <= 2 * 0.25 * 4


def test_targets_say_who_struck_them_when(team_run):
    _, world, _, cli, _ = team_run
    targets = world.targets
    assert [t["id"] for t in targets] == [t["id"] for t in cli["targets"]]
    for got, want in zip(targets, cli["targets"]):
        assert got["hit"] and got["present"]
        assert got["hit_time_s"] == want["hit_time_s"]
        assert got["attacked_by"] == want["attacked_by"] and len(got["attacked_by"]) == got["required_uavs"]
        assert got["position_km"] == tuple(want["final_position_km"])


def test_a_team_frame_is_pixel_identical_to_uavsim_render(three, tmp_path):
    from PIL import Image  # python3-pil, which python3-matplotlib brings
    world = uavsim.World(three)
    while world.time < 6000:
        world.step()
    frame = world.render(320, 240)
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8
    png = tmp_path / "t6000.png"
    subprocess.run([EXE, "render", THREE, "--at", "6000", "--size", "320x240", "--out", str(png)],
                   check=True, capture_output=True)
    assert np.array_equal(frame, np.asarray(Image.open(png).convert("RGB")))
    assert not np.array_equal(world.render(320, 240, hud=False), frame)


def test_a_team_worlds_one_uav_members_say_what_to_read_instead(three, tmp_path):
    world = uavsim.World(three)
    world.step()
    with pytest.raises(AttributeError, match=r"^World\.uav is a one-UAV World's; this World flies the "
                                             r"team of team-paper-three-uavs \(3 UAVs\): read world\.uavs"):
        world.uav
    assert not hasattr(world, "uav") and not hasattr(world, "replans")
    with pytest.raises(AttributeError, match=r"world\.summary\(\)\['uavs'\]\[i\]\['replans'\]"):
        world.replans
    with pytest.raises(TypeError, match=r"^track\(\) of a team's World needs uav.*world\.track\('UAV-1'\)"):
        world.track()
    with pytest.raises(TypeError, match=r"^uav must be the id of one of the team's UAVs \('UAV-1', 'UAV-2', "
                                        r"'UAV-3'\), got an int \(0\)"):
        world.track(0)
    with pytest.raises(ValueError, match=r"^uav must be the id of one of the team's UAVs .*got a str \('UAV-9'\)"):
        world.track("UAV-9")
    with pytest.raises(NotImplementedError, match=r"^request_weight\(\) is not built for a team's World yet"):
        world.request_weight(0.5)
    with pytest.raises(NotImplementedError, match=r"^export\(\) of a team's World is not built yet"):
        uavsim.export(world, "qgc-plan", tmp_path / "x.plan")
    assert not (tmp_path / "x.plan").exists()
    assert world.steps == 1 and len(world.track("UAV-2")) == 1  # nothing refused changed it
    assert repr(world) == "<uavsim.World team-paper-three-uavs: a team of 3 UAVs>"


def test_a_one_uav_worlds_team_members_say_what_to_read_instead():
    world = uavsim.World(uavsim.load_scenario(PAPER))
    assert not world.is_team
    for member in ("uavs", "allocations", "separation"):
        with pytest.raises(AttributeError, match=r"^World\." + member + r" is a team's World's; this World "
                                                 r"flies one UAV \(paper-fig4 has \"uav\", not \"uavs\"\)"):
            getattr(world, member)
        assert not hasattr(world, member)
    with pytest.raises(TypeError, match=r"^uav: this World flies one UAV .*whose one track is track\(\)"):
        world.track("UAV")
    world.step()
    assert len(world.track()) == 1 and len(world.track(None)) == 1


def test_a_scenario_says_whether_a_team_flies_it_and_lists_its_uavs(three):
    paper = uavsim.load_scenario(PAPER)
    assert not paper.is_team and three.is_team
    assert [u["id"] for u in paper.uavs] == ["UAV"] and paper.uavs[0]["start_km"] == paper.start_km
    assert "speed_range_km_s" not in paper.uavs[0]
    with open(THREE) as f:
        d = json.load(f)
    assert [(u["id"], tuple(u["start_km"])) for u in d["uavs"]] == [(u["id"], u["start_km"]) for u in three.uavs]
    assert three.start_km == three.uavs[0]["start_km"]
    # They go back into a scenario dict as they are.
    d["uavs"] = three.uavs
    assert uavsim.Scenario.from_dict(d).uavs == three.uavs


def test_help_says_what_a_team_world_has():
    doc = uavsim.World.__doc__
    for word in ("team", "is_team", "uavs", "allocations", "separation", "track(uav)", "AttributeError"):
        assert word in doc, word
    assert "Raises:" in uavsim.World.track.__doc__ and "ValueError" in uavsim.World.track.__doc__
    assert "NotImplementedError" in uavsim.World.request_weight.__doc__


def test_the_team_example_of_docs_python_md_says_what_it_gives():
    with open("docs/python.md") as f:
        text = f.read()
    block = text.split("## A team", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    namespace, checked = {}, 0
    for line in block.splitlines():
        code, _, comment = line.partition("  # ")
        if not comment:
            exec(code, namespace)
            continue
        said = comment.split(" (", 1)[0]  # the value, before any remark in parentheses
        assert repr(eval(code.strip(), namespace)) == said, line
        checked += 1
    assert checked == 6
