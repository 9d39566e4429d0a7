"""Flatten a parsed scene (model.py) into the NumPy arrays the compiled kernels read.

Layout of the kernel tuple ``S`` (FlatScene.kernel_tuple):
 0 prim_i (N, 5) int64   type, texture, flags, interior, CSG leaf node (-1)
 1 prim_f (N, 36)        geometry (0..23) and world-to-object matrix (24..35)
 2 obj_ref (K,)          object -> primitive (>= 0) or CSG tree -(t + 1)
 3..5 CSG nodes, children, trees
 6 unbounded (U,)        objects outside the hierarchy (planes, inverted shapes)
 7..9 BVH node bounds, node info, item order (empty when the grid is used)
 10..12 grid origin/cell/resolution, cell starts, cell items (empty with the BVH)
 13 tex_i  14 tex_f  15 colour maps  16 image texels  17 image info
 18 interiors  19 lights  20 settings  21 noise permutation
"""
from __future__ import annotations

import math

import numpy as np

from . import model as M
from .accel import C_PARENT, C_PRIM, C_TYPE, CSG_INTERSECTION, CSG_LEAF, CSG_MERGE, \
    CSG_UNION, build_bvh, build_grid
from .geometry import BOX, CONE, CYLINDER, DISC, HAS_XFORM, INVERSE, MAYBE_TRANSPARENT, \
    NO_SHADOW, OPEN, PLANE, PRIM_F_WIDTH, SMOOTH_TRIANGLE, SPHERE, TORUS, TRIANGLE, XF
from . import shading as SH

_KIND_CODE = {"sphere": SPHERE, "plane": PLANE, "box": BOX, "cylinder": CYLINDER, "cone": CONE,
              "torus": TORUS, "disc": DISC, "triangle": TRIANGLE, "smooth_triangle": SMOOTH_TRIANGLE}


def _similarity_scale(m3):
    """Scale factor s if m3 = s * rotation (uniform scale), else None."""
    g = m3.T @ m3
    s2 = g[0, 0]
    if s2 <= 0:
        return None
    if np.allclose(g, np.eye(3) * s2, rtol=1e-9, atol=1e-12 * s2):
        return math.sqrt(s2)
    return None


