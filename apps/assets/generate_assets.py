#!/usr/bin/env python3
"""Regenerates the demo apps' Draco meshes (apps/assets/*.drc).

Each mesh is written as a Wavefront OBJ (positions, unit normals, texture
coordinates where a scene uses them, triangles wound counter-clockwise seen
from the side the normals point to), encoded with draco_encoder at the quantisation below,
decoded again with draco_decoder, and the decoded mesh compared with the
original: the largest position, normal and texture-coordinate errors are
printed and written to quantisation.txt beside the assets (what the bits
cost). Deterministic: no clock, no unseeded randomness; the same inputs give
the same OBJ text.

Run (review the diff of the .drc and quantisation.txt before committing):
    apt-get install -y povray-examples draco
    python3 apps/assets/generate_assets.py --out apps/assets
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

TEAPOT_INC = "/usr/share/doc/povray/examples/advanced/teapot/teapot.inc"

# draco_encoder settings per asset: position / normal / texcoord bits
# (texcoord bits unused where the mesh has none).
QUANTISATION = {
    "flat_cube": (14, 10, 12),
    "flat_sphere": (14, 10, 12),
    "flat_torus": (14, 10, 12),
    "gouraud_sphere": (14, 10, 12),
    "gouraud_torus": (14, 10, 12),
    "textured_cube": (14, 10, 12),
    "torus_knot": (14, 10, 12),
    "teapot": (14, 10, 12),
    "terrain": (14, 10, 12),
    "aircraft": (14, 10, 10),
    "skydome": (12, 8, 12),
    "torus": (14, 10, 12),
    "sphere": (14, 10, 12),
}
COMPRESSION_LEVEL = 10


# ---------------------------------------------------------------- vectors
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
    n = math.sqrt(dot(a, a))
    return scale(a, 1.0 / n) if n > 0 else (0.0, 1.0, 0.0)


class Mesh:
    """Indexed triangles; each vertex is (position, normal, texcoord). A
    mesh made with texcoords=False has none (its scene draws without)."""

    def __init__(self, texcoords=True):
        self.p, self.n, self.tri = [], [], []
        self.t = [] if texcoords else None

    def vertex(self, p, n, t=None):
        self.p.append(p)
        self.n.append(norm(n))
        if self.t is not None:
            self.t.append(t)
        return len(self.p) - 1

    def triangle(self, a, b, c):
        """Adds a, b, c wound so the face agrees with the vertex normals."""
        face = cross(sub(self.p[b], self.p[a]), sub(self.p[c], self.p[a]))
        if dot(face, face) < 1e-20:
            return  # degenerate (a pole of a patch): nothing to draw
        avg = add(add(self.n[a], self.n[b]), self.n[c])
        self.tri.append((a, b, c) if dot(face, avg) >= 0 else (a, c, b))

    def compact(self):
        """Drops the vertices no triangle uses (the poles of degenerate
        patch edges), as draco_encoder would."""
        used = sorted({i for t in self.tri for i in t})
        remap = {old: new for new, old in enumerate(used)}
        self.p = [self.p[i] for i in used]
        self.n = [self.n[i] for i in used]
        if self.t is not None:
            self.t = [self.t[i] for i in used]
        self.tri = [tuple(remap[i] for i in t) for t in self.tri]

    def obj(self):
        out = []
        for p in self.p:
            out.append("v %.6f %.6f %.6f" % p)
        for t in self.t or []:
            out.append("vt %.6f %.6f" % t)
        for n in self.n:
            out.append("vn %.6f %.6f %.6f" % n)
        corner = "%d/%d/%d" if self.t is not None else "%d//%d"
        for tri in self.tri:
            out.append("f " + " ".join(corner % ((i + 1,) * corner.count("%")) for i in tri))
        return "\n".join(out) + "\n"


def grid(mesh, rows, cols, at, split="ac"):
    """A (rows+1) x (cols+1) vertex grid from at(i, j) -> (p, n, t), two
    triangles per cell, cut along the diagonal from (i, j) to (i+1, j+1)
    ("ac") or from (i, j+1) to (i+1, j) ("bd")."""
    idx = [[mesh.vertex(*at(i, j)) for j in range(cols + 1)] for i in range(rows + 1)]
    for i in range(rows):
        for j in range(cols):
            a, b, c, d = idx[i][j], idx[i][j + 1], idx[i + 1][j + 1], idx[i + 1][j]
            if split == "ac":
                mesh.triangle(a, b, c)
                mesh.triangle(a, c, d)
            else:
                mesh.triangle(a, b, d)
                mesh.triangle(b, c, d)


# ----------------------------------------------------------------- teapot
def bernstein(u):
    v = 1 - u
    return (v * v * v, 3 * u * v * v, 3 * u * u * v, u * u * u)


def bernstein_d(u):
    v = 1 - u
    return (-3 * v * v, 3 * v * v - 6 * u * v, 6 * u * v - 3 * u * u, 3 * u * u)


def patch_eval(cp, u, v, bu, bv):
    p = (0.0, 0.0, 0.0)
    wu, wv = bu(u), bv(v)
    for r in range(4):
        for c in range(4):
            p = add(p, scale(cp[r * 4 + c], wv[r] * wu[c]))
    return p


def teapot(steps=14):
    text = open(TEAPOT_INC).read()
    patches = []
    for body in re.findall(r"bicubic_patch\s*\{(.*?)texture", text, re.S):
        pts = [tuple(float(x) for x in m) for m in re.findall(r"<\s*([-\d.]+)\s*,\s*([-\d.]+)\s*,\s*([-\d.]+)\s*>", body)]
        if len(pts) != 16:
            sys.exit("teapot.inc: a bicubic_patch with %d control points (want 16)" % len(pts))
        # POV-Ray's teapot stands on z; the apps use y up: (x, y, z) -> (x, z, -y).
        patches.append([(x, z, -y) for x, y, z in pts])
    if len(patches) != 32:
        sys.exit("teapot.inc: %d patches (want 32)" % len(patches))
    mesh = Mesh()
    for cp in patches:
        def at(i, j):
            u, v = j / steps, i / steps
            p = patch_eval(cp, u, v, bernstein, bernstein)
            n = (0.0, 0.0, 0.0)
            # At a degenerate edge (a pole) one derivative vanishes: take the
            # normal a little way into the patch.
            for e in (0.0, 1e-3, 1e-2):
                uu = min(max(u, e), 1 - e)
                vv = min(max(v, e), 1 - e)
                du = patch_eval(cp, uu, vv, bernstein_d, bernstein)
                dv = patch_eval(cp, uu, vv, bernstein, bernstein_d)
                n = cross(du, dv)
                if dot(n, n) > 1e-12:
                    break
            return p, n, (u, v)
        grid(mesh, steps, steps, at)
    orient_outward(mesh)
    return mesh


def orient_outward(mesh):
    """The patches come with either orientation: flip a patch's normals (and
    so its triangles) when on the whole they point into the solid. The inside
    point of a vertex is the body axis (y) at its height for rim, body, lid
    and bottom; handle and spout (|x| > 1.6) are tubes whose core curve lies
    in the z = 0 plane, near the patch centroid's (x, y)."""
    per_patch = len(mesh.p) // 32
    for k in range(32):
        ids = range(k * per_patch, (k + 1) * per_patch)
        cx = sum(mesh.p[i][0] for i in ids) / per_patch
        cy = sum(mesh.p[i][1] for i in ids) / per_patch
        score = 0.0
        for i in ids:
            p = mesh.p[i]
            inside = (cx, cy, 0.0) if abs(cx) > 1.6 else (0.0, p[1], 0.0)
            score += dot(mesh.n[i], sub(p, inside))
        if score < 0:
            for i in ids:
                mesh.n[i] = scale(mesh.n[i], -1)
    tris, mesh.tri = mesh.tri, []
    for a, b, c in tris:
        mesh.triangle(a, b, c)


