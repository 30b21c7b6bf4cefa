#!/usr/bin/env python3
"""The backends side by side, in one run, as Markdown tables: the per-query
cost of the collision backends (manikin against the engine bay), the IK solve
cost of the IK backends along a warm-started trace, and the whole
engine_bay_pipes study on each stack (paper's parameters, one thread).
docs/backends.md holds its output.

    python3 bench/backends.py [--runs 5] [--repetitions 5] [--build build]
"""
import argparse
import json
import os
import subprocess

from common import ROOT, machine, narrowgap_binary
from stacks import FOUR, stack_rows


def google_benchmark(exe, benchmark_filter, repetitions):
    """Median CPU time (us) and median counters of each benchmark, by name."""
    cmd = [exe, f"--benchmark_filter={benchmark_filter}", f"--benchmark_repetitions={repetitions}",
           "--benchmark_report_aggregates_only=true", "--benchmark_format=json"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    out = {}
    for b in json.loads(proc.stdout)["benchmarks"]:
        # One repetition reports the run itself; more report aggregates.
        if b.get("aggregate_name", "median") == "median":
            out[b.get("run_name", b["name"])] = b
    return out


def collision_table(bin_dir, repetitions):
    rows = google_benchmark(os.path.join(bin_dir, "collision_bench"), ".", repetitions)
    print("| query (40 manikin shapes vs the engine bay) | fcl, us | ode, us | ode / fcl |")
    print("| --- | --- | --- | --- |")
    seen = []
    for name in rows:
        parts = name.split("/")
        key = "/".join(p for p in parts if p not in ("fcl", "ode"))
        if key not in seen and ("fcl" in parts or "ode" in parts):
            seen.append(key)
    for key in seen:
        def cost(backend):
            for name, b in rows.items():
                parts = name.split("/")
                if backend in parts and "/".join(p for p in parts if p not in ("fcl", "ode")) == key:
                    return b["cpu_time"]
            return None
        fcl, ode = cost("fcl"), cost("ode")
        ratio = f"{ode / fcl:.1f}" if fcl and ode else "-"
        fmt = lambda v: f"{v:.1f}" if v is not None else "-"  # noqa: E731
        print(f"| {key.replace('BM_', '')} | {fmt(fcl)} | {fmt(ode)} | {ratio} |")


def ik_table(bin_dir, repetitions):
    rows = google_benchmark(os.path.join(bin_dir, "ik_bench"), "default1755", repetitions)
    print("| trace step (default manikin, 26 free joints) | ceres: median us | ceres: iterations "
          "| gradient: median us | gradient: iterations |")
    print("| --- | --- | --- | --- | --- |")
    cases = []
    for name in rows:
        case = name.split("/", 1)[1]
        if case not in cases:
            cases.append(case)
    for case in cases:
        cells = []
        for backend in ("CeresTrace", "GradientTrace"):
            b = rows.get(f"{backend}/{case}")
            cells += [f"{b['median_us']:.1f}", f"{b['iterations']:.2f}"] if b else ["-", "-"]
        print(f"| {case.replace('default1755/', '')} | " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5, help="seeds per stack for the whole study")
    parser.add_argument("--repetitions", type=int, default=5, help="Google Benchmark repetitions")
    parser.add_argument("--stacks", default=FOUR)
    parser.add_argument("--build", default=None)
    args = parser.parse_args()
    exe = narrowgap_binary(args.build)
    bin_dir = os.path.dirname(exe)
    print(f"machine: {machine()}\n")
    print(f"Per query, median CPU time of {args.repetitions} repetitions (collision_bench):\n")
    collision_table(bin_dir, args.repetitions)
    print(f"\nPer IK solve along a 1 mm trace, median thread CPU time (ik_bench, {args.repetitions} repetitions):\n")
    ik_table(bin_dir, args.repetitions)
    study = os.path.join(ROOT, "configs", "studies", "engine_bay_pipes.yaml")
    print(f"\nengine_bay_pipes at the paper's parameters, one thread, {args.runs} seeds per stack (compare):\n")
    stack_rows(exe, study, args.stacks, args.runs, threads=1)


if __name__ == "__main__":
    main()
