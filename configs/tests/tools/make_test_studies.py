#!/usr/bin/env python3
"""Writes the test-set studies configs/tests/*.yaml and configs/tests/expected.yaml.

Pure Python 3 standard library. Run from anywhere:

    python3 configs/tests/tools/make_test_studies.py           # writes the studies and expected.yaml
    python3 configs/tests/tools/make_test_studies.py --check   # only verifies the committed files match

The studies are generated so that the numbers in each file's argument (the
comment block at its top) are the numbers of its obstacles. To change a case,
change it here and rerun; never to make a planner pass (docs/studies.md, "The
test set"). Hand dimensions are the built-in manikin's at stature 1755 mm
(framework/model/src/manikin/default_manikin.cpp, buildHand and buildArm, with
anthropometry.h); the cross-sections quoted were computed from those capsules.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OUT_DIR = os.path.normpath(os.path.join(HERE, ".."))

T = 20.0                      # panel and shelf thickness
OVERLAP = 1.0                 # boxes reach this far into a round-hole tile's border
TILE_WEB = 40.0               # make_test_meshes.py: tile side = D + 2 * TILE_WEB

# Vertical panel: front face x = 480, back face x = 500; 1400 x 1400 mm, centred on the opening
# at (y, z) = (-230, 1150), in front of the right shoulder (0, -227, 1436).
PANEL_X0, PANEL_X1 = 480.0, 500.0
PANEL_Y, PANEL_Z = -230.0, 1150.0
PANEL_HALF = 700.0

# Shelf: top z = 1000, bottom z = 980; x 320..920 (600 deep), y -630..170 (800 wide); the opening
# centred at (x, y) = (420, -230). It is the top of a machine cabinet: 20 mm skirts on all four
# sides down to z = 150 (a toe gap of 150 mm under them).
SHELF_Z0, SHELF_Z1 = 980.0, 1000.0
SHELF_X0, SHELF_X1 = 320.0, 920.0
SHELF_Y0, SHELF_Y1 = -630.0, 170.0
SHELF_X, SHELF_Y = 420.0, -230.0
SKIRT_Z0 = 150.0


def num(v):
    v = round(v, 3)
    return str(int(v)) if v == int(v) else f"{v:g}"


def vec(v):
    return "[" + ", ".join(num(x) for x in v) + "]"


def box(name, lo, hi, note=""):
    size = [h - l for l, h in zip(lo, hi)]
    if min(size) <= 0:
        return None
    centre = [(l + h) / 2 for l, h in zip(lo, hi)]
    comment = f"  # {note}" if note else ""
    return (f"    - name: {name}{comment}\n      shape: box\n      size: {vec(size)}\n"
            f"      pose: {{position: {vec(centre)}}}\n")


def frame_boxes(prefix, plane, region, hole):
    """Boxes covering region minus hole, both (u0, u1, v0, v1) in the plate's plane.

    plane(u, v, lo_or_hi) gives the 3D corner; the hole's full-height strips are
    above and below (v), the side pieces left and right (u)."""
    u0, u1, v0, v1 = region
    hu0, hu1, hv0, hv1 = hole
    pieces = [(f"{prefix}_low", (u0, u1, v0, hv0)), (f"{prefix}_high", (u0, u1, hv1, v1)),
              (f"{prefix}_side_a", (u0, hu0, hv0, hv1)), (f"{prefix}_side_b", (hu1, u1, hv0, hv1))]
    out = []
    for name, (a0, a1, b0, b1) in pieces:
        b = box(name, plane(a0, b0, 0), plane(a1, b1, 1))
        if b:
            out.append(b)
    return out


def panel_plane(y, z, side):
    return (PANEL_X1 if side else PANEL_X0, y, z)


def shelf_plane(x, y, side):
    return (x, y, SHELF_Z1 if side else SHELF_Z0)


def panel_obstacles(opening, region=None):
    """opening: ('rect', ly, lz) centred, ('rect_at', y0, y1, z0, z1) or ('round', d)."""
    region = region or (PANEL_Y - PANEL_HALF, PANEL_Y + PANEL_HALF, PANEL_Z - PANEL_HALF, PANEL_Z + PANEL_HALF)
    out = []
    if opening[0] == "round":
        d = opening[1]
        h = d / 2 + TILE_WEB
        out.append(f"    - name: panel_hole_tile  # {num(d)} mm round hole, tile {num(2 * h)} x {num(2 * h)} x 20\n"
                   f"      shape: mesh\n      file: meshes/round_hole_tile_{num(d)}.stl\n"
                   f"      pose: {{position: {vec((PANEL_X0 + T / 2, PANEL_Y, PANEL_Z))}, rpy: [0, 90, 0]}}\n")
        hole = (PANEL_Y - h + OVERLAP, PANEL_Y + h - OVERLAP, PANEL_Z - h + OVERLAP, PANEL_Z + h - OVERLAP)
    else:
        _, ly, lz = opening
        hole = (PANEL_Y - ly / 2, PANEL_Y + ly / 2, PANEL_Z - lz / 2, PANEL_Z + lz / 2)
    out += frame_boxes("panel", panel_plane, region, hole)
    return out


def shelf_obstacles(opening):
    region = (SHELF_X0, SHELF_X1, SHELF_Y0, SHELF_Y1)
    out = []
    if opening[0] == "round":
        d = opening[1]
        h = d / 2 + TILE_WEB
        out.append(f"    - name: shelf_hole_tile  # {num(d)} mm round hole, tile {num(2 * h)} x {num(2 * h)} x 20\n"
                   f"      shape: mesh\n      file: meshes/round_hole_tile_{num(d)}.stl\n"
                   f"      pose: {{position: {vec((SHELF_X, SHELF_Y, SHELF_Z0 + T / 2))}}}\n")
        hole = (max(SHELF_X0, SHELF_X - h + OVERLAP), SHELF_X + h - OVERLAP, SHELF_Y - h + OVERLAP,
                SHELF_Y + h - OVERLAP)
        # A tile flush with the shelf's front edge leaves no front strip.
        if SHELF_X - h <= SHELF_X0:
            hole = (SHELF_X0, hole[1], hole[2], hole[3])
    else:
        _, lx, ly = opening
        hole = (SHELF_X - lx / 2, SHELF_X + lx / 2, SHELF_Y - ly / 2, SHELF_Y + ly / 2)
    pieces = out + frame_boxes("shelf", shelf_plane, region, hole)
    skirts = [("cabinet_front", (SHELF_X0, SHELF_Y0), (SHELF_X0 + T, SHELF_Y1), "x 320..340"),
              ("cabinet_back", (SHELF_X1 - T, SHELF_Y0), (SHELF_X1, SHELF_Y1), "x 900..920"),
              ("cabinet_side_right", (SHELF_X0 + T, SHELF_Y0), (SHELF_X1 - T, SHELF_Y0 + T), "y -630..-610"),
              ("cabinet_side_left", (SHELF_X0 + T, SHELF_Y1 - T), (SHELF_X1 - T, SHELF_Y1), "y 150..170")]
    for skirt, (x0, y0), (x1, y1), note in skirts:
        pieces.append(box(skirt, (x0, y0, SKIRT_Z0), (x1, y1, SHELF_Z0), f"{note}, z 150..980"))
    return pieces


HAND_FACTS = """\
# The hand (built-in manikin, stature 1755; default_manikin.cpp buildHand/buildArm, anthropometry.h):
# fingers together and rigid, the middle fingertip is the end effector. Middle finger 77 mm long,
# 16.0 mm thick distally, 20.1 mm proximally; thinnest finger part 13.6 mm (little, distal). The
# finger row is 60 mm broad at the tips and 75.7 mm at the knuckles; its cross-section at a given
# distance behind the middle fingertip (breadth x thickness, smallest round hole, smallest square
# hole with the row on the diagonal):
#     20 mm: 58.4 x 16.0, round 58.5, square 45.9      45 mm: 67.5 x 20.0, round 67.6, square 53.0
#     25 mm: 62.4 x 16.0, round 62.5, square 48.7      55 mm: 71.7 x 20.1, round 71.7, square 56.4
#     35 mm: 64.3 x 16.0, round 64.4, square 50.0      65 mm: 73.5 x 20.1, round 73.6, square 57.7
# The thumb (22 mm thick, adducted along the index) begins 67 mm behind the middle tip: from there the
# hand is 84-99 mm broad and 22.5-26 mm thick; the palm (88 x 32.9 mm, 99 mm broad with the thumb)
# from 77 mm; the wrist 193 mm behind the tip, the forearm 48 mm thick there, 75 mm near the elbow.
"""

PANEL_FACTS = """\
# Scene: a machine-guard panel, 1400 x 1400 x 20 mm, vertical, its front face at x = 480 and back
# face at x = 500, centred on the opening at (y, z) = (-230, 1150) (panel y -930..470, z 450..1850),
# in front of the right shoulder (0, -227, 1436) of the default manikin standing at the origin,
# facing +x. Goal p_G {goal_note},
# centred on the opening; the shoulder-to-goal distance is about 615 mm (arm 748 mm), reachable
# standing. The panel is finite: the 10 mm sphere could go round any edge, but that detour is wrong
# whatever the posture: an arm reaching round an edge crosses the panel's plane outside its outline,
# at least 700 mm from p_G, and the chain shoulder-to-fingertip is 748 mm long, so the shoulder
# itself would have to be within 48 mm of that edge, in the panel's plane; no lean or crouch does it.
"""

SHELF_FACTS = """\
# Scene: a horizontal shelf, the top of a machine cabinet, 600 x 800 x 20 mm, top at z = 1000,
# underside at 980, x 320..920, y -630..170; 20 mm skirts on all four sides from the top down to
# z = 150, a 150 mm toe gap under them. The opening is centred at (x, y) = (420, -230), in front of and below the right
# shoulder (0, -227, 1436). Goal p_G {goal_note},
# on the opening's axis; the hand reaches down through the shelf, its wrist then about 193 mm above
# p_G at (420, -230, {wrist_z}): about 520 mm from the shoulder (upper arm + forearm 555 mm),
# reachable standing or leaning a little. The cabinet is finite: the 10 mm sphere could go under a
# skirt through the toe gap and up inside, but that detour is wrong whatever the posture: every point
# of the toe gap is at least 785 mm from p_G, more than the whole arm (748 mm, shoulder to
# fingertip).
"""


def reflow(header, width=100):
    """Breaks comment lines longer than width, carrying the rest into the next line of the paragraph."""
    lines = header.rstrip("\n").split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        if len(line) > width and line.startswith("# "):
            cut = line.rfind(" ", 0, width)
            head, rest = line[:cut], line[cut + 1:]
            lines[i] = head
            nxt = lines[i + 1] if i + 1 < len(lines) else ""
            # Carry the rest into the next line unless it ends a sentence (the next line may start a paragraph).
            if nxt.startswith("# ") and not nxt.startswith("#  ") and not rest.endswith((".", ":")):
                lines[i + 1] = "# " + rest + " " + nxt[2:]
            else:
                lines.insert(i + 1, "# " + rest)
        i += 1
    return "\n".join(lines) + "\n"


def write_study(name, description, header, obstacles, goal, gap_center, gap_size):
    header = reflow(header)
    lines = [header.rstrip("\n"), f"study: {name}", f'description: "{description}"', "",
             "scene:", "  obstacles:"]
    text = "\n".join(lines) + "\n" + "".join(o for o in obstacles if o)
    text += f"""
