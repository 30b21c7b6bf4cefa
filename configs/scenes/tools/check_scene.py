#!/usr/bin/env python3
"""Geometric checks of gap studies, independent of the C++ planner.

For each study: the goal's signed distance to every obstacle (closed forms for
box, sphere, cylinder and capsule; point-triangle distance and ray parity for
meshes), whether the goal lies inside task.gap, the free extent through the
goal along the world axes (the gap's width), the reach from the hand's
shoulder, and the clearance of the standing manikin, approximated by a
vertical capsule of radius 250 mm from z = 0 to the stature at
manikin.position.

    python3 configs/scenes/tools/check_scene.py                 # shipped studies and planner fixtures
    python3 configs/scenes/tools/check_scene.py STUDY.yaml ...

Needs python3-yaml (Debian package). Exit status 1 when a check fails: a shipped
study must have its goal >= sphere_diameter / 2 from every obstacle, inside its
gap, and the standing body clear; the planner fixtures in tests/data/planner/
must fail the check they are named after.
"""

import glob
import math
import os
import struct
import sys

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.exit("check_scene.py needs PyYAML: apt-get install python3-yaml")

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))

# Built-in manikin at 1755 mm (docs/studies.md): shoulder height 0.818 H, half shoulder width 0.13 H.
SHOULDER_HEIGHT_RATIO = 0.818
SHOULDER_HALF_WIDTH_RATIO = 0.13
BODY_RADIUS = 250.0
WANTED_BODY_CLEARANCE = 50.0

# What each planner fixture is built to show.
FIXTURE_EXPECT = {
    "goal_in_obstacle": "goal_inside_obstacle",
    "start_in_collision": "body_in_collision",
    "narrow_slot": "ok",
}


# --- small vector helpers ------------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def rpy_matrix(rpy_deg):
    """R = Rz(yaw) Ry(pitch) Rx(roll), rows of a 3x3."""
    r, p, y = (math.radians(v) for v in rpy_deg)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return ((cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr),
            (sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr),
            (-sp, cp * sr, cp * cr))


def mat_vec(m, v):
    return tuple(dot(row, v) for row in m)


def mat_t_vec(m, v):
    return tuple(m[0][k] * v[0] + m[1][k] * v[1] + m[2][k] * v[2] for k in range(3))


# --- meshes ----------------------------------------------------------------------------------------

def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if 84 + 50 * n == len(data):
            tris = []
            for i in range(n):
                v = struct.unpack_from("<12f", data, 84 + 50 * i)
                tris.append((tuple(v[3:6]), tuple(v[6:9]), tuple(v[9:12])))
            return tris
    tris, cur = [], []
    for line in data.decode("ascii", "replace").splitlines():
        parts = line.split()
        if parts[:1] == ["vertex"]:
            cur.append(tuple(float(x) for x in parts[1:4]))
            if len(cur) == 3:
                tris.append(tuple(cur))
                cur = []
    if not tris:
        raise ValueError(f"{path}: no triangles")
    return tris


def closest_on_triangle(p, a, b, c):
    """Ericson, Real-Time Collision Detection, 5.1.5."""
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return a
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return b
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        return add(a, scale(ab, d1 / (d1 - d3)))
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return c
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        return add(a, scale(ac, d2 / (d2 - d6)))
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return add(b, scale(sub(c, b), w))
    denom = 1.0 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    return add(a, add(scale(ab, v), scale(ac, w)))


class MeshShape:
    def __init__(self, tris_world):
        self.tris = tris_world
        self.spheres = []
        for a, b, c in tris_world:
            centre = scale(add(add(a, b), c), 1.0 / 3.0)
            self.spheres.append((centre, max(norm(sub(v, centre)) for v in (a, b, c))))

    def unsigned(self, p):
        best = math.inf
        for (a, b, c), (centre, radius) in zip(self.tris, self.spheres):
            if norm(sub(p, centre)) - radius >= best:
                continue
            best = min(best, norm(sub(p, closest_on_triangle(p, a, b, c))))
        return best

    def inside(self, p):
        # Ray parity along a direction no face of the generated meshes is parallel to.
        d = (0.5773, 0.5681, 0.5866)
        hits = 0
        for a, b, c in self.tris:
            e1, e2 = sub(b, a), sub(c, a)
            h = cross(d, e2)
            det = dot(e1, h)
            if abs(det) < 1e-12:
                continue
            s = sub(p, a)
            u = dot(s, h) / det
            if u < 0 or u > 1:
                continue
            q = cross(s, e1)
            v = dot(d, q) / det
            if v < 0 or u + v > 1:
                continue
            if dot(e2, q) / det > 0:
                hits += 1
        return hits % 2 == 1

    def signed(self, p):
        dist = self.unsigned(p)
        return -dist if self.inside(p) else dist