class _Builder:
    def __init__(self):
        self.prim_i = []
        self.prim_f = []
        self.n_prims = 0          # rows so far (a bulk mesh entry holds many rows)
        self.bounds = []          # per prim_i entry: world AABB (arrays for bulk meshes) or None
        self.single_bounds = {}   # primitive row -> AABB, for single primitives
        self.textures = {}
        self.tex_list = []
        self.interiors = []
        self.objects = []         # (ref, bounds)
        self.csg_nodes = []       # [type, parent, kids_start, nkids, prim, start]
        self.csg_kids = []
        self.csg_trees = []
        self.default_texture = M.Texture()

    # ---------------------------------------------------------- textures, interiors
    def texture_id(self, tex):
        tex = tex or self.default_texture
        key = id(tex)
        if key not in self.textures:
            self.textures[key] = len(self.tex_list)
            self.tex_list.append(tex)
        return self.textures[key]

    def interior_id(self, interior):
        self.interiors.append(interior or M.Interior())
        return len(self.interiors) - 1

    # ---------------------------------------------------------- primitives
    def add_primitive(self, prim, tex, interior_id, no_shadow, inverted, csg_leaf=-1, is_open=False):
        """Append one primitive (world-space folding where the transform allows it)."""
        kind = _KIND_CODE[prim.kind]
        p = prim.params
        m = prim.transform
        m3 = m[:3, :3]
        f = np.zeros(PRIM_F_WIDTH)
        xform = False
        bounds = None
        s = _similarity_scale(m3)
        ident = np.allclose(m, np.eye(4))
        if kind == SPHERE:
            c = np.array(p["center"], float)
            r = float(p["radius"])
            if s is not None:
                c = M.transform_point(m, c)
                r *= s
                bounds = (c - r, c + r)
            else:
                xform = True
                bounds = _box_bounds(m, c - r, c + r)
            f[0:3] = c
            f[3] = r
            f[4] = r * r
        elif kind == PLANE:
            n = np.array(p["normal"], float)
            d = float(p["distance"])
            nw = M.transform_normal(m, n)
            p0 = M.transform_point(m, n * d)
            f[0:3] = nw
            f[3] = float(nw @ p0)
        elif kind == BOX:
            lo = np.array(p["corner1"], float)
            hi = np.array(p["corner2"], float)
            if np.count_nonzero(m3 - np.diag(np.diag(m3))) == 0:
                a = M.transform_point(m, lo)
                b = M.transform_point(m, hi)
                lo, hi = np.minimum(a, b), np.maximum(a, b)
                bounds = (lo, hi)
            else:
                xform = True
                bounds = _box_bounds(m, lo, hi)
            f[0:3] = lo
            f[3:6] = hi
        elif kind in (CYLINDER, CONE):
            base = np.array(p["base"], float)
            cap = np.array(p["cap"], float)
            r0 = float(p.get("radius", p.get("base_radius", 0.0)))
            r1 = float(p.get("radius", p.get("cap_radius", 0.0)))
            if s is not None:
                base = M.transform_point(m, base)
                cap = M.transform_point(m, cap)
                r0 *= s
                r1 *= s
            else:
                xform = True
            axis = cap - base
            length = float(np.linalg.norm(axis))
            axis = axis / length
            f[0:3] = base
            f[3:6] = axis
            f[6] = length
            f[7] = r0
            f[8] = r1
            ext = np.sqrt(np.maximum(0.0, 1.0 - axis * axis))
            lo = np.minimum(base - ext * abs(r0), cap - ext * abs(r1))
            hi = np.maximum(base + ext * abs(r0), cap + ext * abs(r1))
            bounds = (lo, hi) if not xform else _box_bounds(m, lo, hi)
        elif kind == TORUS:
            R = float(p["major"])
            r = float(p["minor"])
            f[0] = R
            f[1] = r
            lo = np.array([-R - r, -r, -R - r])
            hi = -lo
            xform = not ident
            bounds = _box_bounds(m, lo, hi)
        elif kind == DISC:
            c = np.array(p["center"], float)
            n = np.array(p["normal"], float)
            n = n / np.linalg.norm(n)
            r = float(p["radius"])
            h = float(p["hole"])
            if s is not None:
                c = M.transform_point(m, c)
                n = M.transform_normal(m, n)
                r *= s
                h *= s
            else:
                xform = True
            f[0:3] = c
            f[3:6] = n
            f[6] = r * r
            f[7] = h * h
            ext = np.sqrt(np.maximum(0.0, 1.0 - n * n)) * r
            bounds = (c - ext, c + ext) if not xform else _box_bounds(m, c - ext, c + ext)
        elif kind in (TRIANGLE, SMOOTH_TRIANGLE):
            v = np.array([M.transform_point(m, q) for q in p["v"]])
            if not self._add_triangle(v, None if kind == TRIANGLE else
                                      np.array([M.transform_normal(m, q) for q in p["n"]]),
                                      tex, interior_id, no_shadow, inverted, csg_leaf):
                return -1
            return self.n_prims - 1
        if xform:
            inv = np.linalg.inv(m)
            f[XF:XF + 12] = inv[:3, :4].ravel()
        flags = (HAS_XFORM if xform else 0) | (NO_SHADOW if no_shadow else 0) \
            | (INVERSE if inverted else 0) | (OPEN if is_open else 0)
        tid = self.texture_id(tex)
        if self.tex_list[tid].pigment.maybe_transparent():
            flags |= MAYBE_TRANSPARENT
        if inverted:
            bounds = None
        self.prim_i.append((kind, tid, flags, interior_id, csg_leaf))
        self.prim_f.append(f)
        self.bounds.append(bounds)
        self.single_bounds[self.n_prims] = bounds
        self.n_prims += 1
        return self.n_prims - 1

    def _add_triangle(self, v, n, tex, interior_id, no_shadow, inverted, csg_leaf):
        e1 = v[1] - v[0]
        e2 = v[2] - v[0]
        g = np.cross(e1, e2)
        gl = np.linalg.norm(g)
        if not np.isfinite(gl) or gl < 1e-20:
            return False      # degenerate triangles are dropped, as POV-Ray does
        f = np.zeros(PRIM_F_WIDTH)
        f[0:3] = v[0]
        f[3:6] = e1
        f[6:9] = e2
        f[9:12] = g / gl
        kind = TRIANGLE
        if n is not None:
            kind = SMOOTH_TRIANGLE
            nn = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
            f[12:15] = nn[0]
            f[15:18] = nn[1]
            f[18:21] = nn[2]
        tid = self.texture_id(tex)
        flags = (NO_SHADOW if no_shadow else 0) | (INVERSE if inverted else 0)
        if self.tex_list[tid].pigment.maybe_transparent():
            flags |= MAYBE_TRANSPARENT
        self.prim_i.append((kind, tid, flags, interior_id, csg_leaf))
        self.prim_f.append(f)
        self.bounds.append((v.min(axis=0), v.max(axis=0)))
        self.single_bounds[self.n_prims] = self.bounds[-1]
        self.n_prims += 1
        return True

    def add_mesh_bulk(self, mesh, tex, interior_id, no_shadow):
        """All triangles of a mesh at once (vectorized; meshes can be large)."""
        v = mesh.vertices
        e1 = v[:, 1] - v[:, 0]
        e2 = v[:, 2] - v[:, 0]
        g = np.cross(e1, e2)
        gl = np.linalg.norm(g, axis=1)
        keep = np.isfinite(gl) & (gl >= 1e-20)
        v, e1, e2, g, gl = v[keep], e1[keep], e2[keep], g[keep], gl[keep]
        n = len(v)
        if n == 0:
            return []
        f = np.zeros((n, PRIM_F_WIDTH))
        f[:, 0:3] = v[:, 0]
        f[:, 3:6] = e1
        f[:, 6:9] = e2
        f[:, 9:12] = g / gl[:, None]
        kind = TRIANGLE
        if mesh.normals is not None:
            kind = SMOOTH_TRIANGLE
            nn = mesh.normals[keep]
            nn = nn / np.maximum(np.linalg.norm(nn, axis=2, keepdims=True), 1e-300)
            f[:, 12:21] = nn.reshape(n, 9)
        texidx = mesh.tex_index[keep] if len(mesh.tex_index) == len(keep) else np.full(n, -1)
        tids = np.empty(n, np.int64)
        local = {}
        for i in np.unique(texidx):
            t = tex if i < 0 else mesh.textures[i]
            local[i] = self.texture_id(t)
        for i, tid in local.items():
            tids[texidx == i] = tid
        flags = np.full(n, NO_SHADOW if no_shadow else 0, np.int64)
        for i, tid in local.items():
            if self.tex_list[tid].pigment.maybe_transparent():
                flags[texidx == i] |= MAYBE_TRANSPARENT
        start = self.n_prims
        self.n_prims += n
        pi = np.zeros((n, 5), np.int64)
        pi[:, 0] = kind
        pi[:, 1] = tids
        pi[:, 2] = flags
        pi[:, 3] = interior_id
        pi[:, 4] = -1
        self.prim_i.append(pi)
        self.prim_f.append(f)
        lo = v.min(axis=1)
        hi = v.max(axis=1)
        self.bounds.append((lo, hi))
        return list(range(start, start + n))

    # ---------------------------------------------------------- objects and CSG
    def add_top(self, obj, tex=None, interior=None, no_shadow=False, interior_id=None):
        tex = obj.texture or tex
        interior = obj.interior or interior
        no_shadow = no_shadow or obj.no_shadow
        if isinstance(obj, M.CSG) and obj.kind == "union" and not obj.inverse:
            iid = interior_id if interior_id is not None else self.interior_id(interior)
            for c in obj.children:
                self.add_top(c, tex, interior, no_shadow,
                             iid if c.interior is None else None)
            return
        iid = interior_id if interior_id is not None else self.interior_id(interior)
        if isinstance(obj, M.Primitive):
            k = self.add_primitive(obj, tex, iid, no_shadow, obj.inverse, -1, obj.open)
            if k >= 0:
                self.objects.append((k, self.single_bounds[k]))
        elif isinstance(obj, M.Mesh):
            if obj.inverse:
                raise ValueError("inverse of a mesh is not supported")
            for k in self.add_mesh_bulk(obj, tex, iid, no_shadow):
                self.objects.append((k, None))      # bounds filled in bulk later
        else:
            tree = _normalize(obj, False, tex, interior, no_shadow)
            self._add_tree(tree, iid)

    def _add_tree(self, tree, iid):
        t = len(self.csg_trees)
        start = len(self.csg_nodes)
        root, bounds = self._emit(tree, -1, iid)
        end = len(self.csg_nodes)
        self.csg_trees.append((start, end))
        self.objects.append((-(t + 1), bounds))

    def _emit(self, node, parent, iid):
        """Post-order emission of a normalized tree; returns (node index, bounds)."""
        if node[0] == "leaf":
            _, prim, tex, no_shadow, inverted = node
            idx = len(self.csg_nodes)
            self.csg_nodes.append([CSG_LEAF, parent, 0, 0, -1, idx])
            k = self.add_primitive(prim, tex, iid, no_shadow, inverted, idx, prim.open)
            self.csg_nodes[idx][C_PRIM] = k
            if k < 0:
                # dropped (degenerate) primitive: an empty set
                self.csg_nodes[idx][C_TYPE] = CSG_UNION
                return idx, (np.full(3, np.inf), np.full(3, -np.inf))
            return idx, self.single_bounds[k]
        kind, children = node
        first = len(self.csg_nodes)
        kid_idx = []
        kid_bounds = []
        for c in children:
            ci, cb = self._emit(c, -2, iid)
            kid_idx.append(ci)
            kid_bounds.append(cb)
        idx = len(self.csg_nodes)
        ks = len(self.csg_kids)
        self.csg_kids.extend(kid_idx)
        code = {"union": CSG_UNION, "intersection": CSG_INTERSECTION, "merge": CSG_MERGE}[kind]
        self.csg_nodes.append([code, parent, ks, len(kid_idx), -1, first])
        for ci in kid_idx:
            self.csg_nodes[ci][C_PARENT] = idx
        if code == CSG_INTERSECTION:
            bs = [b for b in kid_bounds if b is not None]
            if not bs:
                bounds = None
            else:
                bounds = (np.max([b[0] for b in bs], axis=0), np.min([b[1] for b in bs], axis=0))
        else:
            if any(b is None for b in kid_bounds):
                bounds = None
            elif kid_bounds:
                bounds = (np.min([b[0] for b in kid_bounds], axis=0),
                          np.max([b[1] for b in kid_bounds], axis=0))
            else:
                bounds = (np.full(3, np.inf), np.full(3, -np.inf))
        return idx, bounds


