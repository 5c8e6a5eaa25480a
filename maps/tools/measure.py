#!/usr/bin/env python3
"""Make and measure the shipped maps (maps/*.wkt).

    python3 maps/tools/measure.py generate        # rewrite the eight .wkt files from the designs
    python3 maps/tools/measure.py [FILE.wkt ...]  # measure (default: every maps/*.wkt)
    python3 maps/tools/measure.py sketch FILE.wkt [CELL_M]  # ASCII picture with the path
    python3 maps/tools/measure.py scale FILE.wkt FACTOR OUT.wkt  # every coordinate times FACTOR

Measuring checks that each file parses, is valid and has its start and goal inside the free
space eroded by the object's clearance (0.821 m = pallet half-diagonal 0.721 m + the paper's
0.1 m margin) in one connected piece, then reports the shortest path of the object's centre
inside that eroded region (visibility graph over its reflex vertices plus start and goal,
Dijkstra), the narrowest passage (bisection on an opening test, see min_passage_width) and
the vertex count. Only the standard library and osgeo.ogr (Debian's python3-gdal).
Exit status 1 when a check fails.
"""
import heapq
import math
import os
import re
import sys

try:
    from osgeo import ogr
except ImportError:  # a pyenv python shadows Debian's, which is the one that has python3-gdal
    if os.environ.get("TSD_MEASURE_REEXEC") or not os.path.exists("/usr/bin/python3"):
        raise
    os.environ["TSD_MEASURE_REEXEC"] = "1"
    os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)

ogr.UseExceptions()

MAPS_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLEARANCE = 0.721 + 0.1  # m, object centre to walls: pallet half-diagonal + ε_margin
QUAD_SEGS = 8            # chords per quarter circle when buffering (≤ 4 mm short of each arc)
MIN_WALL_DIST = 1.2      # m, start and goal to every wall
MIN_PASSAGE = 2.5        # m


# The designs.

def corridor():
    """A 23 m x 3 m corridor with one shallow 1 m dog-leg (18.4 deg) in the middle."""
    ring = [(0, 0), (11, 0), (14, 1), (23, 1), (23, 4), (14, 4), (11, 3), (0, 3)]
    return ring, (1.5, 1.5), (21.5, 2.5)


def simple_polygon():
    """Three bends: east along a 3 m corridor, a 45 deg ramp north-east, north, then west
    into a 3.5 m wide end room."""
    ring = [(0, 0), (7, 0), (11.5, 4.5), (11.5, 12), (3, 12), (3, 8.5), (8.5, 8.5), (8.5, 6),
            (5.5, 3), (0, 3)]
    return ring, (1.5, 1.5), (4.5, 10.5)


def complex_polygon():
    """A winding corridor from a centreline: turns of 18-90 deg, widths 3-3.5 m (mitred walls)."""
    # (x, y, width of the leg that ends here)
    centre = [(0, 1.5, None), (7, 1.5, 3.0), (11, 5.5, 3.4), (8.5, 10.5, 2.9), (13, 15, 3.2),
              (19, 15, 3.0), (19, 8, 3.0), (23.5, 3.5, 3.4), (28, 8, 3.4), (30.5, 13, 3.0),
              (27, 16.5, 3.4)]
    return offset_ring(centre), inset(centre[0], centre[1]), inset(centre[-1], centre[-2])


def inset(end, nxt, d=1.5):
    """The point d along the centreline from its end cap."""
    L = math.dist(end[:2], nxt[:2])
    return (snap(end[0] + (nxt[0] - end[0]) * d / L), snap(end[1] + (nxt[1] - end[1]) * d / L))