# --- obstacles ------------------------------------------------------------------------------------

class Obstacle:
    def __init__(self, spec, base_dir):
        self.name = spec.get("name", "?")
        self.shape = spec["shape"]
        pose = spec.get("pose", {}) or {}
        self.t = tuple(float(v) for v in pose.get("position", [0, 0, 0]))
        self.R = rpy_matrix(pose.get("rpy", [0, 0, 0]))
        self.convex = self.shape != "mesh"
        self.spec = spec
        self.mesh = None
        if self.shape == "mesh":
            s = float(spec.get("scale", 1.0))
            self.file = os.path.normpath(os.path.join(base_dir, spec["file"]))
            tris = read_stl(self.file)
            world = [tuple(add(mat_vec(self.R, scale(v, s)), self.t) for v in tri) for tri in tris]
            self.mesh = MeshShape(world)

    def signed(self, p_w):
        if self.mesh is not None:
            return self.mesh.signed(p_w)
        x, y, z = mat_t_vec(self.R, sub(p_w, self.t))
        s = self.spec
        if self.shape == "box":
            hx, hy, hz = (float(v) / 2 for v in s["size"])
            q = (abs(x) - hx, abs(y) - hy, abs(z) - hz)
            outside = norm(tuple(max(v, 0.0) for v in q))
            return outside + min(max(q), 0.0)
        if self.shape == "sphere":
            return norm((x, y, z)) - float(s["radius"])
        if self.shape == "cylinder":
            dr = math.hypot(x, y) - float(s["radius"])
            dz = abs(z) - float(s["length"]) / 2
            return min(max(dr, dz), 0.0) + math.hypot(max(dr, 0.0), max(dz, 0.0))
        if self.shape == "capsule":
            h = float(s["length"]) / 2
            zc = max(-h, min(h, z))
            return norm((x, y, z - zc)) - float(s["radius"])
        raise ValueError(f"{self.name}: unknown shape {self.shape}")

    def segment_distance(self, p0, p1):
        """Least signed distance from the segment p0-p1 to the obstacle."""
        if self.convex:
            # The signed distance to a convex set is convex along a line: ternary search is exact.
            return ternary_min(lambda t: self.signed(add(p0, scale(sub(p1, p0), t))))
        best = math.inf
        seg = sub(p1, p0)
        seg_len = norm(seg)
        for (a, b, c), (centre, radius) in zip(self.mesh.tris, self.mesh.spheres):
            t = max(0.0, min(1.0, dot(sub(centre, p0), seg) / (seg_len * seg_len)))
            if norm(sub(centre, add(p0, scale(seg, t)))) - radius >= best:
                continue
            d = ternary_min(lambda t: norm(sub(add(p0, scale(seg, t)), closest_on_triangle(
                add(p0, scale(seg, t)), a, b, c))))
            best = min(best, d)
        if best > 1e-6:
            for t in (0.0, 0.5, 1.0):  # a segment wholly inside the closed mesh
                if self.mesh.inside(add(p0, scale(seg, t))):
                    return -best
        return best


def ternary_min(f, lo=0.0, hi=1.0, iterations=80):
    for _ in range(iterations):
        m1, m2 = lo + (hi - lo) / 3, hi - (hi - lo) / 3
        if f(m1) <= f(m2):
            hi = m2
        else:
            lo = m1
    return min(f(lo), f(0.0), f(1.0))


def free_extent(obstacles, p, direction, limit=2000.0):
    """Distance from p to the first obstacle along direction, by sphere tracing."""
    travelled = 0.0
    while travelled < limit:
        q = add(p, scale(direction, travelled))
        d = min(o.signed(q) for o in obstacles)
        if d < 1e-3:
            return travelled
        travelled += d
    return math.inf


# --- studies --------------------------------------------------------------------------------------

def load_study(path):
    with open(path) as f:
        study = yaml.safe_load(f)
    scene = study["scene"]
    base = os.path.dirname(os.path.abspath(path))
    if "file" in scene:
        scene_path = os.path.normpath(os.path.join(base, scene["file"]))
        with open(scene_path) as f:
            scene = yaml.safe_load(f)
        base = os.path.dirname(scene_path)
    return study, [Obstacle(o, base) for o in scene["obstacles"]]


