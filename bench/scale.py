#!/usr/bin/env python3
"""Big scenes: engine_bay_pipes with every obstacle turned into a closed
triangle mesh and each triangle split k x k, run on each collision backend.

Every obstacle of the study's scene becomes one binary STL in world
coordinates (a box 12 triangles, a cylinder 64 segments, a sphere 32 x 16, a
mesh read from its file, scaled and posed), each triangle then split into
k x k (the points on a shared edge computed from the same two vertices in the
same order on both sides, so the mesh stays closed). Each mesh is checked
closed and consistently oriented (every directed edge exactly once and its
reverse exactly once, vertices welded by their float32 value, no degenerate
triangle) with outward normals (positive volume, the same for every k). The
study is the original with only `scene` replaced; each variant runs
`narrowgap run STUDY --out DIR --set parameters.threads=1
--set stack.collision.plugin=BACKEND` under `/usr/bin/time -v`, N times (the
summary's last line gives the time to write the result folder), and the
medians are printed as a Markdown table (`--write-doc` also puts it in the
"Big scenes" section of docs/performance.md). The shipped study is run once
per backend too, for its plan (`--no-reference` skips it).

    python3 bench/scale.py [--k 1,3,5,10] [--backends fcl,ode] [--runs 3] [--runs-ode N]
                           [--max-triangles-ode 50000] [--keep DIR] [--write-doc] [--no-reference]
                           [--set KEY=VALUE ...]

Needs python3-yaml (Debian package) and /usr/bin/time (package time) for the
peak memory. Run as root, it drops the machine's page cache before each cold
run (`/proc/sys/vm/drop_caches`: every process's cached files, not only
ours, are read from disk again afterwards); as another user it only syncs.
"""
import argparse
import datetime
import math
import os
import re
import shlex
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import textwrap
import time

from common import ROOT, machine, narrowgap_binary, replace_doc_section

sys.path.insert(0, os.path.join(ROOT, "configs", "scenes", "tools"))
from check_scene import rpy_matrix  # noqa: E402  (the scene checker's rotation, as framework/model's rpy.cpp)

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.exit("bench/scale.py needs PyYAML: apt-get install python3-yaml")

CYLINDER_SEGMENTS = 64
SPHERE_SEGMENTS = 32  # around the axis
SPHERE_RINGS = 16  # latitude bands, pole to pole
DOC = os.path.join(ROOT, "docs", "performance.md")
SECTION = "## Big scenes"


# --- geometry ------------------------------------------------------------------------------------------

def transform(vertices, pose):
    pose = pose or {}
    t = pose.get("position", [0, 0, 0])
    R = rpy_matrix(pose.get("rpy", [0, 0, 0]))  # R = Rz(yaw) Ry(pitch) Rx(roll), as rpy.cpp
    return [tuple(R[i][0] * x + R[i][1] * y + R[i][2] * z + t[i] for i in range(3)) for x, y, z in vertices]


def box_mesh(size):
    hx, hy, hz = (s / 2.0 for s in size)
    v = [((hx if i & 1 else -hx), (hy if i & 2 else -hy), (hz if i & 4 else -hz)) for i in range(8)]
    faces = ((0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6))  # CCW from outside
    tris = []
    for a, b, c, d in faces:
        tris += [(a, b, c), (a, c, d)]
    return v, tris


def cylinder_mesh(radius, length, n=CYLINDER_SEGMENTS):
    h = length / 2.0
    ring = [(radius * math.cos(2 * math.pi * i / n), radius * math.sin(2 * math.pi * i / n)) for i in range(n)]
    v = [(x, y, -h) for x, y in ring] + [(x, y, h) for x, y in ring] + [(0.0, 0.0, -h), (0.0, 0.0, h)]
    bc, tc = 2 * n, 2 * n + 1
    tris = []
    for i in range(n):
        j = (i + 1) % n
        tris += [(i, j, n + j), (i, n + j, n + i), (tc, n + i, n + j), (bc, j, i)]
    return v, tris


