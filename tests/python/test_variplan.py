"""The Python module (import variplan) against variplan-cli: the same IK and plans to the last bit,
field-keyed errors, progress callbacks, cancelling from another thread and by Ctrl+C.

Run by CTest (python_module) with PYTHONPATH naming the built module and VARIPLAN_CLI the CLI."""

import csv
import io
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import variplan

CLI = os.environ.get("VARIPLAN_CLI", "variplan-cli")


def cli(*args, cwd):
    """Runs variplan-cli and returns its stdout; fails the test on a non-zero exit."""
    done = subprocess.run([CLI, *args], cwd=cwd, capture_output=True, text=True)
    assert done.returncode == 0, f"variplan-cli {' '.join(args)}: {done.stderr}"
    return done.stdout


def csv_columns(text):
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {name: [row[i] for row in body] for i, name in enumerate(header)}


# ---------------------------------------------------------------- the IK along a path

def test_ik_along_the_circle_equals_the_cli_to_the_last_bit(tmp_path):
    cli("solve", "seed000-circle", "--out", "circle.csv", "--no-worker-column", cwd=tmp_path)
    text = (tmp_path / "circle.csv").read_text()
    ik = variplan.load("seed000-circle").solve_ik()
    assert ik.converged and len(ik) == 1000
    assert ik.csv(worker_column=False) == text  # the whole file, byte for byte
    columns = csv_columns(text)
    dof = ik.joints.shape[1]
    assert ik.joints.shape == (1000, dof) and dof >= 3
    for j in range(dof):
        expected = np.array([float(v) for v in columns[f"q{j + 1}"]])
        assert np.array_equal(ik.joints[:, j], expected), f"q{j + 1} differs"
    assert np.array_equal(ik.errors, np.array([float(v) for v in columns["error"]]))
    assert np.array_equal(ik.path[:, 0], np.array([float(v) for v in columns["x_ref"]]))
    assert list(ik.statuses) == columns["status"]
    assert ik.iterations.dtype == np.int32 and int(ik.iterations.sum()) == ik.summary["iterations"]


def test_ik_progress_reports_every_point_on_the_calling_thread():
    events, threads = [], set()

    def progress(event):
        events.append(event)
        threads.add(threading.get_ident())

    ik = variplan.load("arm-square").solve_ik(progress=progress)
    assert ik.converged
    assert events and all(e["kind"] == "ik" for e in events)
    assert [e["solved"] for e in events] == sorted(e["solved"] for e in events)
    assert events[-1]["solved"] == events[-1]["total"] == len(ik)
    assert threads == {threading.get_ident()}  # delivered where the call was made


def test_a_robot_without_an_ik_path_says_so():
    p = variplan.load("pkm-line")
    assert not p.has_ik_path
    with pytest.raises(variplan.Error, match="no IK path"):
        p.solve_ik()


# ---------------------------------------------------------------- plans

@pytest.mark.parametrize("scenario, solver, intervals", [
    ("pkm-line", "interior-point", 10),
    ("pkm-line", "al", 10),
    ("pkm-passage", "ipopt", 10),
    ("five-bar-pick", "interior-point", 10),
    ("arm-circle", "ipopt", 10),
])
def test_plans_equal_the_cli_csv(tmp_path, scenario, solver, intervals):
    cli("plan", scenario, "--solver", solver, "--intervals", str(intervals), "--out", "plan.csv", cwd=tmp_path)
    text = (tmp_path / "plan.csv").read_text()
    p = variplan.load(scenario)
    p.intervals = intervals
    plan = p.plan(solver=solver)
    assert plan.succeeded, plan.message
    assert plan.csv() == text
    expected = csv_columns(text)
    assert list(plan.columns) == list(expected)
    for name, values in expected.items():
        assert np.array_equal(plan.columns[name], np.array([float(v) for v in values])), name
    assert plan.columns["t"][-1] == pytest.approx(plan.travel_time, rel=1e-12)
    summary = plan.summary
    assert summary["status"] == plan.status and summary["solver"] == plan.solver
    assert summary["intervals"] == intervals


def test_a_plan_reports_its_convergence_as_it_goes():
    events = []
    p = variplan.load("pkm-line")
    p.intervals = 10
    plan = p.plan(solver="interior-point", progress=events.append)
    assert plan.succeeded
    iterations = [e for e in events if e["kind"] == "interior-point"]
    assert len(iterations) == len(plan.convergence) > 3
    assert "travel_time" not in iterations[0]  # the interior point does not report it per iteration
    assert iterations[-1]["objective"] == pytest.approx(plan.objective, rel=1e-9)
    assert plan.convergence[-1]["equality_violation"] < 1e-6
    assert plan.history == []  # the AL's outer-iteration table only


