#!/usr/bin/env python3
"""Reproduces the paper's Table 1 for narrowgap: each of the two experiments'
studies planned with 5 seeds at the paper's parameters (n1 = 10, n2 = 100,
theta_step = 5 deg), successful plans k/5 and planning time mean +- sd,
next to the paper's figures.

    python3 bench/table1.py [--runs 5] [--threads 1] [--build build]
"""
import argparse
import os

from common import ROOT, machine, mean_sd, narrowgap_binary, run_study

PAPER = {"engine_bay_pipes": ("EXP 1 (XC90)", "5/5", "302.2 ± 8.6"),
         "compression_fitting": ("EXP 2", "5/5", "280.6 ± 5.2")}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--threads", type=int, default=1, help="the paper ran on one core")
    parser.add_argument("--build", default=None)
    args = parser.parse_args()
    exe = narrowgap_binary(args.build)
    rows = []
    for name, (label, paper_ok, paper_time) in PAPER.items():
        study = os.path.join(ROOT, "configs", "studies", name + ".yaml")
        ok, times = 0, []
        for seed in range(1, args.runs + 1):
            status, result, _ = run_study(exe, study, [f"parameters.seed={seed}", f"parameters.threads={args.threads}"])
            ok += 1 if result["status"] == "success" else 0
            times.append(result["timing"]["total"])
        mean, sd = mean_sd(times)
        rows.append((label, name, f"{ok}/{args.runs}", f"{mean:.2f} ± {sd:.2f}", paper_ok, paper_time))
    print(f"Table 1, reproduced ({args.runs} seeds, {args.threads} thread(s), n1 = 10, n2 = 100, theta_step = 5 deg)")
    print(f"machine: {machine()}\n")
    print("| Scenario | study | narrowgap: successful plans | narrowgap: planning time (s) "
          "| paper: successful plans | paper: planning time (s) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