def sphere_mesh(radius, half_length=0.0, n=SPHERE_SEGMENTS, rings=SPHERE_RINGS):
    """A UV sphere; with half_length > 0 a capsule along z (the equator ring doubled, a band between)."""
    levels = []  # (z, ring radius) of each ring from the north pole down
    for j in range(1, rings):
        phi = math.pi * j / rings
        if half_length > 0 and 2 * j == rings:
            levels += [(half_length, radius), (-half_length, radius)]
        else:
            shift = half_length if 2 * j < rings else -half_length
            levels.append((radius * math.cos(phi) + shift, radius * math.sin(phi)))
    v = [(0.0, 0.0, radius + half_length), (0.0, 0.0, -radius - half_length)]
    for z, rho in levels:
        v += [(rho * math.cos(2 * math.pi * i / n), rho * math.sin(2 * math.pi * i / n), z) for i in range(n)]
    north, south = 0, 1
    ring = lambda r, i: 2 + r * n + i % n  # noqa: E731
    tris = []
    for i in range(n):
        tris.append((north, ring(0, i), ring(0, i + 1)))
        for r in range(len(levels) - 1):
            a, b, c, d = ring(r, i), ring(r, i + 1), ring(r + 1, i + 1), ring(r + 1, i)
            tris += [(a, d, c), (a, c, b)]
        last = len(levels) - 1
        tris.append((ring(last, i), south, ring(last, i + 1)))
    return v, tris