manikin:
  model: default
  stature: 1755
  position: [0, 0]
  yaw: 0
  posture: standing
  foot_lock: right

task:
  hand: right
  goal: {vec(goal)}
  gap:
    center: {vec(gap_center)}
    size: {vec(gap_size)}
    rpy: [0, 0, 0]

stack:
  collision: {{plugin: fcl}}
  ik: {{plugin: gradient}}
  planner: {{plugin: ompl}}

parameters:                 # the paper's values, as configs/studies/engine_bay_pipes.yaml
  theta_min: -90
  theta_max: 90
  theta_step: 5
  n1: 10
  n2: 100
  sigma: 10
  sphere_diameter: 10
  preferred_clearance: 15
  waypoint_spacing: 10
  insertion_steps: 20
  repulsive: {{eta: 1.0, d_star: 20}}
  seed: 1
  threads: 0
  top_n: 3

output:
  dir: out/tests/{name}
"""
    return text


def cases():
    out = []  # (file name, text, expected, why)

    def panel_goal(past):
        return (PANEL_X1 + past, PANEL_Y, PANEL_Z)

    def panel_gap(past_lo, past_hi, ly, lz):
        return (PANEL_X1 + (past_lo + past_hi) / 2, PANEL_Y, PANEL_Z), (past_hi - past_lo, ly, lz)

    def shelf_goal(past):
        return (SHELF_X, SHELF_Y, SHELF_Z0 - past)

    def shelf_gap(past_lo, past_hi, lx, ly):
        return (SHELF_X, SHELF_Y, SHELF_Z0 - (past_lo + past_hi) / 2), (lx, ly, past_hi - past_lo)

    # --- slots in the vertical panel -------------------------------------------------------------------
    for orient in ("horizontal", "vertical"):
        for w in (35, 45, 60):
            name = f"panel_{orient}_slot_{w}"
            ly, lz = (200, w) if orient == "horizontal" else (w, 200)
            margin = (w - 20.1) / 2
            palm = ("palm down or up: wrist rotation near +-90 degrees,\n# or the shoulder's rotation"
                    if orient == "horizontal" else "palm vertical, as the hanging hand\n# holds it: theta near 0")
            header = f"""\
