#!/usr/bin/env python3
"""Generates the bundled world files in worlds/.

The files are committed; this script documents how they were made and lets a
developer regenerate them after a change to the layout conventions:

    python3 scripts/make_worlds.py            # rewrites worlds/**.json

World frame: metres, origin at the field centre, +x towards the yellow goal.
See docs/world-format.md for the format.
"""
import copy
import json
import math
import os

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "worlds")

L, W, BORDER, WALL_H = 4.4, 2.9, 0.35, 0.1
HX, HY = L / 2, W / 2

COLORS = [
    {"name": "white", "reflectance": [0.82, 0.82, 0.80], "display": [255, 255, 255]},
    {"name": "green", "reflectance": [0.10, 0.36, 0.12], "display": [0, 150, 0]},
    {"name": "yellow", "reflectance": [0.80, 0.68, 0.08], "display": [255, 220, 0]},
    {"name": "blue", "reflectance": [0.06, 0.22, 0.62], "display": [0, 80, 255]},
    {"name": "pink", "reflectance": [0.88, 0.30, 0.50], "display": [255, 105, 180]},
    # Background colors: rendered, never labelled. Some sit close to model colors on purpose.
    {"name": "orange_poster", "reflectance": [0.85, 0.42, 0.10], "display": [255, 140, 0], "background": True},
    {"name": "denim", "reflectance": [0.12, 0.18, 0.38], "display": [40, 60, 110], "background": True},
    {"name": "beige", "reflectance": [0.66, 0.58, 0.46], "display": [200, 180, 150], "background": True},
    {"name": "dark_grey", "reflectance": [0.12, 0.12, 0.13], "display": [40, 40, 40], "background": True},
    {"name": "red_bag", "reflectance": [0.62, 0.08, 0.10], "display": [170, 20, 30], "background": True},
]

LIGHTS_4 = [[-1.2, -0.8, 2.6], [1.2, -0.8, 2.6], [-1.2, 0.8, 2.6], [1.2, 0.8, 2.6]]


def illum(name, ambient, intensity, temp, lights, gradient=(0, 0), light_temp=None, light_int=None):
    ls = []
    for i, p in enumerate(lights):
        li = light_int[i] if light_int else 0.45
        ls.append({"position": p, "intensity": li, "temperature_k": light_temp or temp})
    return {"name": name, "ambient": ambient, "ambient_temperature_k": temp, "intensity": intensity,
            "gradient": list(gradient), "lights": ls}


ILLUMINATIONS = [
    illum("lab", 0.55, 1.0, 5000, LIGHTS_4),
    illum("bright_lab", 0.65, 1.25, 5500, LIGHTS_4),
    illum("dim", 0.35, 0.55, 4500, LIGHTS_4),
    illum("warm_venue", 0.45, 0.9, 3200, LIGHTS_4, light_temp=2900, light_int=[0.85, 0.25, 0.6, 0.15]),
    illum("gradient", 0.5, 1.0, 5000, LIGHTS_4, gradient=(0.14, 0.05)),
]


def flat(color, x, y, w_across, h_along, yaw_deg=0, z=0.002):
    # A flat region: `w_across` spans the local side axis, `h_along` the facing axis.
    return {"color": color, "offset": [x, y, z], "yaw_deg": yaw_deg, "tilt_deg": 90, "width": w_across,
            "height": h_along}


