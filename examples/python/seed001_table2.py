#!/usr/bin/env python3
"""Seed 001's Table 2 from Python: the planar PKM on the line, planned by the augmented Lagrangian with
the paper's L-BFGS inner loop stopped at its NPrimal inner / NDual outer iteration limits, then the
converged plans of the AL and of Ipopt. The same figures as `variplan-cli reproduce seed001-table2`.

    PYTHONPATH=build/python python3 examples/python/seed001_table2.py
"""

import variplan

# The paper's rows: NDisc, NPrimal, NDual, then its CPU s, tT s, energy, APEq, APIneq (Khoukhi et al. 2005).
PAPER = [
    (10, 4, 7, 12.62, 9.50, 6874.37, 3e-3, 3e-3),
    (20, 4, 7, 29.25, 8.01, 5156.28, 1e-3, 1e-3),
    (20, 5, 10, 35.54, 7.31, 4910.39, 5e-4, 4e-4),
    (30, 5, 10, 69.83, 6.07, 4010.23, 2e-5, 3e-5),
]


def paper_al(intervals, primal=None, dual=None):
    """pkm-line with the paper's method: the AL, L-BFGS inner loop, one cold solve (no continuation)."""
    project = variplan.load("pkm-line")
    project.intervals = intervals
    project["planner.al.inner"] = "lbfgs"
    project["planner.al.continuation_intervals"] = 0
    if primal is not None:
        project["planner.al.max_inner_iterations"] = primal
        project["planner.al.max_outer_iterations"] = dual
    return project


def main():
    print("Table 2 - the AL stopped at the paper's NPrimal inner / NDual outer limits")
    print("NDisc  NPrimal  NDual  paper tT s  paper energy  paper APEq  paper APIneq  our tT s  our energy  our APEq  our APIneq")
    for n, primal, dual, _cpu, paper_t, paper_energy, paper_eq, paper_ineq in PAPER:
        plan = paper_al(n, primal, dual).plan(solver="al")
        s = plan.summary
        print(f"{n:5d}  {primal:7d}  {dual:5d}  {paper_t:10.2f}  {paper_energy:12.2f}  {paper_eq:10.0e}  {paper_ineq:12.0e}"
              f"  {plan.travel_time:8.3f}  {plan.cost:10.3f}  {s['equality_violation']:8.1e}  {s['inequality_violation']:10.1e}")

    print()
    print("Converged: the AL (paper's inner loop, to its tolerances) and Ipopt")
    print("NDisc  solver   status    tT s  energy  objective  gap to Ipopt  iterations")
    for n in (10, 20, 30):
        al = paper_al(n).plan(solver="al")
        ipopt = paper_al(n).plan(solver="ipopt")
        gap = 100.0 * (al.objective - ipopt.objective) / ipopt.objective
        for plan, gap_text in ((al, f"{gap:+.3f} %"), (ipopt, "")):
            print(f"{n:5d}  {plan.solver:>6}  {plan.status:>7}  {plan.travel_time:6.4f}  {plan.cost:6.4f}  {plan.objective:9.6f}"
                  f"  {gap_text:>12}  {plan.iterations:10d}")


if __name__ == "__main__":
    main()
