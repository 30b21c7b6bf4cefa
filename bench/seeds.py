#!/usr/bin/env python3
"""How often each study gets its expected verdict over seeds: every shipped
study (configs/studies/*.yaml, expected success) and every test-set study
(configs/tests/*.yaml, expected verdict from configs/tests/expected.yaml),
seeds 1..N at the study's own parameters (the paper's), runs in parallel;
writes docs/validation.md: per study the expected verdict, the seeds tried,
how many runs matched it, the sphere path length min/median/max, the median
planning time, and the distinct reasons of the runs that did not match.

    python3 bench/seeds.py [--seeds 20] [--studies GLOB] [--jobs 2] [--threads 1]
                           [--binary build/bin/narrowgap] [--out docs/validation.md] [--set KEY=VALUE ...]
                           [--note TEXT]

--studies may be given several times; paths are relative to the repository's
root. The sphere path length is result.json's sphere_path.length, else the
length of its sphere_path.waypoints, else blank.
"""
import argparse
import concurrent.futures
import glob
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

from common import ROOT, machine, narrowgap_binary

DEFAULT_GLOBS = ["configs/studies/*.yaml", "configs/tests/*.yaml"]
EXPECTED_FILE = os.path.join(ROOT, "configs", "tests", "expected.yaml")


def read_expected(path=EXPECTED_FILE):
    """configs/tests/expected.yaml in the fixed layout make_test_studies.py writes."""
    expected, current = {}, None
    if not os.path.exists(path):
        return expected
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("  ") and not line.startswith("   ") and line.endswith(".yaml:"):
                current = line.strip()[:-1]
                expected[current] = {}
            elif current and line.startswith("    ") and ":" in line:
                key, value = line.strip().split(":", 1)
                expected[current][key] = value.strip().strip('"')
    return expected


def expected_for(study_path, expected):
    rel = os.path.relpath(study_path, ROOT)
    if os.path.dirname(rel) == os.path.join("configs", "tests"):
        entry = expected.get(os.path.basename(rel))
        return entry.get("expected", "?") if entry else "?"
    return "success"  # the shipped studies are planned into their gaps (docs/studies.md)


def path_length(result):
    sp = result.get("sphere_path")
    if not isinstance(sp, dict):
        return None
    if isinstance(sp.get("length"), (int, float)):
        return float(sp["length"])
    pts = sp.get("waypoints") or []
    if len(pts) >= 2:
        return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
    return None


def run_one(exe, study, seed, threads, sets):
    with tempfile.TemporaryDirectory(prefix="narrowgap-seeds-") as out:
        cmd = [exe, "run", study, "--out", out, "--quiet", "--set", f"parameters.seed={seed}",
               "--set", f"parameters.threads={threads}"]
        for s in sets:
            cmd += ["--set", s]
        start = time.monotonic()
        proc = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.monotonic() - start
        result = {}
        try:
            with open(os.path.join(out, "result.json")) as f:
                result = json.load(f)
        except (OSError, ValueError):
            pass
    status = result.get("status") or {2: "bad_input", 1: "error"}.get(proc.returncode, f"exit {proc.returncode}")
    reason = result.get("reason", "")
    if not result:
        reason = (proc.stderr.strip().splitlines() or [f"exit status {proc.returncode}"])[-1]
    timing = result.get("timing", {}).get("total")
    return {"seed": seed, "exit": proc.returncode, "status": status, "reason": reason,
            "length": path_length(result), "time": timing if isinstance(timing, (int, float)) else wall}


def fmt(v, digits=0):
    return "" if v is None else f"{v:.{digits}f}"