def maze():
    """A maze-shaped environment: one winding 3 m corridor on the 4 m grid of maze_grid (1 m
    walls) from the lower-left to the upper-right cell, 32 cell steps in 20 legs of 1-4 cells
    (19 turns of 90 deg), and 13 dead-end branches of 1-4 cells off it (15 dead ends).
    Unlike on maze_grid, the paper's midpoint graph (Algorithm 2) connects start and goal
    here: the route came from a seeded search and the pockets from greedy growth, each step
    kept only if that graph still connected; `tsdplan --method paper` checked the result."""
    moves = {"E": (1, 0), "W": (-1, 0), "N": (0, 1), "S": (0, -1)}
    route = "ENWNNNENWNEEEESSSESSSENENNNWNENN"  # cell steps from cell (0, 0) to (7, 7)
    pockets = [((0, 2), "EE"), ((0, 3), "E"), ((1, 4), "E"), ((2, 4), "S"), ((2, 4), "N"),
               ((1, 6), "NW"), ((2, 6), "N"), ((3, 6), "S"), ((3, 6), "NE"), ((4, 6), "E"),
               ((4, 4), "WS"), ((5, 2), "WW"), ((5, 1), "W"), ((4, 1), "WS"), ((4, 1), "S"),
               ((7, 6), "W"), ((7, 7), "WW")]  # (cell carved before, steps into new cells)
    carved, edges = {(0, 0)}, []

    def carve(cell, steps):
        assert cell in carved, cell
        for m in steps:
            nxt = (cell[0] + moves[m][0], cell[1] + moves[m][1])
            assert nxt not in carved and 0 <= min(nxt) and max(nxt) < 8, nxt  # a tree: no holes
            carved.add(nxt)
            edges.append((cell, nxt))
            cell = nxt
        return cell

    goal_cell = carve((0, 0), route)
    for cell, steps in pockets:
        carve(cell, steps)
    return cell_maze(sorted(carved), edges, (0, 0), goal_cell)


def maze_grid(cols=8, rows=8, seed=20):
    """A corridor maze: 3 m corridors on a 4 m grid (1 m walls), a spanning tree carved by
    a seeded depth-first search, so it has dead ends and no loops (hence no holes)."""
    state = [seed]

    def rand_below(n):  # a fixed LCG, so the maze does not depend on Python's random
        state[0] = (state[0] * 1103515245 + 12345) % 2**31
        return (state[0] >> 8) % n

    seen, edges, stack = {(0, 0)}, [], [(0, 0)]
    while stack:
        c, r = stack[-1]
        nbrs = [(c + dc, r + dr) for dc, dr in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= c + dc < cols and 0 <= r + dr < rows and (c + dc, r + dr) not in seen]
        if not nbrs:
            stack.pop()
            continue
        n = nbrs[rand_below(len(nbrs))]
        seen.add(n)
        edges.append(((c, r), n))
        stack.append(n)
    cells = [(c, r) for c in range(cols) for r in range(rows)]
    return cell_maze(cells, edges, (0, 0), (cols - 1, rows - 1))


def cell_maze(cells, edges, start_cell, goal_cell, pitch=4, width=3):
    """The union of width x width cell squares on a pitch grid and the (pitch - width) strips
    joining the cells of each edge; start and goal at the centres of their cells."""
    boxes = [(c * pitch, r * pitch, c * pitch + width, r * pitch + width) for c, r in cells]
    for (c1, r1), (c2, r2) in edges:
        c, r = min(c1, c2), min(r1, r2)
        if c1 != c2:
            boxes.append((c * pitch + width, r * pitch, c * pitch + pitch, r * pitch + width))
        else:
            boxes.append((c * pitch, r * pitch + width, c * pitch + width, r * pitch + pitch))
    union = ogr.Geometry(ogr.wkbMultiPolygon)
    for x0, y0, x1, y1 in boxes:
        union.AddGeometry(polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)]))
    merged = union.UnionCascaded()
    # one polygon without holes: the edges must form a tree of cells
    assert merged.GetGeometryName() == "POLYGON" and merged.GetGeometryCount() == 1
    ring = drop_collinear(merged.GetGeometryRef(0).GetPoints()[:-1])
    centre = lambda cell: (cell[0] * pitch + width / 2, cell[1] * pitch + width / 2)
    return ring, centre(start_cell), centre(goal_cell)


def sle(side):
    h = side / 2
    d = round(0.7 * h / math.sqrt(2) * 2) / 2  # 0.7 L/2 along the diagonal, to the half metre
    return [(-h, -h), (h, -h), (h, h), (-h, h)], (-d, -d), (0.0, 0.0)


DESIGNS = {"corridor": corridor, "simple_polygon": simple_polygon,
           "complex_polygon": complex_polygon, "maze": maze, "maze_grid": maze_grid,
           "sle6": lambda: sle(6), "sle8": lambda: sle(8), "sle12": lambda: sle(12)}


# Geometry helpers.

def polygon(ring):
    lr = ogr.Geometry(ogr.wkbLinearRing)
    for x, y in list(ring) + [ring[0]]:
        lr.AddPoint_2D(x, y)
    p = ogr.Geometry(ogr.wkbPolygon)
    p.AddGeometry(lr)
    return p