# ---------------------------------------------------------------- terrain
def hash01(ix, iz, seed):
    h = (ix * 374761393 + iz * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFFFF) / float(0xFFFFFF)


def value_noise(x, z, seed):
    ix, iz = math.floor(x), math.floor(z)
    fx, fz = x - ix, z - iz
    sx, sz = fx * fx * (3 - 2 * fx), fz * fz * (3 - 2 * fz)
    a, b = hash01(ix, iz, seed), hash01(ix + 1, iz, seed)
    c, d = hash01(ix, iz + 1, seed), hash01(ix + 1, iz + 1, seed)
    return (a + (b - a) * sx) * (1 - sz) + (c + (d - c) * sx) * sz


def terrain_height(x, z):
    h, amp, freq = 0.0, 9.0, 1.0 / 28.0
    for octave in range(5):
        h += amp * (value_noise(x * freq, z * freq, 17 + octave) - 0.5) * 2
        amp *= 0.5
        freq *= 2.0
    ridge = 6.0 * math.exp(-((x + 20) ** 2) / 300.0)  # a mountain range along z west of the circuit
    return max(h + ridge + 2.0, 0.0)  # 0 is the lake surface


def terrain(cells=96, half=80.0):
    mesh = Mesh()
    step = 2 * half / cells
    hmap = [[terrain_height(-half + j * step, -half + i * step) for j in range(cells + 1)] for i in range(cells + 1)]

    def at(i, j):
        x, z = -half + j * step, -half + i * step
        h = lambda ii, jj: hmap[min(max(ii, 0), cells)][min(max(jj, 0), cells)]
        n = (h(i, j - 1) - h(i, j + 1), 2 * step, h(i - 1, j) - h(i + 1, j))
        return (x, hmap[i][j], z), n, (j / cells, i / cells)
    grid(mesh, cells, cells, at)
    return mesh


