"""Shared helpers of the benchmark scripts: find the Release binary, run a
study, read its result.json, describe the machine."""
import json
import os
import platform
import re
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def narrowgap_binary(build_dir=None):
    build_dir = build_dir or os.path.join(ROOT, "build")
    exe = os.path.join(build_dir, "bin", "narrowgap")
    if not os.path.exists(exe):
        raise SystemExit(f"{exe} not found: build Release first (scripts/setup, or cmake --build {build_dir})")
    return exe


def machine():
    cpu = platform.processor() or "unknown cpu"
    try:
        with open("/proc/cpuinfo") as f:
            names = re.findall(r"model name\s*:\s*(.*)", f.read())
            if names:
                cpu = f"{names[0]} ({len(names)} logical cores)"
    except OSError:
        pass
    return f"{cpu}, {platform.system()} {platform.release()}"


def run_study(exe, study, sets, measure_memory=False):
    """Runs `narrowgap run` and returns (exit status, result.json, peak RSS in MB or None)."""
    with tempfile.TemporaryDirectory() as out:
        cmd = [exe, "run", study, "--out", out, "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        peak = None
        if measure_memory and os.path.exists("/usr/bin/time"):
            proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True)
            m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr)
            peak = int(m.group(1)) / 1024.0 if m else None
        else:
            proc = subprocess.run(cmd, capture_output=True, text=True)
        result_file = os.path.join(out, "result.json")
        if not os.path.exists(result_file):
            raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}{proc.stderr}")
        with open(result_file) as f:
            return proc.returncode, json.load(f), peak


def mean_sd(values):
    if not values:
        return float("nan"), float("nan")
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def replace_doc_section(doc, title, block):
    """Replaces the section `## title` of the Markdown file `doc` (up to the next `## `) with `block`,
    or appends it when there is none."""
    with open(doc) as f:
        text = f.read()
    block = block.rstrip() + "\n"
    m = re.search(r"^## " + re.escape(title) + r"[ \t]*\n", text, flags=re.M)
    if m is None:
        text = text.rstrip() + "\n\n" + block
    else:
        nxt = re.search(r"^## ", text[m.end():], flags=re.M)
        end = m.end() + nxt.start() if nxt else len(text)
        text = text[:m.start()] + block + ("\n" + text[end:] if nxt else "")
    with open(doc, "w") as f:
        f.write(text)
