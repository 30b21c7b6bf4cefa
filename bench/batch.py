"""Throughput of `narrowgap batch`: 100 cases (the first 20 of the shipped
studies and the opening test set, in file order, 5 seeds each) run with
--jobs 1 and --jobs 2 (each case on one thread), each into a fresh folder;
cases per minute, the wall time, and whether the two batches agree
(batch.json minus times). With --write-doc it replaces the "Batch" section of
docs/performance.md.

    python3 bench/batch.py [--seeds 5] [--jobs 1,2] [--write-doc]
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import ROOT, machine, narrowgap_binary, replace_doc_section  # noqa: E402

DOC = os.path.join(ROOT, "docs", "performance.md")


def studies(count):
    files = sorted(glob.glob(os.path.join(ROOT, "configs", "studies", "*.yaml")))
    files += sorted(glob.glob(os.path.join(ROOT, "configs", "tests", "*_*.yaml")))
    return files[:count]


def without_times(batch):
    for c in batch["cases"]:
        c.pop("time_s", None)
    for s in batch["summary"]:
        s.pop("time_s", None)
    return batch


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--studies", type=int, default=20)
    ap.add_argument("--jobs", default="1,2")
    ap.add_argument("--build", default=None)
    ap.add_argument("--write-doc", action="store_true")
    args = ap.parse_args()
    exe = narrowgap_binary(args.build)
    files = studies(args.studies)
    cases = len(files) * args.seeds
    rows, tables = [], {}
    work = tempfile.mkdtemp(prefix="narrowgap-batch-")
    try:
        for jobs in [int(j) for j in args.jobs.split(",")]:
            out = os.path.join(work, f"jobs{jobs}")
            cmd = [exe, "batch", *files, "--seeds", str(args.seeds), "--jobs", str(jobs), "--threads", "1",
                   "--out", out, "--quiet"]
            start = time.perf_counter()
            proc = subprocess.run(cmd, capture_output=True, text=True)
            wall = time.perf_counter() - start
            if proc.returncode != 0:
                raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}{proc.stderr}")
            with open(os.path.join(out, "batch.json")) as f:
                batch = json.load(f)
            ok = sum(1 for c in batch["cases"] if c["status"] == "success")
            rows.append((jobs, wall, 60.0 * cases / wall, ok))
            tables[jobs] = without_times(batch)
            print(f"--jobs {jobs}: {cases} cases in {wall:.1f} s, {60.0 * cases / wall:.1f} cases a minute, "
                  f"{ok} success", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    agree = len({json.dumps(t, sort_keys=True) for t in tables.values()}) == 1
    print("the batches agree (batch.json minus times)" if agree else "the batches DIFFER")
    if not args.write_doc:
        return 0 if agree else 1
    lines = ["## Batch", "",
             f"`python3 bench/batch.py --seeds {args.seeds} --jobs {args.jobs}`: `narrowgap batch` of the shipped "
             f"studies and the opening test set ({len(files)} studies x {args.seeds} seeds = {cases} cases, each "
             "case on one thread, `--quiet`, a fresh folder each), measured on "
             f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} on {machine()}, Release build.", "",
             "| jobs | cases | wall s | cases a minute | success |", "| ---: | ---: | ---: | ---: | ---: |"]
    for jobs, wall, rate, ok in rows:
        lines.append(f"| {jobs} | {cases} | {wall:.1f} | {rate:.1f} | {ok} |")
    lines += ["", "The batches " + ("agree: the same batch.json minus times." if agree else "DIFFER."), ""]
    replace_doc_section(DOC, "Batch", "\n".join(lines))
    print("wrote the Batch section of docs/performance.md")
    return 0 if agree else 1


if __name__ == "__main__":
    sys.exit(main())