def _normalize(obj, invert, tex, interior, no_shadow):
    """CSG tree with only union / intersection / merge and inversion at the leaves."""
    tex = obj.texture or tex
    no_shadow = no_shadow or obj.no_shadow
    inv = invert != obj.inverse
    if isinstance(obj, M.Primitive):
        return ("leaf", obj, tex, no_shadow, inv)
    if isinstance(obj, M.Mesh):
        kids = []
        for i in range(len(obj.vertices)):
            p = M.Primitive("triangle" if obj.normals is None else "smooth_triangle",
                            {"v": obj.vertices[i]} if obj.normals is None else
                            {"v": obj.vertices[i], "n": obj.normals[i]})
            ti = obj.tex_index[i] if i < len(obj.tex_index) else -1
            kids.append(("leaf", p, tex if ti < 0 else obj.textures[ti], no_shadow, inv))
        return ("intersection" if inv else "union", kids)
    kind = obj.kind
    if kind == "difference":
        parts = [(c, False) if i == 0 else (c, True) for i, c in enumerate(obj.children)]
        kind = "intersection"
    else:
        parts = [(c, False) for c in obj.children]
    kids = [_normalize(c, inv != flip, tex, interior, no_shadow) for c, flip in parts]
    if inv:
        kind = {"union": "intersection", "merge": "intersection", "intersection": "union"}[kind]
    return (kind, kids)