# Test set (issue 11): {orient} slot {w} x 200 mm {'(height x length)' if orient == 'horizontal' else '(width x height)'} \
in a vertical panel.
#
{HAND_FACTS}#
{PANEL_FACTS.format(goal_note="45 mm behind the back face (x = 545), 65 mm past the front face")}#
# Expected verdict: success.
# Which part of the hand must pass: with the middle fingertip 65 mm past the front face, the panel's
# 20 mm thickness holds the fingers from 45 to 65 mm behind the tip: 20.0-20.1 mm thick, 67.5-73.5 mm
# broad. Laid with the slot ({palm}), the fingers' thickness meets the slot's {w} mm:
# {margin:.1f} mm each side; their breadth lies along its 200 mm length. The gap box lets the tip go to
# 60 mm behind the back face (80 past the front): the thumb and the palm's front then enter too, at most
# 32.9 mm thick and 99 mm broad{', which still fit (1 mm each side at the palm)' if w == 35 else ', which still fit'}.
# The fingers may tilt in the slot: a 20.1 mm row crossing a 20 mm thick {w} mm slot at angle a needs
# 20.1 / cos a + 20 tan a <= {w}, so a up to about {30 if w == 35 else 40 if w == 45 else 50} degrees.
# task.gap: the slot's outline, 30 to 60 mm behind the back face.
"""
            goal = panel_goal(45)
            c, s = panel_gap(30, 60, ly, lz)
            text = write_study(name, f"Right hand through a {w} mm {orient} slot in a 1400 x 1400 mm guard panel",
                               header, panel_obstacles(("rect", ly, lz)), goal, c, s)
            out.append((name, text, "success",
                        f"fingers 20.1 mm thick, {margin:.1f} mm clear each side in the {w} mm slot; even the "
                        f"32.9 mm palm fits" if w >= 35 else ""))

    # --- slot near the panel's edge ----------------------------------------------------------------------
    name = "panel_slot_50_near_edge"
    region = (PANEL_Y - 100 - 30, PANEL_Y - 100 - 30 + 2 * PANEL_HALF, PANEL_Z - PANEL_HALF, PANEL_Z + PANEL_HALF)
    header = f"""\
