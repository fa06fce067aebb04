"""Every argument is checked where it enters the module: a TypeError (wrong kind of object) or a
ValueError (right kind, wrong value) naming the argument and what it must be, never a silent
clamp, a cast error from pybind11 or a mission ended by a NaN."""
import math
import pathlib

import numpy as np
import pytest

import uavsim
from conftest import PAPER


@pytest.fixture(scope="module")
def paper():
    return uavsim.load_scenario(PAPER)


# --- World.request_weight ----------------------------------------------------------------------

@pytest.mark.parametrize("k", [1.5, -0.1, math.nan, math.inf, np.float64(2.0)])
def test_request_weight_out_of_range_or_nan_is_a_value_error_naming_k_and_its_range(paper, k):
    world = uavsim.World(paper)
    world.step()
    with pytest.raises(ValueError, match=r"^k must be a number in \[0, 1\], got "):
        world.request_weight(k)
    # Nothing changed: no event, no replan pending; the mission goes on as before.
    world.step()
    assert [r["reason"] for r in world.replans] == ["initial"]
    assert world.outcome == "running"


@pytest.mark.parametrize("k", [True, "0.5", None, [0.5]])
def test_request_weight_of_a_non_number_is_a_type_error(paper, k):
    world = uavsim.World(paper)
    with pytest.raises(TypeError, match=r"^k must be a number in \[0, 1\], got a"):
        world.request_weight(k)


def test_request_weight_takes_numpy_and_whole_numbers(paper):
    world = uavsim.World(paper)
    world.step()
    world.request_weight(np.float32(0.25))
    world.step()
    assert world.replans[-1]["reason"] == "weight_changed" and world.replans[-1]["k"] == 0.25
    world.request_weight(1)
    world.step()
    assert world.replans[-1]["k"] == 1.0


# --- plan: target, method, k -------------------------------------------------------------------

def test_plan_target_as_a_float_is_a_type_error_naming_the_range(paper):
    with pytest.raises(TypeError, match=r"^target must be a target number in 1 \.\. 3 .*got a float \(1\.0\)"):
        uavsim.plan(paper, target=1.0)


def test_plan_target_true_is_refused_a_bool_is_not_a_target_number(paper):
    with pytest.raises(TypeError, match=r"target must be .*got a bool \(True\)"):
        uavsim.plan(paper, target=True)
    with pytest.raises(TypeError, match=r"got a numpy\.bool_"):
        uavsim.plan(paper, target=np.bool_(True))


@pytest.mark.parametrize("target", [0, 4, -1, 10**30])
def test_plan_target_out_of_range_is_a_value_error_naming_the_range(paper, target):
    with pytest.raises(ValueError, match=r"^target must be a target number in 1 \.\. 3 \(an int, 1-based\) "
                                         r"or a target id \('T1', 'T2', 'T3'\), got -?\d+$"):
        uavsim.plan(paper, target=target)


def test_plan_target_unknown_id_lists_the_ids(paper):
    with pytest.raises(ValueError, match=r"'T1', 'T2', 'T3'\), got 'T9', which no target"):
        uavsim.plan(paper, target="T9")


def test_plan_accepts_numpy_integers_as_target_numbers(paper):
    by_numpy = uavsim.plan(paper, target=np.int64(2))
    assert by_numpy["target"] == "T2"
    np.testing.assert_array_equal(by_numpy["path"], uavsim.plan(paper, target=2)["path"])


@pytest.mark.parametrize("method", ["astar", "Paper", ""])
def test_plan_unknown_method_lists_the_known_ones(paper, method):
    with pytest.raises(ValueError, match=r"^method must be one of 'paper', 'refined', 'grid', 'rrtstar', got "):
        uavsim.plan(paper, method=method)
    with pytest.raises(TypeError, match=r"^method must be one of .*got an int"):
        uavsim.plan(paper, method=1)


@pytest.mark.parametrize("k", [1.5, -0.5, math.nan, math.inf])
def test_plan_k_must_be_finite_in_0_1(paper, k):
    with pytest.raises(ValueError, match=r"^k must be a number in \[0, 1\], got "):
        uavsim.plan(paper, k=k)
    with pytest.raises(TypeError, match=r"^k must be a number in \[0, 1\], got a bool"):
        uavsim.plan(paper, k=False)


def test_plan_and_world_refuse_what_is_not_a_scenario():
    with pytest.raises(TypeError, match=r"^scenario must be a uavsim\.Scenario .*got a str \('scenarios/"):
        uavsim.plan(PAPER)
    with pytest.raises(TypeError, match=r"^scenario must be a uavsim\.Scenario .*got a dict"):
        uavsim.World({})


# --- load_scenario ----------------------------------------------------------------------------

def test_load_scenario_accepts_any_path_like():
    assert uavsim.load_scenario(pathlib.Path(PAPER)).name == "paper-fig4"
    assert uavsim.load_scenario(PAPER.encode()).name == "paper-fig4"

    class Custom:
        def __fspath__(self):
            return PAPER
    import os
    os.PathLike.register(Custom)
    assert uavsim.load_scenario(Custom()).name == "paper-fig4"


