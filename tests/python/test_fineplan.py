"""The Python bindings (python/fineplan) against the command line: the same
task gives the same answers through both (run by tools/test.sh with
PYTHONPATH=build/release/python and FINEPLAN_BIN=build/release/apps/fineplan)."""

import json
import os
import subprocess
from fractions import Fraction

import pytest

import fineplan

FINEPLAN = os.environ.get("FINEPLAN_BIN", "build/release/apps/fineplan")


def cli(*args):
    out = subprocess.run([FINEPLAN, *args], capture_output=True, text=True, check=False)
    return out.returncode, out.stdout


@pytest.fixture(scope="module")
def task():
    return fineplan.default_task()


def test_classify_agrees_with_the_command_line(task):
    for x, y, phi in [(50, 25, 0), (Fraction(90), Fraction(38), "t=-1/7"), ("100", "100", "0")]:
        mine = task.classify(x, y, phi)
        status, text = cli("classify", "default", str(x), str(y), str(phi))
        assert status == 0
        theirs = json.loads(text)
        assert mine["class"] == theirs["class"]
        assert mine["contacts"] == theirs["contacts"]
        assert mine["order"] == theirs["order"]
    goal = task.classify(50, 25, 0)
    assert goal["class"] == "contact" and len(goal["contacts"]) == 6


def test_exact_numbers_are_fractions(task):
    out = task.classify(50, 25, 0)
    assert isinstance(out["orientation"]["t"], Fraction)
    assert isinstance(out["orientation"]["deg"], str)  # a decimal stays text
    assert fineplan.exact(["-7/3", "12", "v1/corner.e2", "1.5"]) == [
        Fraction(-7, 3), Fraction(12), "v1/corner.e2", "1.5"]


def test_topology_agrees_with_the_command_line(task, tmp_path):
    topo = task.topology()
    path = tmp_path / "cspace.json"
    status, _ = cli("cspace", "default", "--json", str(path))
    assert status == 0
    theirs = json.loads(path.read_text())
    assert len(topo["states"]) == len(theirs["states"])
    assert [s["contacts"] for s in topo["states"]] == [s["contacts"] for s in theirs["states"]]


def test_outcomes_agree_with_the_command_line(task):
    mine = task.outcomes(50, 25, 0, (-1, -1, 0))
    status, text = cli("outcomes", "default", "50", "25", "0", "-1", "-1", "0")
    assert status == 0
    assert mine == fineplan.exact(json.loads(text))


def test_a_refused_task_raises_with_the_message():
    with pytest.raises(fineplan.TaskError) as err:
        fineplan.parse("format: 1\nstatic: [\n", "broken.yaml")
    assert "broken.yaml" in str(err.value)
    with pytest.raises(ValueError):
        fineplan.default_task().classify("ten", 0, 0)
    with pytest.raises(TypeError):
        fineplan.default_task().classify(1.5, 0, 0)


def test_plan_and_verify_agree_with_the_command_line(task, tmp_path):
    plan = task.plan(depth=1)
    path = tmp_path / "plan.json"
    status, _ = cli("plan", "default", "--depth", "1", "--json", str(path))
    theirs = fineplan.exact(json.loads(path.read_text()))
    assert status == (0 if plan["complete"] else 3)
    assert plan["complete"] == theirs["complete"]
    assert plan["approach"]["first_states"] == theirs["approach"]["first_states"]
    assert plan["approach"]["direction"] == theirs["approach"]["direction"]
    assert all(isinstance(c, Fraction) for c in plan["approach"]["direction"])
    assert len(plan["uncovered"]) == len(theirs["uncovered"])
    assert "approach:" in task.plan_table()
    mine = task.verify(plan)
    status, text = cli("verify", "default", str(path))
    assert mine == json.loads(text)
    assert mine["valid"] == (status == 0)
    assert task.verify(str(path)) == mine


def test_slice_agrees_with_the_command_line(task):
    mine = task.slice("t=-1/7")
    status, text = cli("slice", "default", "t=-1/7")
    assert status == 0
    assert mine == fineplan.exact(json.loads(text))
    assert mine["edges"] and all(isinstance(e["from"][0], Fraction) for e in mine["edges"])


# The shared task has planned before (test_plan_and_verify...), which refines
# its algebraic orientations: the answers must not depend on that.
def test_envelopes_agree_with_the_command_line(task, tmp_path):
    mine = task.envelopes()
    path = tmp_path / "uncertainty.json"
    status, _ = cli("uncertainty", "default", "--no-regions", "--json", str(path))
    assert status == 0
    assert mine == fineplan.exact(json.loads(path.read_text()))
    assert set(mine) == {"CU", "CUr"}


def test_states_agree_with_the_command_line(task, tmp_path):
    mine = task.states()
    path = tmp_path / "states.json"
    status, _ = cli("states", "default", "--json", str(path))
    assert status == 0
    assert mine == fineplan.exact(json.loads(path.read_text()))
    assert len([s for s in mine["states"] if s["kind"] == "primary"]) == 64


def test_estimate_agrees_with_the_command_line(task):
    for x, y, phi, force in [(50, 25, 0, (0, 10, 0)), ("50.1", "25", "0.2", (-3, 8, 40)),
                             (120, 80, 0, (0, 0, 0))]:
        mine = task.estimate(x, y, phi, force)
        status, text = cli("estimate", "default", str(x), str(y), str(phi), *map(str, force))
        assert status == 0
        assert mine == fineplan.exact(json.loads(text))
    goal = task.estimate(50, 25, 0, (0, 10, 0))
    assert 27 in [c["state"] for c in goal["candidates"]]
    with pytest.raises(ValueError):
        task.estimate(50, 25, 90, (0, 0, 0))  # outside the window [-60, 60]


def test_algebraic_orientations_are_a_polynomial_and_an_interval(task):
    events = [e for e in task.topology()["critical_orientations"]
              if isinstance(e["t"], fineplan.Algebraic)]
    assert events, "the default task has irrational critical orientations"
    for e in events:
        t = e["t"]
        lo, hi = t.interval
        assert lo < hi
        # an odd number of roots in (lo, hi): the ends' values differ in sign
        assert t.value_at(lo) * t.value_at(hi) < 0
        assert isinstance(e["deg"], str)
    # tan(-45/2 deg) = 1 - sqrt(2), a root of t^2 - 2t - 1
    assert fineplan.Algebraic([-1, -2, 1], ["-3/5", "-3/10"]) in [e["t"] for e in events]
    back = fineplan._plain(events[0]["t"])
    assert back["poly"] == [str(c) for c in events[0]["t"].poly]
