#!/usr/bin/env python3
"""Whole-study time of each backend stack side by side, in one run: the study
at the paper's parameters on one thread, N seeds per stack, through
`narrowgap compare` (so each stack is timed by the same code users run).
Prints a Markdown table: success, median planning time [min, max], median
IK solves and distance queries, and the per-stage medians.

    python3 bench/stacks.py [--runs 5] [--stacks fcl/ceres/ompl,fcl/gradient/ompl,...] [--study ...]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

from common import ROOT, machine, narrowgap_binary

FOUR = "fcl/ceres/ompl,fcl/gradient/ompl,ode/ceres/ompl,ode/gradient/ompl"


def stack_rows(exe, study, stacks, runs, threads):
    """Runs `narrowgap compare` and prints its Markdown table."""
    with tempfile.TemporaryDirectory() as out:
        cmd = [exe, "compare", study, "--stacks", stacks, "--runs", str(runs), "--out", out,
               "--quiet", "--set", f"parameters.threads={threads}"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}{proc.stderr}")
        with open(os.path.join(out, "comparison.json")) as f:
            table = json.load(f)
        rows = []
        for stack in table["stacks"]:
            label = stack["stack"]
            folder = os.path.join(out, label.replace("/", "-"))
            results = []
            for seed_dir in sorted(os.listdir(folder)):
                with open(os.path.join(folder, seed_dir, "result.json")) as f:
                    results.append(json.load(f))
            rows.append((label, stack, results))

    med = lambda v: statistics.median(v) if v else float("nan")  # noqa: E731
    print("| stack | success | planning time s, median [min, max] | IK solves | distance queries | stages (median s) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for label, stack, results in rows:
        planning = [r["timing"]["total"] for r in results]
        stages, counts = {}, {}
        for r in results:
            for name, seconds in r["timing"].items():
                if name != "total":
                    stages.setdefault(name, []).append(seconds)
            for key, value in r.get("counts", {}).items():
                counts.setdefault(key, []).append(value)
        stage_text = ", ".join(f"{k} {med(v):.3f}" for k, v in stages.items())
        print(f"| {label} | {stack['successes']}/{stack['runs']} | {med(planning):.3f} [{min(planning):.3f}, "
              f"{max(planning):.3f}] | {med(counts.get('ik_solves', [])):.0f} | "
              f"{med(counts.get('distance_queries', [])):.0f} | {stage_text} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--stacks", default=FOUR)
    parser.add_argument("--study", default=os.path.join(ROOT, "configs", "studies", "engine_bay_pipes.yaml"))
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--build", default=None)
    args = parser.parse_args()
    exe = narrowgap_binary(args.build)
    print(f"{os.path.relpath(args.study, ROOT)}, {args.runs} seeds per stack, {args.threads} thread(s)")
    print(f"machine: {machine()}\n")
    stack_rows(exe, args.study, args.stacks, args.runs, args.threads)


if __name__ == "__main__":
    main()