# Test set (issue 11): horizontal slot 50 x 200 mm whose end is 30 mm from the panel's edge.
#
{HAND_FACTS}#
# Scene: a machine-guard panel, 1400 x 1400 x 20 mm, vertical, front face x = 480, back face x = 500,
# y -360..1040, z 450..1850. The slot is y -330..-130, z 1125..1175: its right (-y) end leaves a 30 mm
# web to the panel's right edge at y = -360. Goal p_G 45 mm behind the back face (x = 545), centred on
# the slot at (y, z) = (-230, 1150), 65 mm past the front face; 615 mm from the right shoulder
# (0, -227, 1436), reachable standing. Round the near edge the sphere's detour is short (the goal is
# 130 mm in from the edge, 45 behind the panel), which is what this case is about: the opening, not
# the edge, is the way in.
#
# Expected verdict: success.
# As for panel_horizontal_slot_45/60: with the fingertip 65 mm past the front face the panel holds
# the fingers 45-65 mm behind the tip, 20.1 mm thick, 73.5 mm broad; in the 50 mm slot they have
# 15 mm each side, their breadth along its 200 mm; palm down or up. The thumb and palm (32.9 mm thick,
# 99 broad with the thumb) fit too if the tip goes deeper, to the gap box's 60 mm behind the back
# face. The 30 mm web is beside the slot's end, 100 mm from its middle: it is not in the hand's way.
# task.gap: the slot's outline, 30 to 60 mm behind the back face.
"""
    text = write_study(name, "Right hand through a 50 mm horizontal slot whose end is 30 mm from the panel's edge",
                       header, panel_obstacles(("rect", 200, 50), region), panel_goal(45),
                       *panel_gap(30, 60, 200, 50))
    out.append((name, text, "success", "fingers 20.1 mm thick, 15 mm clear each side in the 50 mm slot; "
                                        "the 30 mm web is beside the slot's end, not in the way"))

    # --- holes in the vertical panel and the shelf ---------------------------------------------------------
    for where in ("panel", "shelf"):
        for shape in ("round", "square"):
            for d in (60, 120):
                name = f"{where}_{shape}_hole_{d}"
                tight = shape == "square" and d == 60
                past = 25 if tight else 45
                lo, hi = (15, 35) if tight else (30, 60)
                opening = ("round", d) if shape == "round" else ("rect", d, d)
                if where == "panel":
                    facts = PANEL_FACTS.format(goal_note=f"{past} mm behind the back face (x = {num(PANEL_X1 + past)}),"
                                                         f" {past + 20} mm past the front face")
                    obstacles = panel_obstacles(opening)
                    goal = panel_goal(past)
                    gap = panel_gap(lo, hi, d, d)
                    direction, faces = "through the panel", ("front face", "back face")
                else:
                    facts = SHELF_FACTS.format(goal_note=f"{past} mm below the underside (z = {num(SHELF_Z0 - past)}),"
                                                         f" {past + 20} mm below the top",
                                               wrist_z=num(SHELF_Z0 - past + 193))
                    obstacles = shelf_obstacles(opening)
                    goal = shelf_goal(past)
                    gap = shelf_gap(lo, hi, d, d)
                    direction, faces = "down through the shelf", ("top", "underside")
                depth = past + 20
                hole = f"{d} mm {'round' if shape == 'round' else 'square'} hole"
                mesh_note = ("# The hole is a 64-sided polygon circumscribed about the circle (never narrower than "
                             f"{d} mm), in a\n# {d + 80} mm square tile (configs/tests/meshes/round_hole_tile_{d}.stl, "
                             "configs/tests/tools/make_test_meshes.py);\n# boxes make the rest of the plate.\n"
                             if shape == "round" else "# The square hole is the space between four boxes.\n")
                if shape == "round" and d == 60:
                    expected = "no_plan"
                    argument = f"""\