def field_objects():
    objs = []
    cw, ch = W + 2 * BORDER, L + 2 * BORDER
    objs.append({"id": "carpet", "kind": "carpet", "pose": {"x": 0, "y": 0, "yaw_deg": 0},
                 "regions": [flat("green", 0, 0, cw, ch, z=0.0)]})
    lw = 0.025
    lines = [
        flat("white", 0, HY, lw, L),  # side lines run along x (height along x at yaw 0)
        flat("white", 0, -HY, lw, L),
        flat("white", HX, 0, W, lw),  # end lines run along y
        flat("white", -HX, 0, W, lw),
        flat("white", 0, 0, W, lw),  # centre line
    ]
    # Penalty boxes: 0.65 m deep, 1.3 m wide.
    for s in (1, -1):
        lines.append(flat("white", s * (HX - 0.65), 0, 1.3, lw))
        lines.append(flat("white", s * (HX - 0.325), 0.65, lw, 0.65))
        lines.append(flat("white", s * (HX - 0.325), -0.65, lw, 0.65))
    # Centre circle, radius 0.3 m, as 12 chords.
    r, n = 0.3, 12
    for k in range(n):
        a = 2 * math.pi * (k + 0.5) / n
        chord = 2 * r * math.sin(math.pi / n)
        lines.append({"color": "white", "offset": [r * math.cos(a), r * math.sin(a), 0.002],
                      "yaw_deg": math.degrees(a), "tilt_deg": 90, "width": chord + lw, "height": lw})
    objs.append({"id": "field_lines", "kind": "line", "pose": {"x": 0, "y": 0, "yaw_deg": 0}, "regions": lines})
    wx, wy = HX + BORDER, HY + BORDER
    for oid, x, y, yaw, width in (("wall_east", wx, 0, 180, 2 * wy), ("wall_west", -wx, 0, 0, 2 * wy),
                                  ("wall_north", 0, wy, -90, 2 * wx), ("wall_south", 0, -wy, 90, 2 * wx)):
        objs.append({"id": oid, "kind": "border", "pose": {"x": x, "y": y, "yaw_deg": yaw},
                     "regions": [{"color": "white", "offset": [0, 0, WALL_H / 2], "width": width, "height": WALL_H}]})
    return objs


def goal(oid, color, x, y, yaw_deg, width=0.8, height=0.3, depth=0.3):
    # Object origin at the goal's centre; local +x faces the field. Back panel plus two sides.
    return {"id": oid, "kind": "goal", "pose": {"x": x, "y": y, "yaw_deg": yaw_deg},
            "regions": [
                {"color": color, "offset": [-depth / 2, 0, height / 2], "width": width, "height": height},
                {"color": color, "offset": [0, width / 2, height / 2], "yaw_deg": -90, "width": depth, "height": height},
                {"color": color, "offset": [0, -width / 2, height / 2], "yaw_deg": 90, "width": depth, "height": height},
            ]}


def beacon(oid, top, bottom, x, y):
    # A cylinder 10 cm across: white pole, then two 10 cm bands. Bands are billboards.
    return {"id": oid, "kind": "beacon", "pose": {"x": x, "y": y, "yaw_deg": 0},
            "regions": [
                {"color": "white", "offset": [0, 0, 0.10], "width": 0.1, "height": 0.2, "billboard": True},
                {"color": bottom, "offset": [0, 0, 0.25], "width": 0.1, "height": 0.1, "billboard": True},
                {"color": top, "offset": [0, 0, 0.35], "width": 0.1, "height": 0.1, "billboard": True},
            ]}


def clutter(oid, color, x, y, yaw_deg, w, h, z=None):
    return {"id": oid, "kind": "clutter", "pose": {"x": x, "y": y, "yaw_deg": yaw_deg},
            "regions": [{"color": color, "offset": [0, 0, h / 2 if z is None else z], "width": w, "height": h}]}


def default_clutter():
    return [
        clutter("poster_orange", "orange_poster", 3.2, 1.2, 200, 0.6, 0.5, z=0.6),
        clutter("person_legs_1", "denim", -3.0, 0.9, 0, 0.35, 0.8),
        clutter("person_legs_2", "denim", 1.0, -2.5, 90, 0.35, 0.8),
        clutter("box_beige", "beige", -1.5, 2.4, -90, 0.6, 0.45),
        clutter("laptop_bag", "red_bag", 2.4, 2.3, -120, 0.4, 0.3),
        clutter("table_leg_dark", "dark_grey", -3.1, -1.6, 20, 0.8, 0.7),
    ]


def base_world(name, description):
    return {
        "format": "chromaplan-world", "version": 1, "name": name, "description": description,
        "field": {"length": L, "width": W, "border": BORDER, "wall_height": WALL_H},
        "colors": copy.deepcopy(COLORS),
        "learn": {"colors": ["white", "green", "yellow", "blue", "pink"],
                  "time_limit_s": {"white": 40, "green": 30, "yellow": 40, "blue": 40, "pink": 40},
                  "rotation_threshold_deg": 360},
        "start": {"x": -0.5, "y": -0.4, "theta_deg": 0},
        "illumination": copy.deepcopy(ILLUMINATIONS),
        "objects": [],
    }