# ---------------------------------------------------------------- sky dome
def skydome(slices=32, stacks=8):
    mesh = Mesh()

    def at(i, j):
        # From 10 degrees below the horizon (hidden by terrain and fog) to the zenith.
        elev = math.radians(-10 + 100 * i / stacks)
        az = 2 * math.pi * j / slices
        p = (math.cos(elev) * math.cos(az), math.sin(elev), math.cos(elev) * math.sin(az))
        return p, scale(p, -1), (j / slices, i / stacks)  # seen from inside
    grid(mesh, stacks, slices, at)
    return mesh


# ---------------------------------------------------------------- aircraft
def convex_part(mesh, points, faces, part):
    """A convex solid from its corner points and faces (index lists, any
    winding): flat-shaded (own vertices per face, face normal pointing away
    from the part's centroid); texcoord u picks the part's colour."""
    c = scale(tuple(map(sum, zip(*points))), 1.0 / len(points))
    for f in faces:
        ps = [points[i] for i in f]
        n = norm(cross(sub(ps[1], ps[0]), sub(ps[2], ps[0])))
        if dot(n, sub(ps[0], c)) < 0:
            n = scale(n, -1)
        t = ((part + 0.5) / 4.0, 0.5)
        ids = [mesh.vertex(p, n, t) for p in ps]
        for k in range(1, len(ids) - 1):
            mesh.triangle(ids[0], ids[k], ids[k + 1])