def _box_bounds(m, lo, hi):
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    w = corners @ m[:3, :3].T + m[:3, 3]
    return w.min(axis=0), w.max(axis=0)


_WAVES = {"ramp": SH.WAVE_RAMP, "triangle": SH.WAVE_TRIANGLE, "sine": SH.WAVE_SINE}
_PIGMENTS = {"solid": SH.PIG_SOLID, "checker": SH.PIG_CHECKER, "gradient": SH.PIG_GRADIENT,
             "wood": SH.PIG_WOOD, "image_map": SH.PIG_IMAGE}
_NORMALS = {"bumps": SH.NRM_BUMPS, "dents": SH.NRM_DENTS, "ripples": SH.NRM_RIPPLES,
            "waves": SH.NRM_WAVES}


def _flatten_textures(textures):
    n = max(1, len(textures))
    ti = np.zeros((n, SH.TEX_I_WIDTH), np.int64)
    tf = np.zeros((n, SH.TEX_F_WIDTH))
    cmaps = []
    images = []
    img_info = []
    offset = 0
    for k, tex in enumerate(textures):
        pg = tex.pigment
        ti[k, SH.TI_PIGMENT] = _PIGMENTS[pg.kind]
        tf[k, 0:5] = pg.color
        if pg.kind == "checker":
            tf[k, 0:5] = pg.colors[0]
            tf[k, 5:10] = pg.colors[1]
        tf[k, SH.TF_GRAD:SH.TF_GRAD + 3] = pg.vector
        tf[k, SH.TF_FREQ] = pg.frequency
        tf[k, SH.TF_PHASE] = pg.phase
        ti[k, SH.TI_WAVE] = _WAVES[pg.wave]
        inv = np.linalg.inv(pg.transform)
        tf[k, SH.TF_PIG_XF:SH.TF_PIG_XF + 12] = inv[:3, :4].ravel()
        ti[k, SH.TI_CMAP_START] = sum(len(c) for c in cmaps)
        ti[k, SH.TI_CMAP_COUNT] = len(pg.color_map)
        if pg.color_map:
            cmaps.append([(v,) + tuple(c) for v, c in pg.color_map])
        if pg.kind == "image_map":
            img = pg.image
            h, w = img.shape[:2]
            ti[k, SH.TI_IMAGE] = len(img_info)
            img_info.append((offset, w, h))
            images.append(img.reshape(-1, 5))
            offset += w * h
            ti[k, SH.TI_ONCE] = int(pg.image_once)
            ti[k, SH.TI_INTERP] = int(pg.image_interpolate)
        nm = tex.normal
        if nm is not None:
            ti[k, SH.TI_NORMAL] = _NORMALS[nm.kind]
            tf[k, SH.TF_NRM_AMOUNT] = nm.amount
            tf[k, SH.TF_NRM_FREQ] = nm.frequency
            tf[k, SH.TF_NRM_PHASE] = nm.phase
            inv = np.linalg.inv(nm.transform)
            tf[k, SH.TF_NRM_XF:SH.TF_NRM_XF + 12] = inv[:3, :4].ravel()
        fi = tex.finish
        tf[k, SH.TF_AMBIENT:SH.TF_AMBIENT + 3] = fi.ambient
        tf[k, SH.TF_EMISSION:SH.TF_EMISSION + 3] = fi.emission
        tf[k, SH.TF_DIFFUSE] = fi.diffuse
        tf[k, SH.TF_BRILLIANCE] = fi.brilliance
        tf[k, SH.TF_PHONG] = fi.phong
        tf[k, SH.TF_PHONG_SIZE] = fi.phong_size
        tf[k, SH.TF_SPECULAR] = fi.specular
        tf[k, SH.TF_INV_ROUGHNESS] = 1.0 / fi.roughness
        tf[k, SH.TF_REFL_MIN:SH.TF_REFL_MIN + 3] = fi.reflection_min
        tf[k, SH.TF_REFL_MAX:SH.TF_REFL_MAX + 3] = fi.reflection_max
        tf[k, SH.TF_REFL_FALLOFF] = fi.reflection_falloff
        tf[k, SH.TF_REFL_METALLIC] = fi.reflect_metallic
        tf[k, SH.TF_METALLIC] = fi.metallic
        tf[k, SH.TF_FRESNEL] = float(fi.reflection_fresnel)
    cm = np.array([e for c in cmaps for e in c], float).reshape(-1, 6)
    if len(cm) == 0:
        cm = np.zeros((1, 6))
    imgs = np.concatenate(images).astype(np.float64) if images else np.zeros((1, 5))
    info = np.array(img_info, np.int64).reshape(-1, 3) if img_info else np.zeros((1, 3), np.int64)
    return ti, tf, cm, imgs, info


