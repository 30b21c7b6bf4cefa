#!/usr/bin/env python3
"""Runs one study with the built narrowgap and checks its verdict against the
expected one (configs/tests/expected.yaml), for the ctest tests of
tests/studies/CMakeLists.txt. Python 3 standard library only.

    check_verdict.py --narrowgap BIN --study FILE --expected success|no_plan --out DIR [--set KEY=VALUE ...]

Passes when the exit status is the expected one (0 success, 3 no_plan) and
result.json's status says the same; an expected no_plan must also give a
reason. Prints one line: the study, expected, got (status and exit status) and
the reason from result.json, then the run's own output when it failed.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

EXIT_OF = {"success": 0, "no_plan": 3}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--narrowgap", required=True, help="the narrowgap executable")
    parser.add_argument("--study", required=True)
    parser.add_argument("--expected", required=True, choices=sorted(EXIT_OF))
    parser.add_argument("--out", required=True, help="result folder under the build tree (removed first)")
    parser.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE")
    args = parser.parse_args()

    name = os.path.splitext(os.path.basename(args.study))[0]
    cmd = [args.narrowgap, "run", args.study, "--out", args.out, "--quiet"]
    for s in args.sets:
        cmd += ["--set", s]
    result_file = os.path.join(args.out, "result.json")
    # The test's own scratch folder, removed whole: a run that writes nothing
    # must not be judged by an old result, and narrowgap refuses a folder
    # holding a result it did not write whole (issue 13).
    shutil.rmtree(args.out, ignore_errors=True)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    result = {}
    if os.path.exists(result_file):
        try:
            with open(result_file) as f:
                result = json.load(f)
        except (OSError, ValueError) as e:
            result = {"status": "unreadable", "reason": f"result.json: {e}"}
    status = result.get("status", "none")
    reason = result.get("reason") or ("" if status == "success" else "(no reason given)")
    if proc.returncode not in (0, 3) and not result:
        reason = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]

    problems = []
    if proc.returncode != EXIT_OF[args.expected]:
        problems.append(f"exit status {proc.returncode}, expected {EXIT_OF[args.expected]}")
    if status != args.expected:
        problems.append(f"result.json status {status!r}")
    if args.expected == "no_plan" and status == "no_plan" and not result.get("reason"):
        problems.append("no reason in result.json")
    if args.expected == "success" and status == "success" and result.get("inside_gap") is False:
        problems.append("success but inside_gap is false")

    verdict = "ok" if not problems else "FAIL"
    timing = result.get("timing", {}).get("total")
    timing = f", {timing:.2f} s" if isinstance(timing, (int, float)) else ""
    print(f"{verdict}: {name}: expected {args.expected}, got {status} (exit {proc.returncode}{timing})"
          + (f": {reason}" if reason else ""))
    if problems:
        print("  " + "; ".join(problems))
        print("  command: " + " ".join(cmd))
        if proc.stdout.strip():
            print(proc.stdout.rstrip())
        if proc.stderr.strip():
            print(proc.stderr.rstrip(), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
