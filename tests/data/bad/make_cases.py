#!/usr/bin/env python3
"""Writes the bad-input corpus next to this script: scenario, planning-scenario, project and path-CSV
files that are each wrong in one way. cases.txt (kept by hand) says what the CLI must answer to each.
Run it again after changing a base file: python3 tests/data/bad/make_cases.py"""
import copy, json, os

here = os.path.dirname(os.path.abspath(__file__))
arm = json.load(open(os.path.join(here, "base-arm.json")))
pkm = json.load(open(os.path.join(here, "base-pkm.json")))


def put(name, text):
    with open(os.path.join(here, name), "w" if isinstance(text, str) else "wb") as f:
        f.write(text)


def variant(base, name, edit, indent=1):
    d = copy.deepcopy(base)
    edit(d)
    put(name, json.dumps(d, indent=indent))


def setp(path, value):
    def edit(d):
        node = d
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
    return edit


def delp(path):
    def edit(d):
        node = d
        for k in path[:-1]:
            node = node[k]
        del node[path[-1]]
    return edit


# Any document: syntax and shape.
put("empty.json", "")
put("garbage.json", bytes(range(256)) * 4)
put("truncated.json", json.dumps(arm)[:200])
put("array.json", "[1, 2, 3]")
put("nan-literal.json", json.dumps(arm).replace('"mass": 2', '"mass": NaN', 1))
put("infinity-literal.json", json.dumps(arm).replace('"mass": 2', '"mass": Infinity', 1))
put("minus-infinity-literal.json", json.dumps(arm).replace('"gravity": 9.81', '"gravity": -Infinity', 1))
put("overflow-number.json", json.dumps(arm).replace('"length": 0.5', '"length": 1e999', 1))
put("nan-string.json", json.dumps(arm).replace('"mass": 2', '"mass": "nan"', 1))

# Serial-arm scenarios.
variant(arm, "arm-wrong-format.json", setp(["format"], "variplan-nothing"))
variant(arm, "arm-version-99.json", setp(["version"], 99))
variant(arm, "arm-no-robot.json", delp(["robot"]))
variant(arm, "arm-links-not-array.json", setp(["robot", "links"], 3))
variant(arm, "arm-one-link.json", lambda d: (d["robot"].__setitem__("links", d["robot"]["links"][:1]),
                                             d["robot"].__setitem__("initial_configuration", [0.0])))
variant(arm, "arm-length-string.json", setp(["robot", "links", 1, "length"], "half a metre"))
variant(arm, "arm-length-negative.json", setp(["robot", "links", 1, "length"], -0.5))
variant(arm, "arm-length-zero.json", setp(["robot", "links", 0, "length"], 0))
variant(arm, "arm-length-huge.json", setp(["robot", "links", 1, "length"], 1e12))
variant(arm, "arm-mass-negative.json", setp(["robot", "links", 2, "mass"], -2))
variant(arm, "arm-mass-huge.json", setp(["robot", "links", 2, "mass"], 1e30))
variant(arm, "arm-gravity-huge.json", setp(["robot", "gravity"], 1e12))
variant(arm, "arm-limits-inverted.json", lambda d: d["robot"]["links"][0].update({"joint_min": 1.0, "joint_max": -1.0}))
variant(arm, "arm-initial-outside-limits.json", lambda d: d["robot"]["links"][0].update({"joint_min": -0.1, "joint_max": 0.1}))
variant(arm, "arm-initial-wrong-size.json", setp(["robot", "initial_configuration"], [0.0, 0.0]))
variant(arm, "arm-unknown-key.json", setp(["robot", "lenght"], 0.5))
variant(arm, "arm-path-type.json", setp(["path", "type"], "spiral"))
variant(arm, "arm-path-points-huge.json", setp(["path", "points"], 1000000000))
variant(arm, "arm-path-points-ten-million.json", setp(["path", "points"], 10000000))
variant(arm, "arm-path-radius-negative.json", setp(["path", "radius"], -0.2))
variant(arm, "arm-path-unreachable.json", setp(["path", "centre"], [3.0, 3.0]))
variant(arm, "arm-k0-zero.json", setp(["solver", "seed", "initial_gain"], 0))
variant(arm, "arm-k0-negative.json", setp(["solver", "seed", "initial_gain"], -1e-5))
variant(arm, "arm-decrement-one.json", setp(["solver", "seed", "decrement_factor"], 1.0))
variant(arm, "arm-seed-cap-huge.json", setp(["solver", "seed", "max_iterations"], 2000000000))
variant(arm, "arm-method-unknown.json", setp(["solver", "method"], "magic"))
variant(arm, "arm-threads-negative.json", setp(["trajectory", "threads"], -4))
variant(arm, "arm-chunk-zero.json", setp(["trajectory", "chunk_size"], 0))
def many_links(n, points):
    def edit(d):
        link = d["robot"]["links"][0]
        d["robot"]["links"] = [dict(link, length=0.001, com=0.0005, inertia=1e-9) for _ in range(n)]
        d["robot"]["initial_configuration"] = [0.1] * n
        d["path"]["points"] = points
    return edit
