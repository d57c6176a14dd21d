#!/usr/bin/env python3
"""Generates the bundled scenes in scenes/ (run from anywhere; overwrites them). Grid
buildings of any size come from `snav grid` (docs/cli.md), not from here.

Every room is a rectangle [x0, x1] x [y0, y1] in a building frame; walls between rooms are
0.2 m thick, so neighbouring rooms' contours are 0.2 m apart and each doorway sits in that
gap. Planes are written as S-Graphs writes them: n.p + d = 0 with d <= 0, so the sign of a
normal says nothing about the inside. The realistic scene rotates the building a few
degrees, tilts each plane a little and adds centimetre noise, as real S-Graphs output.
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.dirname(HERE)


class Building:
    def __init__(self, rotation_deg=0.0, pivot=(0.0, 0.0), tilt_deg=0.0, offset_noise=0.0, seed=0):
        self.rooms = []  # (id, name, x0, x1, y0, y1, kind) kind: room | xcorr | ycorr
        self.doors = []  # (id, r1, r2, x, y, width)
        self.rot = math.radians(rotation_deg)
        self.pivot = pivot
        self.tilt = math.radians(tilt_deg)
        self.noise = offset_noise
        self.rng = random.Random(seed)
        self.next_plane = 1000

    def room(self, rid, name, x0, x1, y0, y1, kind="room"):
        self.rooms.append((rid, name, x0, x1, y0, y1, kind))

    def door(self, did, r1, r2, x, y, width=0.9):
        self.doors.append((did, r1, r2, x, y, width))

    def tf(self, x, y):
        px, py = self.pivot
        c, s = math.cos(self.rot), math.sin(self.rot)
        return (px + c * (x - px) - s * (y - py), py + s * (x - px) + c * (y - py))

    def plane(self, angle, x, y):
        """Plane with normal at `angle` (building frame) through building point (x, y)."""
        a = angle + self.rot + self.rng.uniform(-self.tilt, self.tilt)
        nx, ny = math.cos(a), math.sin(a)
        px, py = self.tf(x, y)
        d = -(nx * px + ny * py) + self.rng.uniform(-self.noise, self.noise)
        if d > 0:
            nx, ny, d = -nx, -ny, -d
        self.next_plane += 1
        return {"id": self.next_plane, "nx": nx, "ny": ny, "nz": 0.0, "d": d}

    def room_planes(self, r):
        rid, name, x0, x1, y0, y1, kind = r
        xm, ym = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        xp = [self.plane(0.0, x0, ym), self.plane(0.0, x1, ym)] if kind in ("room", "xcorr") else []
        yp = [self.plane(math.pi / 2, xm, y0), self.plane(math.pi / 2, xm, y1)] if kind in ("room", "ycorr") else []
        return xp, yp


def num(v):
    return f"{v:.6f}".rstrip("0").rstrip(".") if isinstance(v, float) else str(v)


def plane_yaml(p, indent, extras=False):
    s = f"{indent}- {{id: {p['id']}, nx: {num(p['nx'])}, ny: {num(p['ny'])}, nz: 0.0, d: {num(p['d'])}"
    if extras:
        s += ", plane_orientation: {x: 0.0, y: 0.0, z: 0.0}, plane_points: [], data_source: 'lidar'"
    return s + "}\n"


def rooms_yaml(b, extras=False, only=None):
    out = ""
    for r in b.rooms:
        rid, name, x0, x1, y0, y1, kind = r
        if only is not None and rid not in only:
            continue
        cx, cy = b.tf(0.5 * (x0 + x1), 0.5 * (y0 + y1))
        neigh = sorted({d[2] if d[1] == rid else d[1] for d in b.doors if rid in (d[1], d[2])})
        xp, yp = b.room_planes(r)
        out += f"  - id: {rid}\n"
        if name and not extras:
            out += f"    name: {name}\n"
        out += f"    neighbour_ids: [{', '.join(map(str, neigh))}]\n"
        out += f"    room_length: {{x: {num(x1 - x0)}, y: {num(y1 - y0)}, z: 0.0}}\n"
        out += f"    room_center:\n      position: {{x: {num(cx)}, y: {num(cy)}, z: 0.0}}\n"
        out += "      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}\n"
        if extras:
            out += f"    cluster_center:\n      position: {{x: {num(cx)}, y: {num(cy)}, z: 0.0}}\n"
            out += "      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}\n"
            out += "    cluster_array:\n      markers: []\n"
        out += "    x_planes:\n" if xp else "    x_planes: []\n"
        for p in xp:
            out += plane_yaml(p, "      ", extras)
        out += "    y_planes:\n" if yp else "    y_planes: []\n"
        for p in yp:
            out += plane_yaml(p, "      ", extras)
        if extras:
            out += "    planes: []\n"
    return out


def doors_yaml(b):
    out = "doorways:\n"
    for did, r1, r2, x, y, w in b.doors:
        px, py = b.tf(x, y)
        px += b.rng.uniform(-b.noise, b.noise)
        py += b.rng.uniform(-b.noise, b.noise)
        out += f"  - {{id: {did}, room1_id: {r1}, room2_id: {r2}, door_pos_w: {{x: {num(px)}, y: {num(py)}, z: 0.0}}, width: {num(w)}}}\n"
    return out


def write(path, text):
    full = os.path.join(SCENES, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(text)
    print("wrote", full)


def paper_layout(b):
    """17 m x 15 m, 8 rooms, 10 doorways, three independent cycles (like the paper's map)."""
    b.room(1, "kitchen", 0.0, 5.9, 0.0, 6.0)
    b.room(2, "lobby", 6.1, 10.9, 0.0, 6.0)
    b.room(3, "office", 11.1, 17.0, 0.0, 6.0)
    b.room(4, "corridor", 0.0, 17.0, 6.2, 7.8, kind="ycorr")
    b.room(5, "lab", 0.0, 4.9, 8.0, 15.0)
    b.room(6, "storage", 5.1, 9.9, 8.0, 15.0)
    b.room(7, "meeting", 10.1, 13.9, 8.0, 15.0)
    b.room(8, "lounge", 14.1, 17.0, 8.0, 15.0)
    b.door(100, 1, 2, 6.0, 3.0)
    b.door(101, 2, 3, 11.0, 1.5)
    b.door(102, 1, 4, 3.0, 6.1)
    b.door(103, 2, 4, 8.5, 6.1, 1.0)
    b.door(104, 3, 4, 15.5, 6.1)
    b.door(105, 4, 5, 2.0, 7.9)
    b.door(106, 4, 7, 12.0, 7.9, 1.0)
    b.door(107, 5, 6, 5.0, 12.5)
    b.door(108, 6, 7, 10.0, 13.5)
    b.door(109, 7, 8, 14.0, 11.0)


def paper():
    b = Building()
    paper_layout(b)
    head = ("# The default scene: a synthetic map like the S-Nav paper's evaluation map.\n"
            "# 17 m x 15 m, 8 rooms (one a corridor), 10 doorways, walls 0.2 m thick.\n"
            "# Generated by scenes/tools/make_scenes.py.\n"
            "header: {frame_id: map}\ndefault_door_width: 0.9\nwall_height: 2.5\nrooms:\n")
    write("snav_paper.yaml", head + rooms_yaml(b) + doors_yaml(b))


def realistic():
    """The paper layout as S-Graphs would output it: a raw `ros2 topic echo` stream."""
    b = Building(rotation_deg=3.0, pivot=(8.5, 7.5), tilt_deg=0.3, offset_noise=0.015, seed=7)
    paper_layout(b)
    hdr = ("header:\n  stamp:\n    sec: {s}\n    nanosec: 120000000\n  frame_id: map\n")
    text = ("# Raw `ros2 topic echo /s_graphs/all_map_rooms_data` as S-Graphs prints it: a stream of\n"
            "# messages, each closed by ---; the last whole one is the map. The building is rotated\n"
            "# 3 degrees, planes tilt up to 0.3 degrees and carry 1.5 cm of noise.\n"
            "# Doorways have no S-Graphs message: they come from doorways.yaml beside this file.\n"
            "# Generated by scenes/tools/make_scenes.py.\n")
    text += hdr.format(s=1700000000) + "rooms:\n" + rooms_yaml(b, extras=True, only={1, 2, 4}) + "---\n"
    b.rng = random.Random(7)  # the same noise for the later, complete message
    b.next_plane = 1000
    text += hdr.format(s=1700000012) + "rooms:\n" + rooms_yaml(b, extras=True) + "---\n"
    write("sgraphs_realistic/rooms_echo.yaml", text)
    write("sgraphs_realistic/doorways.yaml",
          "# Doorways of sgraphs_realistic/rooms_echo.yaml, as S-Graphs' DoorWays struct plus a width.\n"
          + doors_yaml(b))


def large():
    """Two wings of 20 rooms each on a corridor, joined by a hall: 43 rooms, 59 doorways."""
    b = Building()
    rid, did = 1, 1000
    wings = [("a", 0.0), ("b", 58.2)]
    corridors = {}
    for wname, x0 in wings:
        cid = rid
        b.room(cid, f"corridor_{wname}", x0, x0 + 49.8, 10.2, 11.8, kind="ycorr")
        corridors[wname] = cid
        rid += 1
        south, north = [], []
        for k in range(10):
            rx0 = x0 + 5.0 * k
            b.room(rid, f"{wname}_s{k}", rx0, rx0 + 4.8, 0.0, 10.0)
            b.door(did, rid, cid, rx0 + 2.4, 10.1)
            south.append(rid)
            rid += 1
            did += 1
            b.room(rid, f"{wname}_n{k}", rx0, rx0 + 4.8, 12.0, 22.0)
            b.door(did, cid, rid, rx0 + 1.2 + 0.4 * (k % 4), 11.9)
            north.append(rid)
            rid += 1
            did += 1
        # Side doors between some neighbours: cycles through the rooms.
        for k in range(0, 9, 3):
            b.door(did, south[k], south[k + 1], x0 + 5.0 * k + 4.9, 5.0)
            did += 1
            b.door(did, north[k + 1], north[k + 2], x0 + 5.0 * (k + 1) + 4.9, 17.0)
            did += 1
    hall = rid
    b.room(hall, "hall", 50.0, 58.0, 0.0, 22.0)
    b.door(did, corridors["a"], hall, 49.9, 11.0, 1.2)
    b.door(did + 1, hall, corridors["b"], 58.1, 11.0, 1.2)
    b.door(did + 2, hall, corridors["a"] + 20, 49.9, 17.0)  # a_n9
    b.door(did + 3, hall, corridors["b"] + 1, 58.1, 5.0)    # b_s0
    head = ("# A large building for scaling figures: two wings of 20 rooms on a corridor each,\n"
            "# joined by a hall; 108 m x 22 m. Generated by scenes/tools/make_scenes.py.\n"
            "header: {frame_id: map}\ndefault_door_width: 0.9\nwall_height: 3.0\nrooms:\n")
    write("large_building.yaml", head + rooms_yaml(b) + doors_yaml(b))


def graph_dump():
    """A 3 x 2 block of finite rooms as situational_graphs_reasoning_msgs/Graph."""
    b = Building(rotation_deg=-2.0, pivot=(6.0, 4.0), tilt_deg=0.2, offset_noise=0.01, seed=3)
    names = ["hallway", "bedroom", "bathroom", "study", "living", "dining"]
    k = 0
    for j in range(2):
        for i in range(3):
            b.room(1 + k, names[k], 4.1 * i, 4.1 * i + 3.9, 4.1 * j, 4.1 * j + 3.9)
            k += 1
    b.door(20, 1, 2, 4.0, 2.0)
    b.door(21, 2, 3, 8.1, 1.0)
    b.door(22, 1, 4, 1.5, 4.0)
    b.door(23, 2, 5, 6.0, 4.0)
    b.door(24, 4, 5, 4.0, 6.0)
    b.door(25, 5, 6, 8.1, 6.5)
    b.door(26, 3, 6, 10.0, 4.0)
    text = ("# The S-Graphs scene graph as `ros2 topic echo` prints situational_graphs_reasoning_msgs/Graph.\n"
            "# Generated by scenes/tools/make_scenes.py.\nname: Prior\nnodes:\n")
    edges = []
    eid = 1
    for r in b.rooms:
        rid, name, x0, x1, y0, y1, kind = r
        xp, yp = b.room_planes(r)
        for p in xp + yp:
            text += (f"- id: {p['id']}\n  type: Plane\n  attributes:\n  - name: Geometric_info\n"
                     f"    str_value: ''\n    fl_value: [{num(p['nx'])}, {num(p['ny'])}, 0.0, {num(p['d'])}]\n")
            edges.append((rid, p["id"]))
        cx, cy = b.tf(0.5 * (x0 + x1), 0.5 * (y0 + y1))
        text += (f"- id: {rid}\n  type: Finite Room\n  attributes:\n  - name: Geometric_info\n"
                 f"    str_value: ''\n    fl_value: [{num(cx)}, {num(cy)}, 0.0]\n"
                 f"  - name: name\n    str_value: {name}\n    fl_value: []\n")
    for did, r1, r2, x, y, w in b.doors:
        px, py = b.tf(x, y)
        text += (f"- id: {did}\n  type: Doorway\n  attributes:\n  - name: Geometric_info\n"
                 f"    str_value: ''\n    fl_value: [{num(px)}, {num(py)}, 0.0]\n")
        edges.append((did, r1))
        edges.append((r2, did))  # S-Graphs does not keep one direction
    text += "- id: 90\n  type: Floor\n  attributes:\n  - name: Geometric_info\n    str_value: ''\n    fl_value: [6.0, 4.0, 0.0]\n"
    text += "edges:\n"
    for a, c in edges:
        text += f"- origin_node: {a}\n  target_node: {c}\n  edge_id: {eid}\n  attributes: []\n"
        eid += 1
    text += "---\n"
    write("graph/apartment_graph.yaml", text)


if __name__ == "__main__":
    paper()
    realistic()
    large()
    graph_dump()