def segment(a, b):
    s = ogr.Geometry(ogr.wkbLineString)
    s.AddPoint_2D(*a)
    s.AddPoint_2D(*b)
    return s


def point(p):
    g = ogr.Geometry(ogr.wkbPoint)
    g.AddPoint_2D(*p)
    return g


def drop_collinear(ring):
    out = []
    n = len(ring)
    for i in range(n):
        a, b, c = ring[i - 1], ring[i], ring[(i + 1) % n]
        if abs((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])) > 1e-9:
            out.append(b)
    return out


def offset_ring(centre):
    """Walls of a corridor along a centreline: each side offset by half the leg's width,
    joined with mitres, snapped to the half metre (so widths come out within ~0.3 m)."""
    left, right = [], []
    n = len(centre)
    for i in range(n):
        x, y = centre[i][:2]
        normals = []
        for j in (i, i + 1):  # legs ending at i and starting at i
            if 1 <= j < n:
                (x0, y0), (x1, y1), w = centre[j - 1][:2], centre[j][:2], centre[j][2]
                L = math.hypot(x1 - x0, y1 - y0)
                normals.append((-(y1 - y0) / L * w / 2, (x1 - x0) / L * w / 2))
        if len(normals) == 1:
            ox, oy = normals[0]
        else:  # mitre: the point at distance w_in/2 from one wall line and w_out/2 from the other
            (ax, ay), (bx, by) = normals
            ox, oy = solve_mitre(ax, ay, bx, by)
        left.append((snap(x + ox), snap(y + oy)))
        right.append((snap(x - ox), snap(y - oy)))
    return right + left[::-1]


def solve_mitre(ax, ay, bx, by):
    # o . a = |a|^2 and o . b = |b|^2
    det = ax * by - ay * bx
    ra, rb = ax * ax + ay * ay, bx * bx + by * by
    return ((ra * by - rb * ay) / det, (rb * ax - ra * bx) / det)


def snap(v):
    return round(v * 2) / 2


def fmt(v):
    return ("%d" % v) if v == int(v) else ("%g" % v)


def to_wkt(ring, start, goal):
    if sum(ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1] for i in range(len(ring))) < 0:
        ring = ring[::-1]  # counter-clockwise, from the lowest-left vertex
    k = ring.index(min(ring, key=lambda p: (p[1], p[0])))
    ring = ring[k:] + ring[:k]
    pts = ", ".join("%s %s" % (fmt(x), fmt(y)) for x, y in list(ring) + [ring[0]])
    return "GEOMETRYCOLLECTION(POLYGON((%s)), POINT(%s %s), POINT(%s %s))\n" % (
        pts, fmt(start[0]), fmt(start[1]), fmt(goal[0]), fmt(goal[1]))


# Measuring.

def parts(geom):
    if geom.GetGeometryName() == "POLYGON":
        return [geom]
    return [geom.GetGeometryRef(i) for i in range(geom.GetGeometryCount())
            if geom.GetGeometryRef(i).GetGeometryName() == "POLYGON"]


def reflex_vertices(poly):
    """Vertices where the region is locally non-convex (the only bends of a shortest path),
    and the pairs of them that are neighbours on a ring (edges along the boundary)."""
    out, along = [], []
    for k in range(poly.GetGeometryCount()):
        ring = poly.GetGeometryRef(k).GetPoints()[:-1]
        area2 = sum(ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1]
                    for i in range(len(ring)))
        sign = 1 if (area2 > 0) == (k == 0) else -1  # exterior CCW / holes CW keep region left
        n, first, last = len(ring), len(out), None
        for i in range(n):
            a, b, c = ring[i - 1], ring[i], ring[(i + 1) % n]
            cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
            if sign * cross < -1e-12:
                if last == i - 1:
                    along.append((len(out) - 1, len(out)))
                out.append(b[:2])
                last = i
        if last == n - 1 and len(out) > first + 1 and ring_is_reflex(ring, 0, sign):
            along.append((len(out) - 1, first))
    return out, along


def ring_is_reflex(ring, i, sign):
    a, b, c = ring[i - 1], ring[i], ring[(i + 1) % len(ring)]
    return sign * ((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])) < -1e-12