def soccer(name, description, goals=None, beacons=None, start=None, extra_clutter=None):
    w = base_world(name, description)
    w["objects"] = field_objects()
    w["objects"] += goals if goals is not None else [goal("goal_yellow", "yellow", HX + 0.15, 0, 180),
                                                     goal("goal_blue", "blue", -HX - 0.15, 0, 0)]
    bx, by = 1.1, HY + 0.2
    w["objects"] += beacons if beacons is not None else [
        beacon("beacon_pink_yellow", "pink", "yellow", bx, by),
        beacon("beacon_yellow_pink", "yellow", "pink", bx, -by),
        beacon("beacon_pink_blue", "pink", "blue", -bx, by),
        beacon("beacon_blue_pink", "blue", "pink", -bx, -by),
    ]
    w["objects"] += default_clutter() + (extra_clutter or [])
    if start:
        w["start"] = {"x": start[0], "y": start[1], "theta_deg": start[2]}
    return w


def write(rel, world):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(world, f, indent=2)
        f.write("\n")


def std_beacons(bx=1.1, by=HY + 0.2):
    return [beacon("beacon_pink_yellow", "pink", "yellow", bx, by), beacon("beacon_yellow_pink", "yellow", "pink", bx, -by),
            beacon("beacon_pink_blue", "pink", "blue", -bx, by), beacon("beacon_blue_pink", "blue", "pink", -bx, -by)]