def check(path):
    study, obstacles = load_study(path)
    name = study.get("study", os.path.basename(path))
    task, manikin = study["task"], study.get("manikin", {})
    params = study.get("parameters", {}) or {}
    sphere_r = float(params.get("sphere_diameter", 10.0)) / 2
    stature = float(manikin.get("stature", 1755.0))
    pos = manikin.get("position", [0, 0])
    yaw = math.radians(float(manikin.get("yaw", 0.0)))
    hand = task.get("hand", "right")
    goal = tuple(float(v) for v in task["goal"])
    facts = {}
    out = [f"== {name} ({os.path.relpath(path, ROOT)})"]
    n_tris = sum(len(o.mesh.tris) for o in obstacles if o.mesh)
    out.append(f"   obstacles: {len(obstacles)} ({sum(1 for o in obstacles if o.mesh)} meshes, {n_tris} triangles)")

    dists = sorted((o.signed(goal), o.name) for o in obstacles)
    facts["goal_clearance"] = dists[0][0]
    out.append(f"   goal {list(goal)}: clearance {dists[0][0]:.2f} mm (needed >= {sphere_r:.1f}); nearest: "
               + ", ".join(f"{n} {d:.2f}" for d, n in dists[:4]))
    if dists[0][0] > 0:
        widths = []
        for axis, label in ((0, "x"), (1, "y"), (2, "z")):
            e = [0.0, 0.0, 0.0]
            e[axis] = 1.0
            plus = free_extent(obstacles, goal, tuple(e))
            minus = free_extent(obstacles, goal, tuple(-v for v in e))
            widths.append(f"{label} -{minus:.1f}/+{plus:.1f} (width {minus + plus:.1f})")
        out.append("   free through goal: " + "; ".join(widths))
    if "start" in task:
        start = tuple(float(v) for v in task["start"])
        sd = min(o.signed(start) for o in obstacles)
        out.append(f"   start {list(start)}: clearance {sd:.2f} mm")

    gap = task.get("gap")
    if gap:
        R = rpy_matrix(gap.get("rpy", [0, 0, 0]))
        local = mat_t_vec(R, sub(goal, tuple(float(v) for v in gap["center"])))
        inside = all(abs(local[k]) <= float(gap["size"][k]) / 2 + 1e-9 for k in range(3))
        facts["goal_in_gap"] = inside
        out.append(f"   gap box {gap['size']} at {gap['center']}: goal inside = {inside}")
    else:
        facts["goal_in_gap"] = None

    side = -1.0 if hand != "left" else 1.0
    half_w = SHOULDER_HALF_WIDTH_RATIO * stature
    shoulder = (float(pos[0]) - math.sin(yaw) * side * half_w, float(pos[1]) + math.cos(yaw) * side * half_w,
                SHOULDER_HEIGHT_RATIO * stature)
    horiz = math.hypot(goal[0] - shoulder[0], goal[1] - shoulder[1])
    out.append(f"   {hand} shoulder ~{[round(v) for v in shoulder]}: goal at {norm(sub(goal, shoulder)):.0f} mm "
               f"(horizontal {horiz:.0f}), goal height {goal[2]:.0f}")

    axis0, axis1 = (float(pos[0]), float(pos[1]), 0.0), (float(pos[0]), float(pos[1]), stature)
    body = sorted((o.segment_distance(axis0, axis1) - BODY_RADIUS, o.name) for o in obstacles)
    facts["body_clearance"] = body[0][0]
    out.append(f"   standing body (capsule r {BODY_RADIUS:.0f}): clearance {body[0][0]:.1f} mm to {body[0][1]}"
               f" (wanted >= {WANTED_BODY_CLEARANCE:.0f}); next: "
               + ", ".join(f"{n} {d:.1f}" for d, n in body[1:3]))

    fixture = os.path.splitext(os.path.basename(path))[0]
    expect = FIXTURE_EXPECT.get(fixture, "ok") if "tests/data" in path.replace(os.sep, "/") else "ok"
    goal_ok = facts["goal_clearance"] >= sphere_r - 1e-9 and facts["goal_in_gap"] is not False
    body_ok = facts["body_clearance"] >= 0.0
    if expect == "ok":
        passed = goal_ok and body_ok
    elif expect == "goal_inside_obstacle":
        passed = facts["goal_clearance"] < 0 and body_ok
    else:
        passed = body_ok is False and goal_ok
    verdict = "PASS" if passed else "FAIL"
    out.append(f"   {verdict} (expected: {expect})")
    return passed, "\n".join(out)


def main(argv):
    files = argv[1:] or sorted(glob.glob(os.path.join(ROOT, "configs", "studies", "*.yaml"))) + sorted(
        glob.glob(os.path.join(ROOT, "tests", "data", "planner", "*.yaml")))
    failed = 0
    for f in files:
        ok, text = check(os.path.abspath(f))
        print(text)
        failed += not ok
    print(f"{len(files) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