def aircraft():
    """A low-poly single-engine aircraft, nose toward -z, up +y, wings on x.
    Parts (colour index in texcoord u): 0 fuselage, 1 wings and tailplane,
    2 canopy, 3 fin."""
    mesh = Mesh()
    # Fuselage: octagonal rings along z, convex profile.
    rings = [(-2.0, 0.02), (-1.6, 0.25), (-0.8, 0.35), (0.8, 0.30), (2.2, 0.10)]
    for (z0, r0), (z1, r1) in zip(rings, rings[1:]):
        pts = []
        for z, r in ((z0, r0), (z1, r1)):
            for k in range(8):
                a = 2 * math.pi * (k + 0.5) / 8
                pts.append((r * math.cos(a), r * math.sin(a), z))
        faces = [(k, (k + 1) % 8, 8 + (k + 1) % 8, 8 + k) for k in range(8)]
        if z0 == rings[0][0]:
            faces.append(tuple(range(8)))
        if z1 == rings[-1][0]:
            faces.append(tuple(range(8, 16)))
        convex_part(mesh, pts, faces, 0)
    # Wings: swept and tapered slab under the fuselage centre line.
    def slab(span, root_z, root_chord, tip_z, tip_chord, y, thick, part):
        for side in (-1, 1):
            x_in, x_out = 0.0, side * span
            pts = [(x_in, y, root_z), (x_in, y, root_z + root_chord), (x_out, y, tip_z + tip_chord), (x_out, y, tip_z),
                   (x_in, y + thick, root_z), (x_in, y + thick, root_z + root_chord),
                   (x_out, y + thick, tip_z + tip_chord), (x_out, y + thick, tip_z)]
            faces = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
            convex_part(mesh, pts, faces, part)
    slab(3.2, -0.4, 0.9, 0.05, 0.5, -0.12, 0.08, 1)
    slab(1.1, 1.6, 0.55, 1.85, 0.3, 0.0, 0.05, 1)
    # Fin: a thin swept quad standing on the tail.
    pts = [(-0.03, 0.05, 1.45), (-0.03, 0.05, 2.2), (-0.03, 0.85, 2.25), (-0.03, 0.85, 1.95),
           (0.03, 0.05, 1.45), (0.03, 0.05, 2.2), (0.03, 0.85, 2.25), (0.03, 0.85, 1.95)]
    faces = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    convex_part(mesh, pts, faces, 3)
    # Canopy: a wedge on the fuselage top.
    pts = [(-0.2, 0.25, -1.0), (0.2, 0.25, -1.0), (-0.2, 0.25, 0.1), (0.2, 0.25, 0.1),
           (-0.12, 0.5, -0.55), (0.12, 0.5, -0.55), (-0.12, 0.48, 0.05), (0.12, 0.48, 0.05)]
    faces = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
    convex_part(mesh, pts, faces, 2)
    return mesh


# ------------------------------------------- torus, sphere, cube, knot
def torus(major=0.8, minor=0.32, segments=64, sides=32, texcoords=True):
    mesh = Mesh(texcoords)

    def at(i, j):
        u, v = 2 * math.pi * i / segments, 2 * math.pi * j / sides
        c = (math.cos(u), 0.0, math.sin(u))
        n = (math.cos(v) * c[0], math.sin(v), math.cos(v) * c[2])
        return add(scale(c, major), scale(n, minor)), n, (i / segments, j / sides)
    grid(mesh, segments, sides, at)
    return mesh


def sphere(radius=1.0, slices=48, stacks=24, split="ac"):
    mesh = Mesh()

    def at(i, j):
        th, ph = math.pi * i / stacks, 2 * math.pi * j / slices
        n = (math.sin(th) * math.cos(ph), math.cos(th), -math.sin(th) * math.sin(ph))
        return scale(n, radius), n, (j / slices, 1 - i / stacks)
    grid(mesh, stacks, slices, at, split)
    return mesh