# Expected verdict: no_plan, because of the hand model (read this before trusting it).
# With the middle fingertip {depth} mm past the {faces[0]}, the plate's 20 mm thickness would hold the
# fingers 45-65 mm behind the tip, whose row is 67.5-73.5 mm broad (the built-in hand's fingers are
# rigid, straight and together): no round hole under 73.6 mm admits it. What does fit a 60 mm hole is
# the first 21 mm of the middle finger (58.4 mm broad 20 mm behind the tip, 62.4 at 25), so the
# fingertip gets at most about 1 mm past the {faces[1]}, {past - 1} mm short of p_G; tilting does not help
# (a 20 mm deep hole cut obliquely is longer, not narrower), and no route round the plate reaches p_G
# (scene above). So a correct planner reports no_plan, with a reason that says the hand does not fit.
# CAUTION for designers: a real hand cones its fingers and passes a 60 mm round hole, and ISO 13857
# (Table 4) counts round openings of 40-120 mm as admitting the arm up to the shoulder. This no_plan
# is a limit of the rigid hand model, not evidence that the opening keeps hands out.
"""
                    why = ("model-limited: the rigid finger row is 73.5 mm broad where it crosses the plate, > 60 mm; "
                           "a real hand passes (ISO 13857)")
                elif shape == "round":
                    expected = "success"
                    argument = f"""\