def read_stl(path):
    """Triangles of an STL file (binary or ASCII) as lists of 3 float32-exact points."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        n = struct.unpack_from("<I", data, 80)[0]
        if len(data) == 84 + 50 * n or (len(data) > 84 + 50 * n and not data.startswith(b"solid")):
            return [[struct.unpack_from("<3f", data, 84 + 50 * t + 12 + 12 * i) for i in range(3)] for t in range(n)]
    if not data.lstrip().startswith(b"solid"):
        raise SystemExit(f"{path}: not an STL file")
    points = [tuple(float(c) for c in m.groups())
              for m in re.finditer(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)]
    if len(points) % 3:
        raise SystemExit(f"{path}: ASCII STL with {len(points)} vertices, not a multiple of 3")
    return [points[i:i + 3] for i in range(0, len(points), 3)]


def mesh_file_mesh(path, scale):
    if not path.lower().endswith(".stl"):
        raise SystemExit(f"{path}: bench/scale.py reads STL mesh obstacles only")
    ids, v, tris = {}, [], []
    for tri in read_stl(path):
        t = []
        for p in tri:  # weld by the file's exact value
            if p not in ids:
                ids[p] = len(v)
                v.append(tuple(c * scale for c in p))
            t.append(ids[p])
        if len(set(t)) == 3:
            tris.append(tuple(t))
    return v, tris


def obstacle_mesh(obstacle, base_dir):
    shape = obstacle["shape"]
    if shape == "box":
        v, tris = box_mesh(obstacle["size"])
    elif shape == "cylinder":
        v, tris = cylinder_mesh(obstacle["radius"], obstacle["length"])
    elif shape == "sphere":
        v, tris = sphere_mesh(obstacle["radius"])
    elif shape == "capsule":
        v, tris = sphere_mesh(obstacle["radius"], obstacle["length"] / 2.0)
    elif shape == "mesh":
        v, tris = mesh_file_mesh(os.path.join(base_dir, obstacle["file"]), float(obstacle.get("scale", 1.0)))
    else:
        raise SystemExit(f"obstacle {obstacle.get('name')}: unknown shape {shape}")
    return transform(v, obstacle.get("pose")), tris


def subdivide(vertices, tris, k):
    """Each triangle into k x k; a point on an edge is computed from its lower-index end, so both sides share it."""
    if k == 1:
        return list(vertices), list(tris)
    v = list(vertices)
    edge_points = {}

    def edge_point(a, b, s):  # the point s/k of the way from a to b
        if s == 0:
            return a
        if s == k:
            return b
        if a > b:
            a, b, s = b, a, k - s
        key = (a, b, s)
        idx = edge_points.get(key)
        if idx is None:
            pa, pb = v[a], v[b]
            f = s / k
            idx = len(v)
            v.append((pa[0] + (pb[0] - pa[0]) * f, pa[1] + (pb[1] - pa[1]) * f, pa[2] + (pb[2] - pa[2]) * f))
            edge_points[key] = idx
        return idx

    out = []
    for a, b, c in tris:
        pa, pb, pc = v[a], v[b], v[c]
        grid = {}
        for i in range(k + 1):  # weight i on b, j on c
            for j in range(k + 1 - i):
                if j == 0:
                    grid[i, j] = edge_point(a, b, i)
                elif i == 0:
                    grid[i, j] = edge_point(a, c, j)
                elif i + j == k:
                    grid[i, j] = edge_point(b, c, j)
                else:
                    w = k - i - j
                    v.append(tuple((w * pa[d] + i * pb[d] + j * pc[d]) / k for d in range(3)))
                    grid[i, j] = len(v) - 1
        for i in range(k):
            for j in range(k - i):
                out.append((grid[i, j], grid[i + 1, j], grid[i, j + 1]))
                if i + j < k - 1:
                    out.append((grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]))
    return v, out


def write_stl(path, name, vertices, tris):
    with open(path, "wb") as f:
        f.write(f"narrowgap bench/scale.py {name}".encode()[:80].ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        chunk = []
        for a, b, c in tris:
            pa, pb, pc = vertices[a], vertices[b], vertices[c]
            u = (pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2])
            w = (pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2])
            nx, ny, nz = u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]
            norm = math.sqrt(nx * nx + ny * ny + nz * nz) or 1.0
            chunk.append(struct.pack("<12fH", nx / norm, ny / norm, nz / norm, *pa, *pb, *pc, 0))
            if len(chunk) >= 65536:
                f.write(b"".join(chunk))
                chunk = []
        f.write(b"".join(chunk))


def check_closed(path):
    """Reads a binary STL back, welds vertices by their exact float32 value, and checks it is a closed,
    consistently oriented surface; returns (triangles, signed volume in mm^3)."""
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    if len(data) != 84 + 50 * n:
        raise SystemExit(f"{path}: {len(data)} bytes, not a binary STL of {n} triangles")
    ids, points, directed = {}, [], set()
    o0 = struct.unpack_from("<3f", data, 84 + 12)  # volume about the first vertex: less cancellation
    volume = 0.0
    for t in range(n):
        o = 84 + 50 * t + 12
        tri = []
        for i in range(3):
            key = data[o + 12 * i:o + 12 * i + 12]
            idx = ids.get(key)
            if idx is None:
                idx = ids[key] = len(points)
                points.append(struct.unpack("<3f", key))
            tri.append(idx)
        a, b, c = tri
        if a == b or b == c or a == c:
            raise SystemExit(f"{path}: triangle {t} is degenerate after welding (vertices {tri})")
        for e in ((a << 32) | b, (b << 32) | c, (c << 32) | a):
            if e in directed:
                raise SystemExit(f"{path}: directed edge {e >> 32}->{e & 0xffffffff} in two triangles "
                                 f"(the second is {t}): not closed or not consistently oriented")
            directed.add(e)
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = (tuple(p[d] - o0[d] for d in range(3)) for p in
                                                    (points[a], points[b], points[c]))
        volume += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6.0
    for e in directed:
        if (((e & 0xffffffff) << 32) | (e >> 32)) not in directed:
            raise SystemExit(f"{path}: edge {e >> 32}->{e & 0xffffffff} has no opposite: the mesh has a hole "
                             "(or a T-junction, or an inconsistently oriented triangle)")
    return n, volume


# --- the variants ---------------------------------------------------------------------------------------

def load_study(study_path):
    with open(study_path) as f:
        study = yaml.safe_load(f)
    study_dir = os.path.dirname(os.path.abspath(study_path))
    scene = study["scene"]
    if "file" in scene:
        scene_path = os.path.join(study_dir, scene["file"])
        with open(scene_path) as f:
            scene = yaml.safe_load(f)
        base_dir = os.path.dirname(os.path.abspath(scene_path))
    else:
        base_dir = study_dir
    return study, scene["obstacles"], base_dir, study_dir


def make_variant(study, obstacles, base_dir, study_dir, k, folder, volumes):
    """Writes folder/<obstacle>.stl, folder/scene.yaml and folder/study.yaml; returns (study path, triangles)."""
    os.makedirs(folder, exist_ok=True)
    scene_obstacles, total = [], 0
    for obstacle in obstacles:
        name = obstacle["name"]
        v, tris = subdivide(*obstacle_mesh(obstacle, base_dir), k)
        stl = os.path.join(folder, f"{name}.stl")
        write_stl(stl, name, v, tris)
        n, volume = check_closed(stl)
        if volume <= 0:
            raise SystemExit(f"{stl}: volume {volume:.6g} mm^3, not positive: the normals point inward")
        if k == 1:
            volumes[name] = volume
        elif name in volumes and abs(volume - volumes[name]) > 1e-4 * abs(volumes[name]):
            raise SystemExit(f"{stl}: volume {volume:.6g} mm^3, the k=1 mesh's is {volumes[name]:.6g}")
        total += n
        scene_obstacles.append({"name": name, "shape": "mesh", "file": os.path.abspath(stl)})
    scene_path = os.path.join(folder, "scene.yaml")
    with open(scene_path, "w") as f:
        f.write(f"# bench/scale.py: every obstacle of the original scene as a closed mesh, k = {k}, "
                f"{total} triangles, world coordinates\n")
        yaml.safe_dump({"obstacles": scene_obstacles}, f, sort_keys=False)
    variant = dict(study)
    variant["scene"] = {"file": os.path.abspath(scene_path)}
    model = (variant.get("manikin") or {}).get("model")
    if isinstance(model, str) and model != "default" and not os.path.isabs(model):
        variant["manikin"] = dict(variant["manikin"], model=os.path.join(study_dir, model))
    study_path = os.path.join(folder, "study.yaml")
    with open(study_path, "w") as f:
        yaml.safe_dump(variant, f, sort_keys=False)
    return study_path, total


# --- running --------------------------------------------------------------------------------------------

def settle(drop):
    """Before each run: the files of the runs before it (result folders, cache files of hundreds of MB)
    written back, and before a cold run also dropped from the page cache when we may (root), so that it
    does not pay for its predecessors' writeback. A warm run keeps the cache file it reads in memory,
    as the second run of a scene finds it."""
    os.sync()
    if not drop:
        return
    try:
        with open("/proc/sys/vm/drop_caches", "w") as f:
            f.write("3\n")
    except OSError:
        pass


def run_once(exe, study_path, out, backend, sets, cache="off"):
    """One `narrowgap run`; `cache` is NARROWGAP_CACHE for it (the fcl backend's cache of mesh trees)."""
    import json
    if os.path.exists(out):
        shutil.rmtree(out)
    env = dict(os.environ, NARROWGAP_CACHE=cache)
    cmd = [exe, "run", study_path, "--out", out, "--set", "parameters.threads=1",
           "--set", f"stack.collision.plugin={backend}"]
    for s in sets:
        cmd += ["--set", s]
    start = time.perf_counter()
    proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - start
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr)
    written = re.search(r"^result +.* \(written in ([0-9.]+) s\)$", proc.stdout, re.MULTILINE)
    result_file = os.path.join(out, "result.json")
    if not m or not written or not os.path.exists(result_file):
        raise SystemExit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout}{proc.stderr}")
    with open(result_file) as f:
        result = json.load(f)
    size = lambda name: os.path.getsize(os.path.join(out, name)) / 1e6 if os.path.exists(os.path.join(out, name)) \
        else float("nan")  # noqa: E731
    return {"wall": wall, "peak": int(m.group(1)) / 1024.0, "result": result, "write": float(written.group(1)),
            "report": size("report.html"), "glb": size("result.glb")}