def cube(half):
    """24 vertices: per face its normal and the face's own [0,1]^2."""
    mesh = Mesh()
    # Per face: normal, then the in-plane axes u, v with u x v = normal.
    faces = [((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
             ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1))]
    for n, u, v in faces:
        ids = [mesh.vertex(scale(add(add(n, scale(u, cu)), scale(v, cv)), half), n, (0.5 * (cu + 1), 0.5 * (cv + 1)))
               for cu, cv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        mesh.triangle(ids[0], ids[1], ids[2])
        mesh.triangle(ids[0], ids[2], ids[3])
    return mesh


def facet(smooth):
    """Every triangle with its own three vertices and the face normal, so
    GL_FLAT and smooth shading both show facets (no texcoords)."""
    mesh = Mesh(texcoords=False)
    for tri in smooth.tri:
        ps = [smooth.p[i] for i in tri]
        n = norm(cross(sub(ps[1], ps[0]), sub(ps[2], ps[0])))
        mesh.tri.append(tuple(mesh.vertex(p, n) for p in ps))
    return mesh


def torus_knot(p, q, radius, tube, along, around):
    """A (p, q) torus-knot tube: `along` rings of `around` vertices, closed
    both ways (no seam vertices: no texcoords)."""
    def curve(t):
        r = radius * (2 + math.cos(q * t)) / 3
        return (r * math.cos(p * t), radius * math.sin(q * t) / 3, -r * math.sin(p * t))
    mesh = Mesh(texcoords=False)
    for i in range(along):
        t = 2 * math.pi * i / along
        c = curve(t)
        tangent = norm(sub(curve(t + 1e-3), c))
        # A frame around the tangent: the curve point's direction from the
        # origin, made orthogonal to the tangent, and their cross product.
        normal = norm(sub(c, scale(tangent, dot(c, tangent))))
        binormal = cross(tangent, normal)
        for j in range(around):
            a = 2 * math.pi * j / around
            n = add(scale(normal, math.cos(a)), scale(binormal, math.sin(a)))
            mesh.vertex(add(c, scale(n, tube)), n)
    def at(i, j):  # ring i, vertex j, both wrapping round
        return (i % along) * around + j % around
    # Each cell cut from (i, j+1) to (i+1, j), as grid()'s "bd".
    for i in range(along):
        for j in range(around):
            mesh.triangle(at(i, j), at(i, j + 1), at(i + 1, j))
            mesh.triangle(at(i, j + 1), at(i + 1, j + 1), at(i + 1, j))
    return mesh


# --------------------------------------------------- encode and measure
def read_obj(path):
    p, t, n, corners = [], [], [], set()
    for line in open(path):
        f = line.split()
        if not f:
            continue
        if f[0] == "v":
            p.append(tuple(map(float, f[1:4])))
        elif f[0] == "vt":
            t.append(tuple(map(float, f[1:3])))
        elif f[0] == "vn":
            n.append(tuple(map(float, f[1:4])))
        elif f[0] == "f":
            for c in f[1:]:  # v/vt/vn or v//vn
                corners.add(tuple(int(x) - 1 if x else None for x in c.split("/")))
    return p, t, n, corners


def measure(mesh, decoded_obj, cell):
    """Largest errors of the decoded corners against the nearest original
    vertex (position first, then normal and texcoord among coincident ones)."""
    buckets = {}
    for i, p in enumerate(mesh.p):
        buckets.setdefault(tuple(int(math.floor(c / cell)) for c in p), []).append(i)
    p, t, n, corners = read_obj(decoded_obj)
    worst = [0.0, 0.0, 0.0]
    for vi, ti, ni in corners:
        q = p[vi]
        key = tuple(int(math.floor(c / cell)) for c in q)
        best = None
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for i in buckets.get((key[0] + dx, key[1] + dy, key[2] + dz), []):
                        dp = math.sqrt(dot(sub(q, mesh.p[i]), sub(q, mesh.p[i])))
                        dn = math.degrees(math.acos(max(-1.0, min(1.0, dot(norm(n[ni]), mesh.n[i])))))
                        dt = max(abs(t[ti][0] - mesh.t[i][0]), abs(t[ti][1] - mesh.t[i][1])) if t else 0.0
                        # Coincident originals (seams) differ in normal or
                        # texcoord: among those in reach, the closest in all.
                        cand = (dn + 100 * dt + dp / cell, dp, dn, dt)
                        if dp <= cell and (best is None or cand < best):
                            best = cand
        if best is None:
            sys.exit("%s: a decoded vertex %s has no original within %g" % (decoded_obj, q, cell))
        worst = [max(worst[0], best[1]), max(worst[1], best[2]), max(worst[2], best[3])]
    return worst


def decoded_points(drc, tmp):
    """How many points (vertices as the decoder gives them) the file holds:
    draco_encoder merges vertices of equal values and splits non-manifold
    ones, so this is the count the apps see."""
    ply = os.path.join(tmp, "points.ply")
    subprocess.run(["draco_decoder", "-i", drc, "-o", ply], check=True, stdout=subprocess.DEVNULL)
    with open(ply, "rb") as f:
        for line in f:
            if line.startswith(b"element vertex "):
                return int(line.split()[2])
    sys.exit("%s: draco_decoder wrote no vertex count" % drc)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="directory for the .drc files (apps/assets)")
    args = ap.parse_args()
    builders = {
        # flat_shaded, gouraud, textured, lit_mesh (apps/scenes/src/<scene>.cpp)
        "flat_cube": lambda: facet(cube(0.7)),
        "flat_sphere": lambda: facet(sphere(0.8, 10, 6, split="bd")),
        # torus() is the scenes' old torus mirrored in z: the same triangles.
        "flat_torus": lambda: facet(torus(0.65, 0.28, 14, 8, texcoords=False)),
        "gouraud_sphere": lambda: sphere(1.0, 32, 16, split="bd"),  # texcoord s picks the vertex colour
        "gouraud_torus": lambda: torus(0.8, 0.3, 48, 24, texcoords=False),
        "textured_cube": lambda: cube(0.6),
        # 1024 rings of 99: 101,376 vertices, 202,752 triangles; the decoder
        # splits it into pieces for 16-bit indices.
        "torus_knot": lambda: torus_knot(2, 3, 1.6, 0.22, 1024, 99),
        # teapot, envmap, flight
        "teapot": teapot, "terrain": terrain, "aircraft": aircraft, "skydome": skydome, "torus": torus,
        "sphere": sphere,
    }
    report = ["# Quantisation of the demo assets (generate_assets.py; errors measured by decoding)",
              "# asset vertices triangles qp qn qt bytes max_position_error (units, extent) max_normal_error_deg"
              " max_texcoord_error ('-': no texcoords)"]
    with tempfile.TemporaryDirectory() as tmp:
        for name, build in builders.items():
            mesh = build()
            mesh.compact()
            obj = os.path.join(tmp, name + ".obj")
            with open(obj, "w") as f:
                f.write(mesh.obj())
            qp, qn, qt = QUANTISATION[name]
            drc = os.path.join(args.out, name + ".drc")
            print("%s: encoding %d vertices, %d triangles" % (name, len(mesh.p), len(mesh.tri)), file=sys.stderr)
            subprocess.run(["draco_encoder", "-i", obj, "-o", drc + ".tmp", "-qp", str(qp), "-qn", str(qn), "-qt",
                            str(qt), "-cl", str(COMPRESSION_LEVEL)], check=True, stdout=subprocess.DEVNULL)
            os.replace(drc + ".tmp", drc)
            back = os.path.join(tmp, name + ".decoded.obj")
            subprocess.run(["draco_decoder", "-i", drc, "-o", back], check=True, stdout=subprocess.DEVNULL)
            extent = max(max(c) - min(c) for c in zip(*mesh.p))
            err = measure(mesh, back, 4 * extent / (1 << qp) + 1e-6)
            line = "%-14s %6d %6d %2d %2d %2s %7d %.6f (%.2f) %.3f %s" % (
                name, decoded_points(drc, tmp), len(mesh.tri), qp, qn, qt if mesh.t is not None else "-", os.path.getsize(drc),
                err[0], extent, err[1], "%.6f" % err[2] if mesh.t is not None else "-")
            report.append(line)
            print(line, file=sys.stderr)
    with open(os.path.join(args.out, "quantisation.txt.tmp"), "w") as f:
        f.write("\n".join(report) + "\n")
    os.replace(os.path.join(args.out, "quantisation.txt.tmp"), os.path.join(args.out, "quantisation.txt"))


if __name__ == "__main__":
    main()