def main():
    write("default.json", soccer("default", "Legged-league field (4.4 x 2.9 m), two goals, four two-band beacons, "
                                            "white lines and walls, clutter beyond the walls. Start near the centre."))

    adv = [
        ("a01_long_first_move", "Start in the far blue-side corner facing the wall: the first useful view is a long "
         "walk away, so slippage accumulates before anything is known (the paper's worst case).",
         dict(start=(-2.1, -1.3, -135))),
        ("a02_facing_away", "Start at the side line facing out of the field towards the clutter: the first frames "
         "show only background colors close to the model colors.", dict(start=(0.3, 1.35, 90))),
        ("a03_min_distance_cluster", "All four beacons clustered round the centre circle, 620 mm apart footprint to "
         "footprint (just above the 600 mm limit): candidate regions crowd each other and block the straight paths.",
         dict(beacons=std_beacons(bx=0.36, by=0.36), start=(-1.0, -0.8, 0))),
        ("a04_goals_on_sides", "Goals moved to the side borders facing across the field: the field's long axis no "
         "longer points at a goal and the canonical views are short.",
         dict(goals=[goal("goal_yellow", "yellow", 0.9, HY + 0.15, -90), goal("goal_blue", "blue", -0.9, -HY - 0.15, 90)],
              beacons=std_beacons(bx=2.0, by=1.1))),
        ("a05_beacons_at_goal_posts", "Beacons moved beside the goals, 630 mm from the goal footprints: the yellow "
         "and blue bands appear right next to the goal of the same color, so a region of the right color can be the "
         "wrong object.",
         dict(beacons=[beacon("beacon_pink_yellow", "pink", "yellow", HX + 0.15, 1.08),
                       beacon("beacon_yellow_pink", "yellow", "pink", HX + 0.15, -1.08),
                       beacon("beacon_pink_blue", "pink", "blue", -HX - 0.15, 1.08),
                       beacon("beacon_blue_pink", "blue", "pink", -HX - 0.15, -1.08)])),
        ("a06_corner_beacons", "Beacons in the four carpet corners, far from the start and from each other: every "
         "pink view is a long walk.", dict(beacons=std_beacons(bx=2.4, by=1.65))),
        ("a07_one_sided_beacons", "All four beacons on the yellow half: learning pink needs the yellow goal side only, "
         "blue must be learnt from the far goal.",
         dict(beacons=[beacon("beacon_pink_yellow", "pink", "yellow", 0.6, HY + 0.2),
                       beacon("beacon_yellow_pink", "yellow", "pink", 0.6, -HY - 0.2),
                       beacon("beacon_pink_blue", "pink", "blue", 1.7, HY + 0.2),
                       beacon("beacon_blue_pink", "blue", "pink", 1.7, -HY - 0.2)])),
        ("a08_start_in_goal_mouth", "Start inside the yellow goal mouth facing the back panel: the goal overfills the "
         "image, so its projected size matches no candidate until the robot backs off.",
         dict(start=(2.05, 0.0, 0))),
        ("a09_start_against_wall", "Start 20 cm from the south wall facing it: the white wall fills the view and "
         "hides the field.", dict(start=(-1.6, -1.6, -90))),
        ("a10_mirrored", "Goals exchanged (yellow on -x, blue on +x) with beacons to match, start on the far side: "
         "nothing in the plan may assume the default geometry.",
         dict(goals=[goal("goal_yellow", "yellow", -HX - 0.15, 0, 0), goal("goal_blue", "blue", HX + 0.15, 0, 180)],
              beacons=[beacon("beacon_pink_yellow", "pink", "yellow", -1.1, HY + 0.2),
                       beacon("beacon_yellow_pink", "yellow", "pink", -1.1, -HY - 0.2),
                       beacon("beacon_pink_blue", "pink", "blue", 1.1, HY + 0.2),
                       beacon("beacon_blue_pink", "blue", "pink", 1.1, -HY - 0.2)], start=(1.5, 0.8, 180))),
        ("a11_heavy_clutter", "Dense clutter close to the walls whose colors sit near the model colors (orange near "
         "yellow and pink, denim near blue, beige near white).",
         dict(extra_clutter=[clutter("poster_orange_2", "orange_poster", 2.9, -0.6, 180, 0.7, 0.5, z=0.35),
                             clutter("poster_orange_3", "orange_poster", -2.9, 0.5, 0, 0.7, 0.5, z=0.35),
                             clutter("person_legs_3", "denim", -2.85, -0.45, 0, 0.35, 0.8),
                             clutter("person_legs_4", "denim", 0.2, 2.1, -90, 0.35, 0.8),
                             clutter("box_beige_2", "beige", 1.8, -2.1, 90, 0.8, 0.5),
                             clutter("box_beige_3", "beige", -0.5, -2.1, 90, 0.8, 0.5)])),
        ("a12_small_goals", "Goals shrunk to 0.5 x 0.2 m: fewer goal pixels per frame and a tighter size check.",
         dict(goals=[goal("goal_yellow", "yellow", HX + 0.15, 0, 180, width=0.5, height=0.2),
                     goal("goal_blue", "blue", -HX - 0.15, 0, 0, width=0.5, height=0.2)])),
        ("a13_diagonal_goals", "Goals in diagonally opposite corners, angled towards the centre: views are oblique and "
         "the paths cross the field.",
         dict(goals=[goal("goal_yellow", "yellow", HX - 0.1, 1.1, 205), goal("goal_blue", "blue", -HX + 0.1, -1.1, 25)])),
        ("a14_long_tour", "Start in the yellow-side corner with every beacon at the blue end: each color after the "
         "first needs a long walk, so the schedule's time limits bite.",
         dict(beacons=[beacon("beacon_pink_yellow", "pink", "yellow", -1.6, HY + 0.2),
                       beacon("beacon_yellow_pink", "yellow", "pink", -1.6, -HY - 0.2),
                       beacon("beacon_pink_blue", "pink", "blue", -0.5, HY + 0.2),
                       beacon("beacon_blue_pink", "blue", "pink", -0.5, -HY - 0.2)], start=(2.0, 1.3, 45))),
        ("a15_backwards_start", "Start at the blue goal facing it, in the blue penalty box, with the beacons far: "
         "the robot must turn fully before the field is in view.", dict(start=(-1.8, 0.2, 180))),
    ]
    for name, desc, kw in adv:
        write("adversarial/%s.json" % name, soccer(name, desc, **kw))

    for il in ILLUMINATIONS[1:]:
        w = soccer("default_" + il["name"], "The default world with the '%s' illumination as its default." % il["name"])
        w["illumination"] = [copy.deepcopy(il)] + [copy.deepcopy(x) for x in ILLUMINATIONS if x["name"] != il["name"]]
        write("illumination/%s.json" % il["name"], w)

    # Color swap: pink and blue exchanged on every object. Names are labels, so the
    # "blue" goal is now pink and the beacons' pink bands are blue.
    sw = soccer("swapped_pink_blue", "The default world with pink and blue exchanged on every object: the goal at -x "
                                     "is pink, beacon bands that were pink are blue.")
    for o in sw["objects"]:
        for r in o["regions"]:
            r["color"] = {"pink": "blue", "blue": "pink"}.get(r["color"], r["color"])
        o["id"] = o["id"].replace("pink", "TMP").replace("blue", "pink").replace("TMP", "blue")
    write("swapped_pink_blue.json", sw)

    write("home_room.json", home_room())