def plan_of(result):
    """What identifies the plan, to compare variants: status, θ, sphere path length, depth."""
    sp = result.get("sphere_path") or {}
    fmt = lambda x, d: "-" if x is None else f"{x:.{d}f}"  # noqa: E731
    text = (f"{result['status']}, θ {fmt(result.get('best_theta'), 0)}, sphere path "
            f"{fmt(sp.get('length'), 1)} mm, depth {fmt(result.get('insertion_depth'), 1)} mm, "
            f"min distance {fmt(result.get('min_signed_distance'), 2)} mm")
    if result["status"] != "success" and result.get("reason"):
        text += f"; reason: {result['reason']}"
    return text


def summarize(runs):
    med = lambda xs: statistics.median(xs)  # noqa: E731
    timings = [r["result"].get("timing", {}) for r in runs]
    stages = []
    for t in timings:
        stages += [s for s in t if s not in stages]
    stage = {s: med([t[s] for t in timings if s in t]) for s in stages}
    total = stage.get("total", float("nan"))
    wall = med([r["wall"] for r in runs])
    statuses = [r["result"]["status"] for r in runs]
    status = ", ".join(f"{s} {statuses.count(s)}/{len(statuses)}" for s in dict.fromkeys(statuses))
    return {"planning": total, "setup": stage.get("setup", float("nan")),
            "sphere": stage.get("sphere_path", float("nan")), "wall": wall,
            "writing": med([r["write"] for r in runs]),
            "rest": med([r["wall"] - r["result"]["timing"]["total"] - r["write"] for r in runs]),
            "peak": med([r["peak"] for r in runs]), "report": med([r["report"] for r in runs]),
            "glb": med([r["glb"] for r in runs]), "status": status, "stages": stage,
            "plans": list(dict.fromkeys(plan_of(r["result"]) for r in runs)), "runs": len(runs)}