# Expected verdict: success.
# With the middle fingertip {depth} mm past the {faces[0]}, the plate's 20 mm thickness holds the fingers
# 45-65 mm behind the tip: smallest round hole 67.6-73.6 mm, so 23 mm clear each side of the 120 mm
# hole. If the tip goes to the gap box's deepest (60 mm past the {faces[1]}, 80 past the {faces[0]}), the
# thumb and the palm's front enter: 96.7 mm, still 11.6 mm clear each side; the whole palm needs 99.4
# mm, the wrist 48 mm. Any wrist angle fits (the hole is round) and the hand may tilt some 15 degrees.
"""
                    why = "fingers need a 73.6 mm round hole, palm with thumb 99.4 mm: both fit 120 mm"
                elif d == 60:
                    expected = "success"
                    argument = f"""\
# Expected verdict: success (tight: the fingers must lie on the hole's diagonal).
# p_G is only {past} mm past the {faces[1]} here (the other holes: 45 mm), chosen from the geometry
# before any run: with the middle fingertip {depth} mm past the {faces[0]}, the plate's 20 mm thickness
# holds the fingers 25-45 mm behind the tip, 62.4-67.5 mm broad and 16-20 mm thick. Square to the hole
# they do not fit its 60 mm, but on its diagonal (84.9 mm; the wrist rotated about 45 degrees from
# square) they need a square of 48.7-53.0 mm: 3.5 mm clear each side at p_G. At the gap box's deepest
# (35 mm past the {faces[1]}: fingers 35-55 mm behind the tip) they need 56.4 mm: 1.8 mm each side, the
# clearance of the shipped engine_bay_pipes (a 16 mm finger in an 18 mm gap). The thumb (67 mm behind the
# tip) never enters. The fingers must be within about 10 degrees of the hole's axis.
"""
                    why = "on the diagonal the fingers need a 53.0 mm square at p_G (56.4 at the gap's deepest) < 60 mm"
                else:
                    expected = "success"
                    argument = f"""\
# Expected verdict: success.
# With the middle fingertip {depth} mm past the {faces[0]}, the plate holds the fingers 45-65 mm behind
# the tip, 73.5 mm broad and 20.1 thick: square to the 120 mm hole that is 23 mm clear each side
# across, 50 mm the other way. If the tip goes to the gap box's deepest (80 mm past the {faces[0]}) the
# thumb and the palm's front enter, 96.3 x 26 mm; the palm itself is 88 x 32.9 (99 mm broad with the
# thumb), the wrist 48 mm: all fit at any wrist angle.
"""
                    why = "fingers 73.5 x 20.1 mm, palm with thumb 99 x 32.9 mm: both fit the 120 mm square"
                header = (f"# Test set (issue 11): {hole} {direction}.\n#\n{HAND_FACTS}#\n{facts}{mesh_note}#\n"
                          f"{argument}# task.gap: the hole's outline, {lo} to {hi} mm past the {faces[1]}.\n")
                desc = f"Right hand {direction} by a {hole}"
                text = write_study(name, desc, header, obstacles, goal, *gap)
                out.append((name, text, expected, why))

    # --- openings too small for any adult hand --------------------------------------------------------------
    name = "panel_horizontal_slot_11"
    header = f"""\
