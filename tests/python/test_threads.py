"""A World takes one call at a time: a call from a second thread while one runs is refused with
RuntimeError "World is busy in another thread", never a corrupted world. Two Worlds can be used
from two threads at once, and frames drawn at once in two threads are the frames drawn alone.

UAVSIM_THREAD_ROUNDS repeats each test (ctest's Python.ThreadsHundredRounds: 100, also under
the sanitizers): the old race corrupted one run in three.
"""
import json
import os
import threading

import numpy as np
import pytest

import uavsim
from conftest import masked

ROUNDS = range(int(os.environ.get("UAVSIM_THREAD_ROUNDS", "1")))


@pytest.fixture(scope="module")
def short_paper(_paper_dict):
    """The paper scenario cut to its first 2,000 s (500 steps, the move of T1 and its replan)."""
    d = dict(_paper_dict, sim=dict(_paper_dict["sim"], time_limit_s=2000))
    return uavsim.Scenario.from_dict(d)


@pytest.fixture(scope="module")
def reference(short_paper):
    world = uavsim.World(short_paper)
    world.run()
    return masked(world.summary())


def run_while_this_thread_calls(world):
    """world.run() on a thread of its own while this one reads and steps the World as fast as it
    goes; returns what run() returned and the busy errors either thread got."""
    results, busy = [], []

    def run():
        while not results:
            try:
                results.append(world.run())
            except RuntimeError as e:  # this thread's step() was running
                busy.append(str(e))

    runner = threading.Thread(target=run)
    runner.start()
    # A read holds the World only while it holds the GIL, so run() gets in; then it is refused.
    while runner.is_alive():
        try:
            world.steps
        except RuntimeError as e:
            busy.append(str(e))
            break
    # Then steps and reads, during the run and after it.
    while True:
        try:
            if world.done and not runner.is_alive():
                break
            world.step()
            world.time, world.targets, world.summary()  # reads are calls too
        except RuntimeError as e:
            busy.append(str(e))
    runner.join()
    return results, busy


@pytest.mark.parametrize("round", ROUNDS)
def test_a_world_run_and_stepped_from_two_threads_is_refused_not_corrupted(short_paper, reference, round):
    # On a loaded machine the whole run (milliseconds) can end before this thread is scheduled
    # again; such an attempt proves nothing about the race, and another is made.
    for attempt in range(20):
        world = uavsim.World(short_paper)
        results, busy = run_while_this_thread_calls(world)
        assert all(b.startswith("World is busy in another thread (World.") for b in busy), busy
        assert results == ["time_limit"]
        # Whatever this thread's steps did before and after the run, it is the same mission.
        assert masked(world.summary()) == reference
        if any("(World.run() is running there), so World." in b for b in busy):
            break
    else:
        pytest.fail("in 20 attempts, no call of this thread met world.run() running")


@pytest.mark.parametrize("round", ROUNDS)
def test_two_threads_stepping_one_world_keep_every_step(short_paper, reference, round):
    world = uavsim.World(short_paper)
    done_steps, unexpected = [0, 0], []

    def stepper(i):
        while True:
            try:
                if world.done:
                    return
                world.step()
                done_steps[i] += 1
            except RuntimeError as e:
                if not str(e).startswith("World is busy in another thread"):
                    unexpected.append(str(e))

    threads = [threading.Thread(target=stepper, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not unexpected
    assert world.steps == reference["steps"] == 500
    assert sum(done_steps) >= 500  # a step once done does nothing, so a few more may be counted
    assert masked(world.summary()) == reference


@pytest.fixture(scope="module")
def frames_alone(short_paper):
    worlds = [uavsim.World(short_paper), uavsim.World(short_paper)]
    for _ in range(40):
        worlds[1].step()
    return [w.render(160, 120) for w in worlds]


@pytest.mark.parametrize("round", ROUNDS)
def test_two_worlds_drawn_at_once_in_two_threads_give_the_frames_drawn_alone(short_paper, frames_alone, round):
    worlds = [uavsim.World(short_paper), uavsim.World(short_paper)]
    for _ in range(40):
        worlds[1].step()
    frames = [[], []]

    def draw(i):
        for _ in range(3):
            frames[i].append(worlds[i].render(160, 120))

    threads = [threading.Thread(target=draw, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(2):
        assert len(frames[i]) == 3
        for f in frames[i]:
            assert np.array_equal(f, frames_alone[i])


# --- a team's World: the same guard -------------------------------------------------------------

@pytest.fixture(scope="module")
def short_team():
    """scenarios/team-paper-three-uavs.json cut to its first 600 s (150 steps of three UAVs)."""
    with open("scenarios/team-paper-three-uavs.json") as f:
        d = json.load(f)
    d["sim"]["time_limit_s"] = 600
    return uavsim.Scenario.from_dict(d)


@pytest.fixture(scope="module")
def team_reference(short_team):
    world = uavsim.World(short_team)
    world.run()
    return masked(world.summary())


@pytest.mark.parametrize("round", ROUNDS)
def test_a_team_world_run_and_stepped_from_two_threads_is_refused_not_corrupted(short_team, team_reference, round):
    for attempt in range(20):  # as for one UAV: an attempt that met no run proves nothing
        world = uavsim.World(short_team)
        results, busy = run_while_this_thread_calls(world)
        assert all(b.startswith("World is busy in another thread (World.") for b in busy), busy
        assert results == ["time_limit"]
        assert masked(world.summary()) == team_reference
        if any("(World.run() is running there), so World." in b for b in busy):
            break
    else:
        pytest.fail("in 20 attempts, no call of this thread met world.run() running")


@pytest.mark.parametrize("round", ROUNDS)
def test_two_team_worlds_stepped_in_two_threads_fly_as_alone(short_team, team_reference, round):
    worlds = [uavsim.World(short_team), uavsim.World(short_team)]
    errors = []

    def fly(world):
        try:
            while not world.done:
                world.step()
                world.uavs, world.separation  # reads of its own World are never refused
            world.track("UAV-2")
        except Exception as e:  # noqa: BLE001 - any error fails the test below
            errors.append(repr(e))

    threads = [threading.Thread(target=fly, args=(w,)) for w in worlds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for world in worlds:
        assert world.steps == team_reference["steps"] == 150
        assert masked(world.summary()) == team_reference