variant(arm, "arm-links-1001.json", many_links(1001, 10), indent=None)
variant(arm, "arm-joint-values-too-many.json", many_links(20, 3000000))
variant(arm, "arm-budget-zero.json", setp(["trajectory", "iteration_budget_per_point"], 0))
variant(arm, "arm-k0-tiny.json", lambda d: (d["solver"]["seed"].update({"initial_gain": 1e-12}), d["path"].update({"points": 100})))

# PKM planning scenarios.
variant(pkm, "pkm-wrong-format.json", setp(["format"], "variplan-scenario"))
variant(pkm, "pkm-R-zero.json", setp(["robot", "R"], 0))
variant(pkm, "pkm-L-negative.json", setp(["robot", "L"], -1.9))
variant(pkm, "pkm-mass-string.json", setp(["robot", "end_effector_mass"], "20 kg"))
variant(pkm, "pkm-force-below-static.json", lambda d: d["robot"].update({"force_max": [1, 1], "force_min": [-1, -1]}))
variant(pkm, "pkm-force-inverted.json", lambda d: d["robot"].update({"force_max": [-550, -700], "force_min": [550, 700]}))
variant(pkm, "pkm-h-inverted.json", lambda d: d["planning"].update({"h_min": 0.7, "h_max": 0.005}))
variant(pkm, "pkm-h-cannot-fit.json", lambda d: d["planning"].update({"h_min": 0.5, "max_time": 1.0}))
variant(pkm, "pkm-intervals-one.json", setp(["planning", "intervals"], 1))
variant(pkm, "pkm-intervals-huge.json", setp(["planning", "intervals"], 1000000000))
variant(pkm, "pkm-start-outside.json", setp(["planning", "start"], [5.0, 5.0]))
variant(pkm, "pkm-passage-outside.json", setp(["planning", "passages"], [{"position": [9.0, -1.2], "tolerance": 0.001}]))
variant(pkm, "pkm-passage-tolerance-zero.json", setp(["planning", "passages"], [{"position": [0.0, -1.3], "tolerance": 0}]))
variant(pkm, "pkm-weights-negative.json", setp(["planning", "weights", "iota"], -1))
variant(pkm, "pkm-U-not-square.json", setp(["planning", "weights", "U"], [[1e-4, 0, 0]]))
variant(pkm, "pkm-margin-one.json", setp(["planning", "type2_margin"], 1.0))
variant(pkm, "pkm-workspace-inverted.json", lambda d: d["robot"]["workspace"].update({"x_min": 1.0, "x_max": -1.0}))
variant(pkm, "pkm-rails-at-joints.json", lambda d: d["robot"].update({"R": d["robot"]["r"]}))
variant(pkm, "pkm-workspace-unreachable.json", lambda d: d["robot"]["workspace"].update({"x_max": 2.5}))
# Where 0 means "off", a negative value is an error; a switched-off option's fields are checked.
variant(pkm, "pkm-max-time-negative.json", setp(["planning", "max_time"], -11))
variant(pkm, "pkm-friction-off-negative.json", lambda d: d["robot"].update({"friction": {"enabled": False, "coulomb": -5}}))
variant(pkm, "pkm-actuator-off-negative.json", lambda d: d["robot"].update({"actuator": {"enabled": False, "pitch": -0.01}}))

# Projects.
project = {"format": "variplan-project", "version": 1, "name": "bad", "robot_kind": "planar-pkm", "pkm": pkm}
put("project-version-2.json", json.dumps(dict(project, version=2)))
put("project-robot-kind.json", json.dumps(dict(project, robot_kind="hexapod")))
put("project-solver.json", json.dumps(dict(project, planner={"solver": "simplex"})))
put("project-penalty-zero.json", json.dumps(dict(project, planner={"solver": "al", "al": {"initial_penalty": 0}})))
put("project-inner-budget-negative.json", json.dumps(dict(project, planner={"solver": "al", "al": {"max_total_inner_iterations": -5}})))
put("project-ipopt-tol.json", json.dumps(dict(project, planner={"solver": "ipopt", "ipopt": {"tolerance": -1}})))
put("project-pkm-not-object.json", json.dumps(dict(project, pkm=[1, 2])))

# Path CSVs (an arm scenario with "type": "csv" points at them).
put("path-empty.csv", "")
put("path-header-only.csv", "x,y\n")
put("path-not-number.csv", "x,y\n0.3,0.5\n0.4,abc\n")
put("path-nan.csv", "x,y\n0.3,0.5\nnan,0.5\n")
put("path-three-columns.csv", "x,y\n0.3,0.5,7\n0.4,0.5\n")
put("path-long-line.csv", "x,y\n0.3,0.5\n" + "1" * 5000 + ",0.5\n")
for name in ["path-empty", "path-header-only", "path-not-number", "path-nan", "path-three-columns", "path-long-line"]:
    variant(arm, name + ".json", setp(["path"], {"type": "csv", "file": name + ".csv"}))