def shortest_path(region, start, goal):
    """Length and bends of the shortest start-goal path inside `region`: Dijkstra over the
    Euclidean visibility graph of start, goal and the region's reflex vertices (segments
    tested lazily, O(n^2) tests at worst; fine for the few hundred vertices here)."""
    reflex, along = reflex_vertices(region)
    nodes = [start, goal] + reflex
    boundary_edges = {(a + 2, b + 2) for a, b in along} | {(b + 2, a + 2) for a, b in along}
    prepared = region.CreatePreparedGeometry()
    dist, prev, done = {0: 0.0}, {}, set()
    heap = [(0.0, 0)]
    while heap:
        d, u = heapq.heappop(heap)
        if u in done:
            continue
        done.add(u)
        if u == 1:
            break
        for v in range(len(nodes)):
            if v in done:
                continue
            nd = d + math.dist(nodes[u], nodes[v])
            if nd >= dist.get(v, math.inf):
                continue
            if (u, v) in boundary_edges or prepared.Contains(segment(nodes[u], nodes[v])):
                dist[v], prev[v] = nd, u
                heapq.heappush(heap, (nd, v))
    if 1 not in done:
        return None, []
    path, u = [1], 1
    while u != 0:
        u = prev[u]
        path.append(u)
    return dist[1], [nodes[i] for i in reversed(path)]


def corner_sliver(theta, r):
    """Area a disc of radius r cannot reach in a convex corner of interior angle theta."""
    return r * r * (1 / math.tan(theta / 2) - (math.pi - theta) / 2)


def passes_width(poly, width):
    """True when every part of `poly` is reachable by a disc of diameter `width` moving
    inside it (the opening covers all but the convex-corner slivers, one piece)."""
    r = width / 2
    eroded = poly.Buffer(-r, QUAD_SEGS)
    if eroded.IsEmpty() or len(parts(eroded)) != 1:
        return False
    residue = poly.Difference(eroded.Buffer(r, QUAD_SEGS))
    ring = poly.GetGeometryRef(0).GetPoints()[:-1]
    n = len(ring)
    ccw = sum(ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1] for i in range(n)) > 0
    corners = []
    for i in range(n):
        a, b, c = ring[i - 1], ring[i], ring[(i + 1) % n]
        u, v = (a[0] - b[0], a[1] - b[1]), (c[0] - b[0], c[1] - b[1])
        cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if (cross > 0) == ccw:
            theta = math.acos(max(-1, min(1, (u[0] * v[0] + u[1] * v[1]) /
                                          (math.hypot(*u) * math.hypot(*v)))))
            corners.append((point(b[:2]), corner_sliver(theta, r)))
    for piece in parts(residue) if not residue.IsEmpty() else []:
        expected = sum(a for p, a in corners if piece.Distance(p) < 1e-6)
        if piece.GetArea() > 1.1 * expected + 0.01:
            return False
    return True


def min_passage_width(poly, lo=1.0, hi=None):
    if hi is None:
        x0, x1, y0, y1 = poly.GetEnvelope()
        hi = max(x1 - x0, y1 - y0) + 1
    if passes_width(poly, hi):
        return hi
    for _ in range(14):  # to ~2 mm on these maps
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if passes_width(poly, mid) else (lo, mid)
    return lo


def measure(path, with_path=False):
    problems, wall = [], []
    with open(path) as f:
        geom = ogr.CreateGeometryFromWkt(f.read())
    polys = [geom.GetGeometryRef(i) for i in range(geom.GetGeometryCount())]
    poly = [g for g in polys if g.GetGeometryName() == "POLYGON"][0]
    pts = [g.GetPoint_2D() for g in polys if g.GetGeometryName() == "POINT"]
    if geom.GetGeometryName() != "GEOMETRYCOLLECTION" or len(pts) != 2:
        sys.exit("%s: expected GEOMETRYCOLLECTION(POLYGON, POINT start, POINT goal)" % path)
    start, goal = pts
    if not geom.IsValid() or not poly.IsValid():
        problems.append("not valid")
    if poly.GetGeometryCount() != 1:
        problems.append("has holes")
    boundary = poly.GetBoundary()
    for name, p in (("start", start), ("goal", goal)):
        d = boundary.Distance(point(p))
        wall.append(d)
        if not poly.Contains(point(p)) or d < MIN_WALL_DIST:
            problems.append("%s %.2f m from a wall" % (name, d))
    eroded = poly.Buffer(-CLEARANCE, QUAD_SEGS)
    comps = [c for c in parts(eroded) if c.Intersects(point(start))]
    length, bends = None, []
    if not comps or not comps[0].Intersects(point(goal)):
        problems.append("start and goal not in one piece of the eroded free space")
    else:
        length, bends = shortest_path(comps[0], start, goal)
    width = min_passage_width(poly)
    if width < MIN_PASSAGE - 0.01:
        problems.append("passage %.2f m < %.1f m" % (width, MIN_PASSAGE))
    x0, x1, y0, y1 = poly.GetEnvelope()
    corners = reflex_vertices(poly)[0]
    wrapped = {c for b in bends[1:-1] for c in corners if math.dist(b, c) < CLEARANCE + 0.01}
    return {"name": os.path.basename(path), "vertices": poly.GetGeometryRef(0).GetPointCount() - 1,
            "size": (x1 - x0, y1 - y0), "start": start, "goal": goal,
            "length": length, "corners": len(wrapped),
            "straight": math.dist(start, goal), "wall": min(wall), "min_width": width,
            "problems": problems,
            "route": bends if with_path else None}


