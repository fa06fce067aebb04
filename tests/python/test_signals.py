"""Ctrl-C (SIGINT) stops the long calls within a second, raising KeyboardInterrupt, and what
they leave is usable: an interrupted World.run() keeps the steps it did, and a later run() ends
as an uninterrupted one does. Each test runs a child python that sends SIGINT to itself from a
timer thread half a second into the call, and reports how long the call took to stop."""
import json
import os
import subprocess
import sys
import textwrap

import pytest

EXE = os.environ.get("UAVSIM_EXE", "build/uavsim")

PRELUDE = textwrap.dedent('''
    import json, os, signal, sys, threading, time
    import uavsim
    sys.path.insert(0, "tests/python")
    from conftest import masked

    def stop_latency(call, after_s=0.5):
        """Seconds from a SIGINT sent after_s into call() to its KeyboardInterrupt (None: none)."""
        sent = []
        def fire():
            sent.append(time.monotonic())
            os.kill(os.getpid(), signal.SIGINT)
        threading.Timer(after_s, fire).start()
        try:
            call()
            time.sleep(2)  # it returned before the signal: let the KeyboardInterrupt come here
        except KeyboardInterrupt:
            return time.monotonic() - sent[0] if sent else None
        return None

    with open("scenarios/paper-fig4.json") as f:
        paper_dict = json.load(f)
''')


def child(body):
    """Runs PRELUDE + body in a new python; returns the dict it prints as its last line."""
    r = subprocess.run([sys.executable, "-c", PRELUDE + textwrap.dedent(body)], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.splitlines()[-1])


def test_ctrl_c_stops_world_run_within_a_second_and_the_world_goes_on():
    out = child('''
        paper_dict["sim"]["dt_s"] = 0.25  # 150,000 steps: a second or two of run()
        scenario = uavsim.Scenario.from_dict(paper_dict)
        # The signal comes a third of the way into the run, however fast this machine runs it:
        # the uninterrupted reference run says how long a whole run takes here.
        reference = uavsim.World(scenario)
        started = time.monotonic()
        reference.run()
        whole_run_s = time.monotonic() - started
        world = uavsim.World(scenario)
        latency = stop_latency(world.run, after_s=whole_run_s / 3)
        steps, outcome = world.steps, world.outcome
        world.step()
        after_step = world.steps
        result = world.run()
        print(json.dumps({"latency": latency, "steps": steps, "outcome": outcome,
                          "after_step": after_step, "result": result, "total": reference.steps,
                          "same": masked(world.summary()) == masked(reference.summary())}))
    ''')
    assert out["latency"] is not None and out["latency"] < 1.0, out
    assert out["outcome"] == "running" and 0 < out["steps"] < out["total"], out
    assert out["after_step"] == out["steps"] + 1
    assert out["result"] == "all_targets_hit"
    assert out["same"], "the interrupted and continued run differs from an uninterrupted one"


@pytest.fixture(scope="module")
def large_scenario(tmp_path_factory):
    """20,000 radars: a World or a plan takes seconds (building the roadmap)."""
    out = tmp_path_factory.mktemp("large")
    subprocess.run([EXE, "generate", "uniform", "--out", str(out), "--count", "1", "--radars", "20000",
                    "--sams", "0", "--size-km", "20000", "--kill-radius-km", "10,20", "--targets", "1,1",
                    "--moves", "0", "--quiet"], check=True)
    return str(next(out.glob("*.json")))


def test_ctrl_c_stops_plan_and_world_construction_within_a_second(large_scenario):
    out = child(f'''
        large = uavsim.load_scenario({large_scenario!r})
        plan_latency = stop_latency(lambda: uavsim.plan(large))
        world_latency = stop_latency(lambda: uavsim.World(large))
        # Planning goes on working (a plan left in the background does not get in the way).
        status = uavsim.plan(uavsim.Scenario.from_dict(paper_dict))["status"]
        print(json.dumps({{"plan": plan_latency, "world": world_latency, "status": status}}))
    ''')
    assert out["plan"] is not None and out["plan"] < 1.0, out
    assert out["world"] is not None and out["world"] < 1.0, out
    assert out["status"] == "found"


def test_ctrl_c_stops_world_render_within_a_second_and_the_world_stays_usable():
    out = child('''
        import numpy as np
        scenario = uavsim.Scenario.from_dict(paper_dict)
        world = uavsim.World(scenario)
        for _ in range(10):
            world.step()
        latency = stop_latency(lambda: world.render(4096, 4096))  # seconds at this size
        world.step()  # not busy: the frame goes on in the background without the world
        frame = world.render(128, 128)
        fresh = uavsim.World(scenario)
        for _ in range(11):
            fresh.step()
        print(json.dumps({"latency": latency, "steps": world.steps,
                          "same": bool(np.array_equal(frame, fresh.render(128, 128)))}))
    ''')
    assert out["latency"] is not None and out["latency"] < 1.0, out
    assert out["steps"] == 11 and out["same"]


def test_a_signal_handler_that_calls_the_running_world_gets_a_clear_error():
    out = child('''
        paper_dict["sim"]["dt_s"] = 0.25
        scenario = uavsim.Scenario.from_dict(paper_dict)
        started = time.monotonic()
        uavsim.World(scenario).run()  # how long a whole run takes on this machine now
        whole_run_s = time.monotonic() - started
        world = uavsim.World(scenario)
        signal.signal(signal.SIGINT, lambda *_: print(world.time))
        threading.Timer(whole_run_s / 3, os.kill, (os.getpid(), signal.SIGINT)).start()
        try:
            world.run()
            error = None
        except RuntimeError as e:
            error = str(e)
        steps = world.steps
        print(json.dumps({"error": error, "steps": steps, "result": world.run()}))
    ''')
    assert out["error"] == ("World is busy: World.time was called while World.run() is still running on this "
                            "same thread (from a signal handler?); call it after that returns"), out
    assert out["steps"] > 0 and out["result"] == "all_targets_hit"


def test_ctrl_c_stops_a_team_worlds_run_and_the_team_goes_on():
    out = child('''
        scenario = uavsim.load_scenario("scenarios/team-paper-three-uavs.json")
        reference = uavsim.World(scenario)
        started = time.monotonic()
        reference.run()
        whole_run_s = time.monotonic() - started  # about a second: the signal a third into it
        world = uavsim.World(scenario)
        latency = stop_latency(world.run, after_s=whole_run_s / 3)
        steps, outcome = world.steps, world.outcome
        result = world.run()
        print(json.dumps({"latency": latency, "steps": steps, "outcome": outcome, "result": result,
                          "total": reference.steps,
                          "same": masked(world.summary()) == masked(reference.summary())}))
    ''')
    assert out["latency"] is not None and out["latency"] < 1.0, out
    assert out["outcome"] == "running" and 0 < out["steps"] < out["total"], out
    assert out["result"] == "all_targets_hit"
    assert out["same"], "the interrupted and continued team run differs from an uninterrupted one"
