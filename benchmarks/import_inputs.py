#!/usr/bin/env python3
"""Generated inputs for the import scaling benchmark (BENCHMARKS.md, "Import time against
input size"): occupancy maps, BIM walls JSON and iS-Graphs CSV of a given size.

  import_inputs.py free-map N DIR       an all-free N x N map (DIR/map.yaml + map.pgm)
  import_inputs.py rooms-map N DIR      N x N cells of 4 m rooms (5 cm cells, 0.2 m walls,
                                        a 1 m door in every shared wall)
  import_inputs.py bim ROWS COLS FILE   a grid of 4 m rooms, 0.2 m walls, a 0.9 m door in
                                        every shared wall, as BIM walls JSON (drawn as
                                        tests/building/bim_plan_generator.h draws plans)
  import_inputs.py csv ROWS COLS FILE   the same plan as an iS-Graphs CSV (faces only, the
                                        walls stopping either side of each door)
"""
import json
import os
import sys

ROOM = 4.0     # metres between wall centre lines
WALL = 0.2     # metres
DOOR = 0.9     # metres (plans)
CELL = 0.05    # metres (maps)


def write_map(directory, n, pixels):
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, "map.pgm"), "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (n, n))
        f.write(pixels)
    with open(os.path.join(directory, "map.yaml"), "w") as f:
        f.write("image: map.pgm\nresolution: %g\norigin: [0, 0, 0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % CELL)


def free_map(n, directory):
    write_map(directory, n, b"\xfe" * (n * n))


def rooms_map(n, directory):
    period = int(round(ROOM / CELL))  # cells from wall to wall
    wall = int(round(WALL / CELL))    # cells of wall
    door = int(round(1.0 / CELL))     # cells of door
    lo = (period - door) // 2         # where a door starts along its room's side

    def outer(i):
        return i < wall or i >= n - wall

    def on_wall(i):
        return i % period < wall or outer(i)

    def in_door(i):
        return lo <= i % period < lo + door

    rows = {}
    for kind in ("room", "door", "wall", "outer"):
        out = bytearray()
        for x in range(n):
            if kind == "outer" or outer(x):
                v = 0
            elif kind == "wall":  # a wall between rooms, open at each room's door
                v = 0 if on_wall(x) or not in_door(x) else 254
            elif kind == "door":  # a row through the doors of the walls between rooms
                v = 254 if not on_wall(x) or not outer(x) else 0
            else:
                v = 0 if on_wall(x) else 254
            out.append(v)
        rows[kind] = bytes(out)
    image = bytearray()
    for y in range(n):
        if outer(y):
            image += rows["outer"]
        elif on_wall(y):
            image += rows["wall"]
        elif in_door(y):
            image += rows["door"]
        else:
            image += rows["room"]
    write_map(directory, n, bytes(image))


def plan_elements(rows, cols, with_doors):
    """A rows x cols grid as tests/building/bim_plan_generator.h draws a plan: each wall line
    whole, half its thickness longer at both ends (so walls overlap where they cross), cut
    around its doors; the doors as boxes (when with_doors)."""
    out = []
    tag = [1]
    room_id = lambda r, c: r * cols + c + 1

    def line(p, q, doors):
        length = abs(q[0] - p[0]) + abs(q[1] - p[1])
        u = ((q[0] - p[0]) / length, (q[1] - p[1]) / length)
        n = (-u[1], u[0])
        at = lambda s: (p[0] + u[0] * s + n[0] * WALL / 2, p[1] + u[1] * s + n[1] * WALL / 2)
        pieces = [(-WALL / 2, length + WALL / 2)]
        for mid, _, _ in doors:
            a, b = mid - DOOR / 2, mid + DOOR / 2
            pieces = [x for lo, hi in pieces
                      for x in ([(lo, hi)] if b <= lo or a >= hi else
                                ([(lo, a)] if a > lo else []) + ([(b, hi)] if b < hi else []))]
        for lo, hi in pieces:
            x, y = at(lo)
            out.append(dict(type="wall", TAG=tag[0], x=x, y=y, nx=n[0], ny=n[1], length=hi - lo))
            tag[0] += 1
        if with_doors:
            for mid, r1, r2 in doors:
                x, y = at(mid - DOOR / 2)
                out.append(dict(type="door", TAG=tag[0], x=x, y=y, nx=n[0], ny=n[1], length=DOOR,
                                r1=r1, r2=r2))
                tag[0] += 1

    for i in range(rows + 1):
        doors = [((c + 0.5) * ROOM, room_id(i - 1, c), room_id(i, c))
                 for c in range(cols)] if 0 < i < rows else []
        line((0.0, i * ROOM), (cols * ROOM, i * ROOM), doors)
    for j in range(cols + 1):
        doors = [((r + 0.5) * ROOM, room_id(r, j - 1), room_id(r, j))
                 for r in range(rows)] if 0 < j < cols else []
        line((j * ROOM, 0.0), (j * ROOM, rows * ROOM), doors)
    return out


def bim(rows, cols, path):
    elements = []
    for e in plan_elements(rows, cols, True):
        j = {"type": e["type"], "TAG": e["TAG"], "X-min": e["x"], "Y-min": e["y"],
             "Z-min": 0.0, "X-nor": e["nx"], "Y-nor": e["ny"], "Length": e["length"],
             "thickness": WALL}
        if e["type"] == "door":
            j["r1"], j["r2"] = e["r1"], e["r2"]
        elements.append(j)
    with open(path, "w") as f:
        json.dump(elements, f, indent=0)


def csv(rows, cols, path):
    lines = ["TAG,X-min,Y-min,Z-min,X-nor,Y-nor,Length,thickness"]
    walls = plan_elements(rows, cols, False)
    offset = 10 ** len(str(len(walls) + 1))
    for e in walls:
        # The face it is given on, and the opposite face, running back along it.
        tx, ty = e["ny"], -e["nx"]
        bx = e["x"] - e["nx"] * WALL + tx * e["length"]
        by = e["y"] - e["ny"] * WALL + ty * e["length"]
        lines.append("%d,%.6f,%.6f,0.1,%g,%g,%.6f,0" % (e["TAG"], e["x"], e["y"], e["nx"], e["ny"],
                                                       e["length"]))
        lines.append("%d,%.6f,%.6f,0.1,%g,%g,%.6f,0" % (offset + e["TAG"], bx, by, -e["nx"],
                                                       -e["ny"], e["length"]))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main(argv):
    if len(argv) == 4 and argv[1] in ("free-map", "rooms-map"):
        (free_map if argv[1] == "free-map" else rooms_map)(int(argv[2]), argv[3])
    elif len(argv) == 5 and argv[1] in ("bim", "csv"):
        (bim if argv[1] == "bim" else csv)(int(argv[2]), int(argv[3]), argv[4])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