@pytest.mark.parametrize("path", [42, None, ["scenarios/paper-fig4.json"]])
def test_load_scenario_refuses_what_is_not_a_path(path):
    with pytest.raises(TypeError, match=r"^path must be a path \(a str or an os\.PathLike"):
        uavsim.load_scenario(path)


def test_load_scenario_of_a_missing_file_is_a_scenario_error():
    with pytest.raises(uavsim.ScenarioError, match="no-such-file.json"):
        uavsim.load_scenario(pathlib.Path("scenarios/no-such-file.json"))


# --- Scenario.from_dict -----------------------------------------------------------------------

def test_from_dict_nan_and_inf_are_reported_with_their_json_path(paper_dict):
    paper_dict["threats"]["radars"][2]["position_km"][0] = math.nan
    paper_dict["uav"]["speed_km_s"] = math.inf
    with pytest.raises(uavsim.ScenarioError) as e:
        uavsim.Scenario.from_dict(paper_dict)
    problems = e.value.problems
    assert "<dict>: threats.radars[2].position_km[0]: must be a finite number, got nan " \
           "(JSON has no NaN or infinity)" in problems, problems
    assert any(p.startswith("<dict>: uav.speed_km_s: must be a finite number, got inf") for p in problems)
    assert not any("invalid JSON" in p or ":1:" in p for p in problems), problems


def test_from_dict_accepts_numpy_arrays_and_scalars(paper_dict):
    reference = uavsim.Scenario.from_dict(paper_dict)
    for r in paper_dict["threats"]["radars"]:
        r["position_km"] = np.array(r["position_km"], dtype=np.float64)
        r["kill_radius_km"] = np.int32(r["kill_radius_km"])
    paper_dict["uav"]["start_km"] = np.array(paper_dict["uav"]["start_km"])
    paper_dict["uav"]["speed_km_s"] = np.float32(0.25)
    paper_dict["planner"]["k"] = np.float64(0.5)
    paper_dict["battlefield"]["min_km"] = (-300, np.int64(0))
    sc = uavsim.Scenario.from_dict(paper_dict)
    assert sc.radars == reference.radars and sc.start_km == reference.start_km
    np.testing.assert_array_equal(uavsim.plan(sc)["path"], uavsim.plan(reference)["path"])


def test_from_dict_reports_what_json_cannot_hold_by_path(paper_dict):
    paper_dict["threats"]["radars"][0]["id"] = {1, 2}
    paper_dict["targets"][1][7] = "seven"
    paper_dict["threats"]["sams"][0]["position_km"] = np.array([1 + 2j, 3])
    with pytest.raises(uavsim.ScenarioError) as e:
        uavsim.Scenario.from_dict(paper_dict)
    problems = e.value.problems
    assert any(p.startswith("<dict>: threats.radars[0].id: a set ({1, 2}) is not JSON") for p in problems), problems
    assert any(p == "<dict>: targets[1]: has a key that is an int (7); JSON keys are str" for p in problems), problems
    assert any(p.startswith("<dict>: threats.sams[0].position_km: a NumPy array of dtype complex128")
               for p in problems), problems


def test_from_dict_of_a_list_that_holds_itself_is_a_problem_not_a_crash(paper_dict):
    loop = []
    loop.append(loop)
    paper_dict["description"] = loop
    with pytest.raises(uavsim.ScenarioError, match=r"description\[0\]: holds itself"):
        uavsim.Scenario.from_dict(paper_dict)


def test_from_dict_of_a_non_dict_is_a_type_error():
    with pytest.raises(TypeError, match=r"^d must be a dict shaped like a scenario file"):
        uavsim.Scenario.from_dict([1, 2])


def test_from_dict_lists_at_most_fifty_problems_then_counts_the_rest(paper_dict):
    paper_dict["description"] = [math.nan] * 1000
    with pytest.raises(uavsim.ScenarioError) as e:
        uavsim.Scenario.from_dict(paper_dict)
    assert len(e.value.problems) == 51
    assert e.value.problems[-1] == "<dict>: ... and 950 more problems like these"


# --- World.render -----------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs,error,text", [
    ({"width": 8193}, ValueError, r"^width must be a whole number in 16 \.\. 8192, got 8193$"),
    ({"height": 15}, ValueError, r"^height must be a whole number in 16 \.\. 8192, got 15$"),
    ({"width": 64.0}, TypeError, r"^width must be a whole number in 16 \.\. 8192, got a float"),
    ({"width": True}, TypeError, r"^width must be .*got a bool"),
    ({"hud": 1}, TypeError, r"^hud must be True or False, got an int"),
    ({"hide": ["clouds"]}, ValueError, r"^hide: .*clouds"),
    ({"hide": [1]}, TypeError, r"^hide must be a list of layer names"),
    ({"hide": 3}, TypeError, r"^hide must be a list of layer names"),
])
def test_render_checks_its_arguments(paper, kwargs, error, text):
    world = uavsim.World(paper)
    with pytest.raises(error, match=text):
        world.render(**{"width": 64, "height": 64, **kwargs})


def test_render_takes_numpy_sizes_and_a_comma_separated_hide(paper):
    world = uavsim.World(paper)
    a = world.render(np.int64(96), np.int32(64), hide="labels,axes")
    b = world.render(96, 64, hide=["labels", "axes"])
    assert a.shape == (64, 96, 3) and np.array_equal(a, b)
