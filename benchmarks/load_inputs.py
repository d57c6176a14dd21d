#!/usr/bin/env python3
"""Inputs of 1x to 8x size for benchmarks/load_cost.sh, written into a folder.

  benchmarks/load_inputs.py DIR [--corners 1000] [--poses 8000] [--scales 1,2,4,8]

room_<s>x.yaml: a 20 x 20 m room whose south wall is a sawtooth of s x CORNERS corners
(1 cm teeth) beside a plain room, joined by one doorway; path_<s>x.{yaml,json,csv}: one
path of s x POSES waypoints as `ros2 topic echo --once /plan` prints a nav_msgs/Path, as
JSON (Nav2's poses) and as CSV.
"""
import argparse
import math
import os


def room(corners):
    saw = [(20.0 * i / (corners + 1), 0.01 if i % 2 else 0.0) for i in range(1, corners + 1)]
    pts = [(0.0, 0.0)] + saw + [(20.0, 20.0), (0.0, 20.0)]
    return ("rooms:\n  - id: 1\n    contour: [" + ", ".join("[%.6f, %.2f]" % p for p in pts) +
            "]\n  - {id: 2, contour: [[20.2, 0], [24, 0], [24, 20], [20.2, 20]]}\n"
            "doorways: [{id: 100, room1_id: 1, room2_id: 2, door_pos_w: {x: 20.1, y: 10, z: 0},"
            " width: 0.9}]\n")


def waypoints(n):
    # A wavy line across the room, 1 mm to 2 mm apart.
    return [(0.5 + 19.0 * k / n, 10.0 + 5.0 * math.sin(k / 500.0)) for k in range(n)]


STAMP = "  stamp:\n    sec: 1700000000\n    nanosec: 123456789\n"


def nav2_echo(pts):
    out = ["header:\n" + STAMP + "  frame_id: map\nposes:\n"]
    for x, y in pts:
        out.append("- header:\n  " + STAMP.replace("\n  ", "\n    ") + "    frame_id: map\n"
                   "  pose:\n    position:\n      x: %.9f\n      y: %.9f\n      z: 0.0\n"
                   "    orientation:\n      x: 0.0\n      y: 0.0\n      z: 0.0\n      w: 1.0\n"
                   % (x, y))
    out.append("---\n")
    return "".join(out)


def nav2_json(pts):
    return ('{"header": {"frame_id": "map"}, "poses": [' + ", ".join(
        '{"header": {"frame_id": "map"}, "pose": {"position": {"x": %.9f, "y": %.9f, "z": 0.0},'
        ' "orientation": {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}}}' % p for p in pts) + "]}\n")


def csv(pts):
    return "x,y\n" + "".join("%.9f,%.9f\n" % p for p in pts)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--corners", type=int, default=1000)
    ap.add_argument("--poses", type=int, default=8000)
    ap.add_argument("--scales", default="1,2,4,8")
    a = ap.parse_args()
    os.makedirs(a.dir, exist_ok=True)
    for s in [int(v) for v in a.scales.split(",")]:
        with open(os.path.join(a.dir, "room_%dx.yaml" % s), "w") as f:
            f.write(room(s * a.corners))
        pts = waypoints(s * a.poses)
        for ext, text in (("yaml", nav2_echo(pts)), ("json", nav2_json(pts)), ("csv", csv(pts))):
            with open(os.path.join(a.dir, "path_%dx.%s" % (s, ext)), "w") as f:
                f.write(text)


if __name__ == "__main__":
    main()