def test_the_al_gives_its_outer_iterations():
    p = variplan.load("pkm-line")
    p.intervals = 10
    plan = p.plan(solver="al")
    assert plan.succeeded and len(plan.history) == plan.iterations
    assert plan.history[-1]["travel_time"] == pytest.approx(plan.travel_time, rel=1e-6)
    assert [row["outer"] for row in plan.history] == list(range(1, plan.iterations + 1))


def test_a_warm_start_from_a_neighbouring_plan():
    p = variplan.load("pkm-line")
    p.intervals = 10
    first = p.plan(solver="al")
    p["planar-pkm.planning.weights.iota"] = 1.5
    warm = p.plan(solver="al", warm_start=first.z)
    assert warm.succeeded and warm.summary["warm_started"]
    assert warm.travel_time < first.travel_time  # time weighs more


def test_the_arm_plans_along_the_ik_it_was_given():
    p = variplan.load("arm-circle")
    p.intervals = 10
    ik = p.solve_ik()
    plan = p.plan(solver="ipopt", ik=ik)
    assert plan.succeeded and plan.ik is ik
    p["serial-arm.robot.links[0].length"] = p["serial-arm.robot.links[0].length"] * 1.1
    with pytest.raises(variplan.Error, match="does not solve the project's path"):
        p.plan(solver="ipopt", ik=ik)


def test_the_initial_solution_is_a_plan_too(tmp_path):
    cli("plan", "pkm-line", "--initial", "--out", "initial.csv", cwd=tmp_path)
    initial = variplan.load("pkm-line").initial_solution()
    assert initial.csv() == (tmp_path / "initial.csv").read_text()
    assert initial.travel_time == pytest.approx(7.715773, abs=1e-6)


# ---------------------------------------------------------------- studies

def test_a_study_equals_the_cli_for_any_thread_count(tmp_path):
    cli("study", "iota", "pkm-line", "--values", "0.5,1,2", "--intervals", "10", "--solver", "al",
        "--out", "study.csv", cwd=tmp_path)
    expected = csv_columns((tmp_path / "study.csv").read_text())
    p = variplan.load("pkm-line")
    p.intervals = 10
    seen = []
    one = p.study("iota", [0.5, 1, 2], solver="al", threads=1, progress=seen.append)
    two = p.study("iota", [0.5, 1, 2], solver="al", threads=2)
    assert np.array_equal(one.columns["travel_time"], np.array([float(v) for v in expected["travel_time"]]))
    assert np.array_equal(one.columns["work"], np.array([float(v) for v in expected["work"]]))
    assert np.array_equal(one.columns["travel_time"], two.columns["travel_time"])
    assert one.statuses == expected["status"]
    assert sorted(e["index"] for e in seen) == [0, 1, 2] and all(e["kind"] == "study" for e in seen)
    assert one.csv() == (tmp_path / "study.csv").read_text()
    assert all(isinstance(pt["message"], str) for pt in one.points)
    assert two.csv() == one.csv()


# ---------------------------------------------------------------- the document and its errors

def test_a_bad_field_raises_with_its_key():
    p = variplan.load("pkm-line")
    before = p.to_json()
    with pytest.raises(variplan.Error, match=r"pkm\.robot\.L"):
        p["planar-pkm.robot.L"] = -1.0
    with pytest.raises(variplan.Error, match=r"pkm\.planning\.intervals"):
        p["planar-pkm.planning.intervals"] = "thirty"
    with pytest.raises(variplan.Error, match=r"pkm\.robot\.no_such_field"):
        p["planar-pkm.robot.no_such_field"] = 1
    with pytest.raises(variplan.Error, match="no such field"):
        p.get("planar-pkm.nothing.here")
    assert p.to_json() == before  # a refused edit leaves the project as it was
    with pytest.raises(ValueError):  # variplan.Error is a ValueError
        variplan.load("no-such-scenario")
    with pytest.raises(variplan.Error, match="interior-point"):
        p.plan(solver="simplex")
    with pytest.raises(variplan.Error, match="robot kind"):
        p.robot = "delta-robot"