def home_room():
    w = base_world("home_room", "A 4 x 3.5 m living room: beige floor, colored wall panels, a sofa and a table. "
                                "The robot learns floor, red, blue, yellow and white.")
    w["field"] = {"length": 4.0, "width": 3.5, "border": 0.1, "wall_height": 0.5}
    w["colors"] = [
        {"name": "floor", "reflectance": [0.55, 0.40, 0.25], "display": [150, 100, 60]},
        {"name": "red", "reflectance": [0.70, 0.10, 0.10], "display": [220, 30, 30]},
        {"name": "blue", "reflectance": [0.08, 0.20, 0.60], "display": [0, 80, 255]},
        {"name": "yellow", "reflectance": [0.80, 0.70, 0.10], "display": [255, 220, 0]},
        {"name": "white", "reflectance": [0.82, 0.82, 0.80], "display": [255, 255, 255]},
        {"name": "wall_paint", "reflectance": [0.60, 0.60, 0.56], "display": [170, 170, 160], "background": True},
        {"name": "sofa_grey", "reflectance": [0.25, 0.25, 0.28], "display": [70, 70, 80], "background": True},
    ]
    w["learn"] = {"colors": ["floor", "white", "red", "blue", "yellow"], "time_limit_s": 40,
                  "rotation_threshold_deg": 360}
    hx, hy = 2.0 + 0.1, 1.75 + 0.1
    objs = [{"id": "floor", "kind": "carpet", "pose": {"x": 0, "y": 0, "yaw_deg": 0},
             "regions": [flat("floor", 0, 0, 2 * hy, 2 * hx, z=0.0)]}]
    for oid, x, y, yaw, width in (("wall_east", hx, 0, 180, 2 * hy), ("wall_west", -hx, 0, 0, 2 * hy),
                                  ("wall_north", 0, hy, -90, 2 * hx), ("wall_south", 0, -hy, 90, 2 * hx)):
        objs.append({"id": oid, "kind": "border", "pose": {"x": x, "y": y, "yaw_deg": yaw},
                     "regions": [{"color": "wall_paint", "offset": [0, 0, 0.25], "width": width, "height": 0.5}]})
    objs += [
        {"id": "panel_red", "kind": "panel", "pose": {"x": hx - 0.02, "y": 0.6, "yaw_deg": 180},
         "regions": [{"color": "red", "offset": [0, 0, 0.25], "width": 0.6, "height": 0.3}]},
        {"id": "panel_blue", "kind": "panel", "pose": {"x": -hx + 0.02, "y": -0.5, "yaw_deg": 0},
         "regions": [{"color": "blue", "offset": [0, 0, 0.25], "width": 0.8, "height": 0.25}]},
        {"id": "panel_yellow", "kind": "panel", "pose": {"x": 0.3, "y": hy - 0.02, "yaw_deg": -90},
         "regions": [{"color": "yellow", "offset": [0, 0, 0.3], "width": 0.45, "height": 0.45}]},
        {"id": "table", "kind": "furniture", "pose": {"x": -0.8, "y": 0.9, "yaw_deg": -30},
         "regions": [{"color": "white", "offset": [0, 0, 0.2], "width": 0.7, "height": 0.4},
                     {"color": "white", "offset": [0, 0, 0.4], "tilt_deg": 90, "width": 0.7, "height": 0.5}]},
        {"id": "sofa", "kind": "clutter", "pose": {"x": 1.0, "y": -1.5, "yaw_deg": 90},
         "regions": [{"color": "sofa_grey", "offset": [0, 0, 0.2], "width": 1.6, "height": 0.4}]},
    ]
    w["objects"] = objs
    w["start"] = {"x": 0.0, "y": 0.0, "theta_deg": 0}
    return w


if __name__ == "__main__":
    main()
