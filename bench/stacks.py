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


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--stacks", default=FOUR)
    parser.add_argument("--study", default=os.path.join(ROOT, "configs", "studies", "engine_bay_pipes.yaml"))
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--build", default=None)
    args = parser.parse_args()
    exe = narrowgap_binary(args.build)
    with tempfile.TemporaryDirectory() as out:
        cmd = [exe, "compare", args.study, "--stacks", args.stacks, "--runs", str(args.runs), "--out", out,
               "--quiet", "--set", f"parameters.threads={args.threads}"]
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
            planning = [r["timing"]["total"] for r in results]
            stages = {}
            for r in results:
                for stage, seconds in r["timing"].items():
                    if stage != "total":
                        stages.setdefault(stage, []).append(seconds)
            counts = {}
            for r in results:
                for key, value in r.get("counts", {}).items():
                    counts.setdefault(key, []).append(value)
            rows.append((label, stack, planning, stages, counts))

    print(f"{os.path.relpath(args.study, ROOT)}, {args.runs} seeds per stack, {args.threads} thread(s)")
    print(f"machine: {machine()}\n")
    print("| stack | success | planning time s, median [min, max] | IK solves | distance queries | stages (median s) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for label, stack, planning, stages, counts in rows:
        med = lambda v: statistics.median(v) if v else float("nan")  # noqa: E731
        stage_text = ", ".join(f"{k} {med(v):.3f}" for k, v in stages.items())
        ik = counts.get("ik_solves", [])
        dq = counts.get("distance_queries", [])
        print(f"| {label} | {stack['successes']}/{stack['runs']} | {med(planning):.3f} [{min(planning):.3f}, "
              f"{max(planning):.3f}] | {med(ik):.0f} | {med(dq):.0f} | {stage_text} |")


if __name__ == "__main__":
    main()
