#!/usr/bin/env python3
"""The speed target of the insertion planner: engine_bay_pipes at the paper's
parameters as shipped, N runs with 1 thread and with 2, the median time per
stage, the counts, and the peak resident size (/usr/bin/time -v).

    python3 bench/speed.py [--runs 5] [--study configs/studies/engine_bay_pipes.yaml] [--set KEY=VALUE ...]
"""
import argparse
import os
import statistics

from common import ROOT, machine, narrowgap_binary, run_study


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--study", default=os.path.join(ROOT, "configs", "studies", "engine_bay_pipes.yaml"))
    parser.add_argument("--build", default=None)
    parser.add_argument("--set", action="append", default=[], dest="sets")
    args = parser.parse_args()
    exe = narrowgap_binary(args.build)
    print(f"machine: {machine()}; study {os.path.relpath(args.study, ROOT)}; {args.runs} runs each")
    for threads in (1, 2):
        totals, peaks, stages, statuses, counts = [], [], {}, [], None
        for seed in range(1, args.runs + 1):
            _, result, peak = run_study(exe, args.study, args.sets + [f"parameters.threads={threads}",
                                                                     f"parameters.seed={seed}"], measure_memory=True)
            statuses.append(result["status"])
            totals.append(result["timing"]["total"])
            if peak is not None:
                peaks.append(peak)
            for stage, seconds in result["timing"].items():
                stages.setdefault(stage, []).append(seconds)
            counts = result.get("counts", counts)
        peak = f"peak RSS {max(peaks):.0f} MB" if peaks else "peak RSS not measured (install the time package)"
        print(f"\nthreads={threads}: median total {statistics.median(totals):.3f} s "
              f"(min {min(totals):.3f}, max {max(totals):.3f}); "
              f"success {statuses.count('success')}/{len(statuses)}; {peak}")
        for stage, values in stages.items():
            print(f"  {stage:18s} median {statistics.median(values):.3f} s")
        if counts:
            print(f"  counts (last run): {counts}")


if __name__ == "__main__":
    main()