def _flatten_lights(lights):
    L = np.zeros((len(lights), SH.LIGHT_WIDTH))
    max_cells = 1
    for k, l in enumerate(lights):
        L[k, SH.L_POS:SH.L_POS + 3] = l.position
        L[k, SH.L_COLOR:SH.L_COLOR + 3] = l.color
        L[k, SH.L_KIND] = {"point": SH.LIGHT_POINT, "spotlight": SH.LIGHT_SPOT,
                           "parallel": SH.LIGHT_PARALLEL}[l.kind]
        d = np.asarray(l.point_at, float) - np.asarray(l.position, float)
        dn = np.linalg.norm(d)
        L[k, SH.L_DIR:SH.L_DIR + 3] = d / dn if dn > 0 else (0.0, 0.0, 1.0)
        radius = l.radius
        falloff = max(l.falloff, radius)
        L[k, SH.L_COS_RADIUS] = math.cos(math.radians(radius))
        L[k, SH.L_COS_FALLOFF] = math.cos(math.radians(falloff))
        L[k, SH.L_TIGHTNESS] = l.tightness
        if l.area and (l.size1 > 1 or l.size2 > 1):
            L[k, SH.L_AREA] = 1.0
            L[k, SH.L_AXIS1:SH.L_AXIS1 + 3] = l.axis1
            L[k, SH.L_AXIS2:SH.L_AXIS2 + 3] = l.axis2
            max_cells = max(max_cells, l.size1 * l.size2)
        L[k, SH.L_SIZE1] = l.size1
        L[k, SH.L_SIZE2] = l.size2
        L[k, SH.L_ADAPTIVE] = l.adaptive
        L[k, SH.L_JITTER] = float(l.jitter)
        L[k, SH.L_CIRCULAR] = float(l.circular)
        L[k, SH.L_ORIENT] = float(l.orient)
        L[k, SH.L_SHADOWLESS] = float(l.shadowless)
        L[k, SH.L_FADE_DIST] = l.fade_distance
        L[k, SH.L_FADE_POWER] = l.fade_power
    return L, max_cells