def test_a_field_of_another_robot_is_checked_when_set():
    p = variplan.load("pkm-line")  # the arm is not active
    with pytest.raises(variplan.Error, match=r"arm\.robot\.links\[1\]\.length"):
        p["serial-arm.robot.links[1].length"] = -0.5
    assert p.validate() == []


def test_arguments_of_the_wrong_kind_raise_variplan_errors():
    p = variplan.load("pkm-line")
    p.intervals = 10
    with pytest.raises(variplan.Error, match="solver: expected"):
        p.plan(solver=3)
    with pytest.raises(variplan.Error, match="Ipopt starts cold"):
        p.plan(solver="ipopt", warm_start=np.zeros(3))
    first = p.plan(solver="al")
    p.intervals = 12
    with pytest.warns(RuntimeWarning, match="warm_start not used"):
        cold = p.plan(solver="al", warm_start=first.z)
    assert cold.succeeded and not cold.summary["warm_started"]
    initial = p.initial_solution()
    assert initial.solver == "initial" and initial.status == "not-optimised"


def test_the_same_message_as_the_cli(tmp_path):
    p = variplan.load("pkm-line")
    p.save(str(tmp_path / "p.json"))
    document = p.to_dict()
    document["planar-pkm"]["robot"]["L"] = -1.0
    (tmp_path / "bad.json").write_text(variplan.Project().to_json())  # a valid file first
    with pytest.raises(variplan.Error) as raised:
        variplan.Project.from_dict(document)
    bad = tmp_path / "bad.json"
    bad.write_text(__import__("json").dumps(document))
    done = subprocess.run([CLI, "plan", str(bad)], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 2
    assert str(raised.value) in done.stderr


def test_keys_of_version_1_sections_still_work():
    # Version 2 named each robot's section for its kind ("pkm" became "planar-pkm"): scripts
    # written against the old keys keep working, on the same field.
    p = variplan.load("pkm-line")
    p["pkm.robot.L"] = 1.95
    assert p["planar-pkm.robot.L"] == 1.95 and p.get("pkm.robot.L") == 1.95
    with pytest.raises(variplan.Error, match="planar-pkm.robot.L"):
        p["pkm.robot.L"] = -1.0


def test_a_document_round_trips_and_switches_robots(tmp_path):
    p = variplan.Project()
    assert p.robot == "serial-arm" and p.has_ik_path
    kinds = [r["kind"] for r in variplan.robots()]
    assert kinds[:2] == ["serial-arm", "planar-pkm"] and "gough-stewart" in kinds and "five-bar" in kinds
    assert "pkm-line" in variplan.scenarios()
    q = variplan.Project.from_dict(p.to_dict())
    assert q.to_json() == p.to_json()
    p.robot = "gough-stewart"
    assert p.title and not p.has_ik_path and p.force_unit == "N"
    p.save(str(tmp_path / "gough-stewart.json"))
    assert variplan.load(str(tmp_path / "gough-stewart.json")).robot == "gough-stewart"
    assert p.validate() == []
    p.set("planar-pkm.planning.h_min", 2.0)  # not the active robot's: reported once it is
    p.robot = "planar-pkm"
    assert any(key.startswith("planar-pkm.planning.h_") for key, _ in p.validate())
    with pytest.raises(variplan.Error, match="h_m"):
        p.plan()


# ---------------------------------------------------------------- stopping a run

def long_plan_project():
    """A plan that takes seconds: the hexapod with the AL's L-BFGS inner loop and no continuation."""
    p = variplan.load("hexapod-lift-and-turn")
    p["planner.al.inner"] = "lbfgs"
    p["planner.al.continuation_intervals"] = 0
    return p


def test_a_cancel_from_another_thread_stops_a_long_plan():
    token = variplan.CancelToken()
    timer = threading.Timer(0.5, token.cancel)
    timer.start()
    started = time.monotonic()
    plan = long_plan_project().plan(solver="al", cancel=token)
    elapsed = time.monotonic() - started
    timer.join()
    assert token.cancelled
    assert plan.status == "cancelled" and not plan.succeeded
    assert elapsed < 30.0  # stopped within an iteration, not run to its end


def test_ctrl_c_cancels_a_running_plan():
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        long_plan_project().plan(solver="al")
    timer.join()
    assert time.monotonic() - started < 30.0


def test_an_error_in_the_callback_stops_the_plan_and_is_raised():
    calls = []

    def progress(event):
        calls.append(event)
        if len(calls) == 2:
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        long_plan_project().plan(solver="al", progress=progress)
    assert len(calls) == 2  # no call after the error