# --- output ---------------------------------------------------------------------------------------------

def table(rows):
    lines = ["| backend | triangles | planning s | of which setup s | sphere path s | whole process s "
             "| writing s | start-up, reading s | peak MiB | report.html MB | result.glb MB | status |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for backend, tris, s in rows:
        if s is None:
            lines.append(f"| {backend} | {tris:,} | skipped (over --max-triangles-ode) | | | | | | | | | |")
            continue
        lines.append(f"| {backend} | {tris:,} | {s['planning']:.2f} | {s['setup']:.2f} | {s['sphere']:.2f} "
                     f"| {s['wall']:.2f} | {s['writing']:.2f} | {s['rest']:.2f} | {s['peak']:,.0f} | {s['report']:.1f} "
                     f"| {s['glb']:.1f} | {s['status']} |")
    return lines


STAGE_ORDER = ["setup", "sphere_path", "trace", "sampling", "insertion", "improvement", "angle_search_wall"]


def stage_table(rows):
    stages = []
    for _, _, s in rows:
        if s:
            stages += [st for st in s["stages"] if st not in stages and st != "total"]
    stages.sort(key=lambda st: (STAGE_ORDER.index(st) if st in STAGE_ORDER else len(STAGE_ORDER), st))
    lines = ["| backend | triangles | " + " | ".join(stages) + " |",
             "| --- | ---: |" + " ---: |" * len(stages)]
    for backend, tris, s in rows:
        if s:
            cells = [f"{s['stages'][st]:.3f}" if st in s["stages"] else "-" for st in stages]
            lines.append(f"| {backend} | {tris:,} | " + " | ".join(cells) + " |")
    return lines


def percent(part, whole):
    share = 100 * part / whole
    return f"{share:.1f} %" if share < 10 else f"{share:.0f} %"


def interpretation(rows):
    lines = []
    fcl = {t: s for b, t, s in rows if b == "fcl" and s}
    for backend in dict.fromkeys(b for b, _, _ in rows):
        measured = [(t, s) for b, t, s in rows if b == backend and s]
        if not measured:
            continue
        (t0, s0), (t1, s1) = measured[0], measured[-1]
        text = f"- {backend}: "
        if len(measured) > 1:
            text += (f"from {t0:,} to {t1:,} triangles ({t1 / t0:.0f}x) planning goes from {s0['planning']:.2f} s "
                     f"to {s1['planning']:.2f} s ({s1['planning'] / s0['planning']:.1f}x) and the whole process "
                     f"from {s0['wall']:.2f} s to {s1['wall']:.2f} s ({s1['wall'] / s0['wall']:.1f}x). ")
        for t, s in ([measured[0], measured[-1]] if len(measured) > 1 else measured):
            text += (f"At {t:,} triangles setup is {percent(s['setup'], s['planning'])} of planning, "
                     f"writing the result folder {percent(s['writing'], s['wall'])} of the whole process "
                     f"({s['writing']:.2f} s), peak memory "
                     f"{s['peak']:,.0f} MiB, report.html + result.glb {s['report'] + s['glb']:.1f} MB. ")
        if backend != "fcl":
            for t, s in measured:
                if t in fcl:
                    text += (f"At {t:,} triangles its planning takes {s['planning'] / fcl[t]['planning']:.1f}x "
                             f"fcl's, its whole process {s['wall'] / fcl[t]['wall']:.1f}x. ")
        lines.append(text.rstrip())
    return lines


def section(rows, references, args, command, exe):
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    runs = {}
    for b, _, s in rows:
        if s:
            runs.setdefault(b, set()).add(s["runs"])
    runs = ", ".join(f"{'/'.join(str(n) for n in sorted(ns))} on {b}" for b, ns in runs.items())
    out = [SECTION, "",
           f"`{command}`: `{os.path.relpath(args.study, ROOT)}` with every obstacle turned into a closed "
           f"triangle mesh (a box 12 triangles, a cylinder {CYLINDER_SEGMENTS} segments, a sphere "
           f"{SPHERE_SEGMENTS} x {SPHERE_RINGS}, the mesh from its file) and each triangle split k x k "
           f"(k = {', '.join(str(k) for k in args.k)}), each mesh checked closed, consistently oriented and "
           "outward; one thread, the study's stack with the collision plugin named, the rest as shipped. "
           f"Median of the runs of each row ({runs}). Measured on {now} on {machine()}, "
           f"load average {load:.1f} at the end, Release build `{os.path.relpath(exe, ROOT)}`.",
           "",
           "Planning is `result.json`'s `timing.total`; setup (`timing.setup`: the manikin, the scene geometry and "
           "the plugins, the collision backend's BVHs or trimesh data among them; the study and its mesh files are "
           "read before it) and the sphere path are part of it. The whole process is the wall time of `narrowgap run`. Writing is the time to write the result "
           "folder, as the run's summary gives it (`result DIR (written in ... s)`): it asks the collision "
           "backend for the returned motion's distances again (trajectory.csv, result.json, the report's "
           "clearances) and draws the report's scene. Start-up, reading is the rest of the whole process: "
           "the process starting, reading the study and loading its meshes, and ending. Peak is the maximum resident set size from "
           "`/usr/bin/time -v`; MB are 10^6 bytes. The fcl rows run with an empty cache of mesh trees "
           "(`NARROWGAP_CACHE`, docs/collision_fcl.md): each builds its trees and writes them for the next run (on a thread of its own, while it plans); "
           "before every run the page cache is written back, and before a cold one, as root, dropped "
           "(`/proc/sys/vm/drop_caches`), so that it does not pay for the writeback of the files the runs before it "
           "wrote (a warm run finds its cache file in memory, as the second run of a scene does); "
           "the rows marked warm cache read the files a run before them wrote. Transparent huge pages: "
           f"{huge_pages()} (narrowgap asks glibc for them where the kernel gives them on request; "
           "`NARROWGAP_HUGEPAGES=0` turns that off, README \"Performance\").",
           ""]
    out += table(rows)
    out += ["", "Stages (`result.json`'s `timing`, medians, s):", ""]
    out += stage_table(rows)
    out += ["", "Plans (each distinct one among the runs of a row; the first line of a backend is the shipped "
            "scene, its primitives as they are, one run):", ""]
    for backend, plan in references:
        out.append(f"- {backend}, shipped scene: {plan}")
    for backend, tris, s in rows:
        if s:
            for p in s["plans"]:
                out.append(f"- {backend}, {tris:,} triangles: {p}")
    out += ["", "Read from the table:", ""]
    out += interpretation(rows)
    return wrap(out)


def huge_pages():
    """The kernel's transparent huge page policy, as /sys shows it ("always [madvise] never")."""
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            return f"`{f.read().strip()}`"
    except OSError:
        return "unknown"


def wrap(lines, width=78):
    """Wraps the prose (not the tables) as the rest of docs/performance.md is."""
    out = []
    for line in lines:
        if line.startswith("|") or line.startswith("#") or len(line) <= width:
            out.append(line)
        elif line.startswith("- "):
            out += textwrap.wrap(line, width, subsequent_indent="  ", break_on_hyphens=False, break_long_words=False)
        else:
            out += textwrap.wrap(line, width, break_on_hyphens=False, break_long_words=False)
    return out


def write_doc(lines):
    replace_doc_section(DOC, "Big scenes", "\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--study", default=os.path.join(ROOT, "configs", "studies", "engine_bay_pipes.yaml"))
    parser.add_argument("--k", default="1,3,5,10", help="the splits, comma separated (default 1,3,5,10)")
    parser.add_argument("--backends", default="fcl", help="collision plugins, comma separated: fcl, ode")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--runs-ode", type=int, default=None, help="runs of the ode rows (default --runs)")
    parser.add_argument("--max-triangles-ode", type=int, default=50000,
                        help="skip ode variants with more triangles (default 50000: ode takes minutes at 1M)")
    parser.add_argument("--keep", metavar="DIR", help="make the variants in DIR and keep them (default a temp dir)")
    parser.add_argument("--build", default=None)
    parser.add_argument("--write-doc", action="store_true", help="replace the Big scenes section of "
                                                                 "docs/performance.md")
    parser.add_argument("--no-reference", action="store_true",
                        help="do not run the shipped scene once per backend (its plan, for comparison)")
    parser.add_argument("--no-warm", action="store_true",
                        help="no fcl rows with a warm cache of mesh trees (each run then builds them)")
    parser.add_argument("--set", action="append", default=[], dest="sets", help="passed on to narrowgap run")
    args = parser.parse_args()
    args.k = [int(k) for k in args.k.split(",")]
    backends = [b.strip() for b in args.backends.split(",") if b.strip()]
    for b in backends:
        if b not in ("fcl", "ode"):
            parser.error(f"--backends: {b} is not fcl or ode")
    if not os.path.exists("/usr/bin/time"):
        raise SystemExit("/usr/bin/time not found: apt-get install time")
    exe = narrowgap_binary(args.build)
    command = "python3 bench/scale.py " + " ".join(shlex.quote(a) for a in sys.argv[1:])

    work = os.path.abspath(args.keep) if args.keep else tempfile.mkdtemp(prefix="narrowgap-scale-")
    try:
        study, obstacles, base_dir, study_dir = load_study(args.study)
        variants, volumes = [], {}
        for k in sorted(set(args.k) | {1}):  # k = 1 always made: the volumes are checked against it
            start = time.perf_counter()
            path, tris = make_variant(study, obstacles, base_dir, study_dir, k, os.path.join(work, f"k{k}"), volumes)
            print(f"k = {k}: {tris:,} triangles in {len(obstacles)} closed meshes, made and checked in "
                  f"{time.perf_counter() - start:.1f} s", file=sys.stderr, flush=True)
            if k in args.k:
                variants.append((k, path, tris))
        rows, references = [], []
        for backend in backends:
            if not args.no_reference:
                r = run_once(exe, os.path.abspath(args.study), os.path.join(work, "out", f"{backend}-shipped"),
                             backend, args.sets)
                references.append((backend, plan_of(r["result"])))
                print(f"{backend} shipped scene: {references[-1][1]}", file=sys.stderr, flush=True)
            runs = args.runs_ode if backend == "ode" and args.runs_ode is not None else args.runs
            # fcl: each cold run with an empty cache (it builds the trees and writes them), then the warm
            # runs reading the files one uncounted run wrote.
            modes = ["cold", "warm"] if backend == "fcl" and not args.no_warm else ["cold"]
            for mode in modes:
                label = backend if mode == "cold" else f"{backend}, warm cache"
                for k, path, tris in variants:
                    if backend == "ode" and tris > args.max_triangles_ode:
                        rows.append((label, tris, None))
                        continue
                    out = os.path.join(work, "out", f"{backend}-k{k}")
                    warm = os.path.join(work, "cache", f"{backend}-k{k}-warm")
                    if mode == "warm":
                        run_once(exe, path, out, backend, args.sets, cache=warm)
                    results = []
                    for i in range(runs):
                        cold = os.path.join(work, "cache", f"{backend}-k{k}-cold-{i}")
                        settle(drop=mode == "cold")
                        r = run_once(exe, path, out, backend, args.sets, cache=warm if mode == "warm" else cold)
                        shutil.rmtree(cold, ignore_errors=True)
                        print(f"{label} k = {k} run {i + 1}/{runs}: {r['result']['status']}, planning "
                              f"{r['result']['timing']['total']:.2f} s, whole {r['wall']:.2f} s, "
                              f"peak {r['peak']:.0f} MiB", file=sys.stderr, flush=True)
                        results.append(r)
                    shutil.rmtree(warm, ignore_errors=True)
                    rows.append((label, tris, summarize(results)))
        lines = section(rows, references, args, command, exe)
        print("\n".join(lines[2:]))
        if args.write_doc:
            write_doc(lines)
            print(f"\nwrote the Big scenes section of {os.path.relpath(DOC, ROOT)}", file=sys.stderr)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