def noise_permutation():
    """Permutation table for the gradient noise (fixed, so images are reproducible)."""
    p = np.random.RandomState(20090401).permutation(256).astype(np.int64)
    return np.concatenate([p, p, p[:2]])


class FlatScene:
    """The scene as arrays; ``kernel_tuple(accel)`` gives the tuple the kernels take."""

    def __init__(self, desc: M.SceneDescription):
        b = _Builder()
        for obj in desc.objects:
            b.add_top(obj)
        pis = [np.asarray(x, np.int64).reshape(-1, 5) for x in b.prim_i]
        pfs = [np.asarray(x, float).reshape(-1, PRIM_F_WIDTH) for x in b.prim_f]
        self.prim_i = np.concatenate(pis) if pis else np.zeros((0, 5), np.int64)
        self.prim_f = np.concatenate(pfs) if pfs else np.zeros((0, PRIM_F_WIDTH))
        # per-primitive bounds (bulk meshes store arrays)
        lo = np.full((len(self.prim_i), 3), np.inf)
        hi = np.full((len(self.prim_i), 3), -np.inf)
        bounded = np.zeros(len(self.prim_i), bool)
        row = 0
        for x, bd in zip(b.prim_i, b.bounds):
            n = len(x) if isinstance(x, np.ndarray) else 1
            if bd is not None:
                lo[row:row + n] = bd[0]
                hi[row:row + n] = bd[1]
                bounded[row:row + n] = True
            row += n
        refs = np.array([o[0] for o in b.objects], np.int64)
        obj_lo = np.full((len(refs), 3), np.inf)
        obj_hi = np.full((len(refs), 3), -np.inf)
        obj_bounded = np.zeros(len(refs), bool)
        for j, (ref, bd) in enumerate(b.objects):
            if ref >= 0:
                obj_bounded[j] = bounded[ref]
                obj_lo[j] = lo[ref]
                obj_hi[j] = hi[ref]
            elif bd is not None:
                obj_bounded[j] = True
                obj_lo[j] = bd[0]
                obj_hi[j] = bd[1]
        # an empty intersection (lo > hi) can never be hit
        empty = obj_bounded & np.any(obj_lo > obj_hi, axis=1)
        keep = ~empty
        refs, obj_lo, obj_hi, obj_bounded = refs[keep], obj_lo[keep], obj_hi[keep], obj_bounded[keep]
        self.obj_ref = refs
        self.bounded_idx = np.nonzero(obj_bounded)[0].astype(np.int64)
        self.unbounded_idx = np.nonzero(~obj_bounded)[0].astype(np.int64)
        self.obj_lo = np.ascontiguousarray(obj_lo[obj_bounded])
        self.obj_hi = np.ascontiguousarray(obj_hi[obj_bounded])
        cn = np.array(b.csg_nodes, np.int64).reshape(-1, 6)
        self.csg_i = cn if len(cn) else np.zeros((1, 6), np.int64)
        self.csg_kids = np.array(b.csg_kids, np.int64) if b.csg_kids else np.zeros(1, np.int64)
        self.csg_trees = np.array(b.csg_trees, np.int64).reshape(-1, 2) if b.csg_trees \
            else np.zeros((1, 2), np.int64)
        self.textures = b.tex_list or [b.default_texture]
        (self.tex_i, self.tex_f, self.cmap, self.images, self.image_info) = \
            _flatten_textures(self.textures)
        ints = b.interiors or [M.Interior()]
        self.interiors = np.zeros((len(ints), SH.INT_WIDTH))
        for k, it in enumerate(ints):
            self.interiors[k, SH.IN_IOR] = it.ior
            self.interiors[k, SH.IN_DISPERSION] = it.dispersion
            self.interiors[k, SH.IN_DISP_SAMPLES] = it.dispersion_samples
            self.interiors[k, SH.IN_FADE_DIST] = it.fade_distance
            self.interiors[k, SH.IN_FADE_POWER] = it.fade_power
            self.interiors[k, SH.IN_FADE_COLOR:SH.IN_FADE_COLOR + 3] = it.fade_color
        self.lights, self.max_area_cells = _flatten_lights(desc.lights)
        st = desc.settings
        g = np.zeros(SH.SETTINGS_WIDTH)
        g[SH.G_MAX_LEVEL] = st.max_trace_level
        g[SH.G_BAILOUT] = st.adc_bailout
        g[SH.G_AMBIENT:SH.G_AMBIENT + 3] = st.ambient_light
        g[SH.G_BACKGROUND:SH.G_BACKGROUND + 3] = desc.background[:3]
        self.settings = g
        self.perm = noise_permutation()
        self._accel = {}
        self.build_seconds = {}

    @property
    def n_primitives(self):
        return len(self.prim_i)

    def acceleration(self, kind="bvh"):
        """Built (and cached) acceleration arrays for ``kind`` in ('bvh', 'grid')."""
        if kind not in ("bvh", "grid"):
            raise ValueError(f"unknown acceleration structure {kind!r} (use 'bvh' or 'grid')")
        if kind not in self._accel:
            import time
            t0 = time.perf_counter()
            if kind == "bvh":
                nb, ni, order = build_bvh(self.obj_lo, self.obj_hi)
                order = self.bounded_idx[order] if len(order) else order.astype(np.int64)
                self._accel[kind] = (nb, ni, order.astype(np.int64))
            else:
                info, cstart, items = build_grid(self.obj_lo, self.obj_hi, 4.0)
                items = self.bounded_idx[items].astype(np.int32) if len(items) else items
                self._accel[kind] = (info, cstart, items)
            self.build_seconds[kind] = time.perf_counter() - t0
        return self._accel[kind]

    def kernel_tuple(self, kind="bvh"):
        """The 22 arrays the kernels take, in the order of the module docstring."""
        acc = self.acceleration(kind)
        if kind == "bvh":
            nb, ni, order = acc
            ginfo, gstart, gitems = np.zeros(9), np.zeros(2, np.int64), np.zeros(0, np.int32)
        else:
            nb, ni, order = np.zeros((0, 6)), np.zeros((0, 3), np.int32), np.zeros(0, np.int64)
            ginfo, gstart, gitems = acc
        return (self.prim_i, self.prim_f, self.obj_ref, self.csg_i, self.csg_kids, self.csg_trees,
                self.unbounded_idx, nb, ni, order, ginfo, gstart, gitems,
                self.tex_i, self.tex_f, self.cmap, self.images, self.image_info,
                self.interiors, self.lights, self.settings, self.perm)