# Test set (issue 11): horizontal slot 11 x 200 mm in a vertical panel: too narrow for any finger.
#
{HAND_FACTS}#
{PANEL_FACTS.format(goal_note="45 mm behind the back face (x = 545), 65 mm past the front face")}#
# Expected verdict: no_plan, with a reason.
# The 10 mm sphere passes the slot (0.5 mm each side), so a sphere path exists. The hand's thinnest
# part is the little finger's distal segment, 13.6 mm; the middle fingertip (the end effector) is
# 16.0 mm thick: its 8 mm tip sphere enters an 11 mm slot only 2.2 mm. p_G is 65 mm past the front
# face, and no route round the 1400 mm panel reaches it. So no plan exists for this manikin; the
# planner must say so and why.
# CAUTION for designers: this is the verdict for this manikin (a 1755 mm man, a 16 mm fingertip), not
# a safety statement: ISO 13857 (Table 4), which covers people from 14 years, asks for at least 100 mm
# behind a 10-12 mm slot, deeper than p_G here, because smaller fingers do get through.
# task.gap: the slot's outline, 30 to 60 mm behind the back face.
"""
    text = write_study(name, "Right hand to a point behind an 11 mm slot in a guard panel (too narrow)",
                       header, panel_obstacles(("rect", 200, 11)), panel_goal(45), *panel_gap(30, 60, 200, 11))
    out.append((name, text, "no_plan", "this manikin's middle fingertip is 16 mm thick (thinnest finger part 13.6 mm) "
                                       "> 11 mm; only the 10 mm sphere passes"))

    name = "panel_round_hole_14"
    header = f"""\
# Test set (issue 11): 14 mm round hole in a vertical panel: the sphere fits, the fingers do not.
#
{HAND_FACTS}#
{PANEL_FACTS.format(goal_note="45 mm behind the back face (x = 545), 65 mm past the front face")}\
# The hole is a 32-sided polygon circumscribed about the circle (corners at 7.03 mm from the axis),
# in a 94 mm square tile (configs/tests/meshes/round_hole_tile_14.stl); boxes make the rest.
#
# Expected verdict: no_plan, with a reason.
# The 10 mm sphere passes the hole (2 mm clear), so a sphere path exists. The middle fingertip (the
# end effector) is 16.0 mm thick: its 8 mm tip sphere enters a 14 mm hole 4.1 mm, then stops (the
# index is 15.5, the little finger's tip 13.6 but it is 19 mm shorter than the middle finger, and the
# finger row is 45.7 mm broad 10 mm behind the middle tip). p_G is 65 mm past the front face, and no
# route round the 1400 mm panel reaches it. So no plan exists for this manikin; the planner must say
# so and why.
# CAUTION for designers: this is the verdict for this manikin (a 1755 mm man, a 16 mm fingertip), not
# a safety statement: ISO 13857 (Table 4), which covers people from 14 years, asks for at least 120 mm
# behind a 12-20 mm round hole, deeper than p_G here, because smaller fingers do get through.
# task.gap: the hole's outline, 30 to 60 mm behind the back face.
"""
    text = write_study(name, "Right hand to a point behind a 14 mm round hole in a guard panel (too small)",
                       header, panel_obstacles(("round", 14)), panel_goal(45), *panel_gap(30, 60, 14, 14))
    out.append((name, text, "no_plan", "this manikin's middle fingertip is 16 mm thick > 14 mm hole; only the 10 mm sphere passes"))
    return out


def expected_yaml(items):
    lines = ["# Expected verdict of each test-set study, decided from its geometry and the built-in hand's",
             "# dimensions before any planner ran (the argument is the comment block at the top of each study).",
             "# Written by configs/tests/tools/make_test_studies.py; read by tests/studies/CMakeLists.txt and",
             "# bench/seeds.py. model_limited: the verdict follows from the rigid hand model, not from real hands.",
             "studies:"]
    for name, _, expected, why in items:
        lines.append(f"  {name}.yaml:")
        lines.append(f"    expected: {expected}")
        lines.append(f'    why: "{why}"')
        if why.startswith("model-limited"):
            lines.append("    model_limited: true")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="verify the committed files match, write nothing")
    args = parser.parse_args()
    items = cases()
    files = {f"{name}.yaml": text for name, text, _, _ in items}
    files["expected.yaml"] = expected_yaml(items)
    stale = []
    for fname, text in files.items():
        path = os.path.join(OUT_DIR, fname)
        if args.check:
            if not os.path.exists(path) or open(path).read() != text:
                stale.append(fname)
        else:
            with open(path, "w") as f:
                f.write(text)
    print(f"{len(items)} studies" + (f"; out of date: {', '.join(stale)}" if stale else ""))
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