def sketch(path, step):
    """ASCII picture: '#' wall/outside, '.' free, 'o' the shortest path, S start, G goal."""
    m = measure(path, with_path=True)
    geom = ogr.CreateGeometryFromWkt(open(path).read())
    poly = [geom.GetGeometryRef(i) for i in range(geom.GetGeometryCount())][0]
    x0, x1, y0, y1 = poly.GetEnvelope()
    route = None
    if m["route"]:
        route = ogr.Geometry(ogr.wkbLineString)
        for p in m["route"]:
            route.AddPoint_2D(*p)
    rows = []
    y = y1 - step / 2
    while y > y0:
        row, x = "", x0 + step / 2
        while x < x1:
            c = point((x, y))
            if math.dist((x, y), m["start"]) < step * 0.75:
                row += "S"
            elif math.dist((x, y), m["goal"]) < step * 0.75:
                row += "G"
            elif not poly.Contains(c):
                row += "#"
            elif route is not None and route.Distance(c) < step / 2:
                row += "o"
            else:
                row += "."
            x += step
        rows.append(row)
        y -= step
    print("\n".join(rows))


def scale(path, factor, out):
    """The map with every coordinate (walls, start, goal) multiplied by factor: the same layout
    with corridors and walls factor times as wide (e.g. maze.wkt's 3 m corridors at 4/3: 4 m)."""
    if not (math.isfinite(factor) and factor > 0):
        raise SystemExit("scale: FACTOR must be a positive number, got %r" % factor)
    with open(path) as f:
        text = f.read()
    scaled = re.sub(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?",
                    lambda m: "%.12g" % (float(m.group(0)) * factor), text)
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write(scaled)
    os.replace(tmp, out)


def main(argv):
    if argv[:1] == ["scale"]:
        if len(argv) != 4:
            raise SystemExit("usage: measure.py scale FILE.wkt FACTOR OUT.wkt")
        scale(argv[1], float(argv[2]), argv[3])
        return 0
    if argv[:1] == ["sketch"]:
        sketch(argv[1], float(argv[2]) if len(argv) > 2 else 1.0)
        return 0
    if argv[:1] == ["generate"]:
        for name, design in DESIGNS.items():
            with open(os.path.join(MAPS_DIR, name + ".wkt"), "w") as f:
                f.write(to_wkt(*design()))
        return 0
    files = argv or sorted(os.path.join(MAPS_DIR, f) for f in os.listdir(MAPS_DIR)
                           if f.endswith(".wkt"))
    print("%-20s %5s %13s %14s %14s %8s %6s %8s %9s %7s  %s" % (
        "map", "verts", "size m", "start", "goal", "path m", "turns", "line m", "min w m", "wall m",
        "checks"))
    failed = False
    for path in files:
        m = measure(path)
        failed |= bool(m["problems"])
        print("%-20s %5d %13s %14s %14s %8s %6d %8.2f %9.2f %7.2f  %s" % (
            m["name"], m["vertices"], "%gx%g" % m["size"], "(%g, %g)" % m["start"],
            "(%g, %g)" % m["goal"], "%.2f" % m["length"] if m["length"] else "-", m["corners"],
            m["straight"], m["min_width"], m["wall"], "; ".join(m["problems"]) or "ok"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