def md_cell(text):
    return text.replace("|", "\\|").replace("\n", " ")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=20, help="seeds 1..N (default 20)")
    parser.add_argument("--studies", action="append", default=None, metavar="GLOB",
                        help="study files, relative to the repository (default: the shipped and the test-set ones)")
    parser.add_argument("--jobs", type=int, default=2, help="runs at once (default 2)")
    parser.add_argument("--threads", type=int, default=1, help="parameters.threads of each run (default 1)")
    parser.add_argument("--binary", default=None, help="narrowgap executable (default build/bin/narrowgap)")
    parser.add_argument("--build", default=None, help="build folder holding bin/narrowgap, if --binary is not given")
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "validation.md"))
    parser.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE",
                        help="extra override for every run")
    parser.add_argument("--note", default="", help="a line for the page's header, e.g. which build the binary is")
    args = parser.parse_args()
    exe = args.binary or narrowgap_binary(args.build)
    if not os.path.exists(exe):
        raise SystemExit(f"{exe} not found")

    studies = []
    for pattern in args.studies or DEFAULT_GLOBS:
        matched = sorted(glob.glob(pattern if os.path.isabs(pattern) else os.path.join(ROOT, pattern)))
        studies += [s for s in matched if os.path.basename(s) != "expected.yaml" and s not in studies]
    if not studies:
        raise SystemExit("no study matched")
    expected = read_expected()
    binary_time = time.strftime("%Y-%m-%d %H:%M", time.gmtime(os.path.getmtime(exe)))

    jobs = [(s, seed) for s in studies for seed in range(1, args.seeds + 1)]
    print(f"{len(studies)} studies x {args.seeds} seeds = {len(jobs)} runs, {args.jobs} at once, "
          f"{args.threads} thread(s) each", file=sys.stderr)
    runs = {s: [] for s in studies}
    started = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_one, exe, s, seed, args.threads, args.sets): s for s, seed in jobs}
        for done, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            s = futures[fut]
            r = fut.result()
            runs[s].append(r)
            print(f"[{done}/{len(jobs)}] {os.path.basename(s)} seed {r['seed']}: {r['status']}"
                  + (f" ({r['reason']})" if r["reason"] else ""), file=sys.stderr)
    elapsed = time.monotonic() - started

    rows = []
    for s in studies:
        rs = sorted(runs[s], key=lambda r: r["seed"])
        exp = expected_for(s, expected)
        matching = sum(1 for r in rs if r["status"] == exp)
        lengths = [r["length"] for r in rs if r["length"] is not None]
        times = [r["time"] for r in rs if r["time"] is not None]
        reasons = {}
        for r in rs:
            if r["status"] != exp:
                key = f"{r['status']}: {r['reason']}" if r["reason"] else r["status"]
                reasons.setdefault(key, []).append(r["seed"])
        reason_text = "; ".join(f"{k} (seed{'s' if len(v) > 1 else ''} {', '.join(map(str, v))})"
                                for k, v in reasons.items())
        length_text = (f"{min(lengths):.0f} / {statistics.median(lengths):.0f} / {max(lengths):.0f}"
                       if lengths else "")
        rows.append((os.path.relpath(s, ROOT), exp, str(len(rs)), f"{matching}/{len(rs)}", length_text,
                     fmt(statistics.median(times), 2) if times else "", reason_text))

    sets = "".join(f" --set {x}" for x in args.sets)
    lines = [
        "# Validation over seeds",
        "",
        "Written by `python3 bench/seeds.py` (do not edit by hand): every shipped study and every",
        "test-set study ([studies.md](studies.md), \"The test set\") planned with seeds 1 to "
        f"{args.seeds} at its own parameters (the paper's: θ step 5°, n1 = 10, n2 = 100), "
        f"{args.threads} thread{'s' if args.threads != 1 else ''} a run. A run *matches* when its status is the expected verdict (shipped "
        "studies: `success`; test set: `configs/tests/expected.yaml`). Sphere path length is "
        "`sphere_path.length` of result.json (mm), time is `timing.total` (s).",
        "",
        f"- binary: `{exe}` (modified {binary_time} UTC)" + (f"; {args.note}" if args.note else ""),
        f"- machine: {machine()}",
        f"- command: `python3 bench/seeds.py --seeds {args.seeds} --jobs {args.jobs} --threads {args.threads}"
        + "".join(f" --studies '{g}'" for g in (args.studies or [])) + f"{sets}`",
        f"- {len(jobs)} runs in {elapsed:.0f} s",
        "",
        "| study | expected | seeds | matching | sphere path (mm) min / median / max | time median (s) "
        "| runs not matching: status and reason |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        lines.append("| " + " | ".join(md_cell(c) for c in row) + " |")
    total = sum(int(r[3].split("/")[0]) for r in rows)
    lines += ["", f"{total} of {len(jobs)} runs matched their expected verdict.", ""]
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines[-len(rows) - 4:]))
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
