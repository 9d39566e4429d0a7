"""The Scene object: a parsed scene, flattened once, rendered as often as wanted."""
from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import numpy as np

from . import model as M
from .accel import (N_STATS, ST_CAMERA, ST_NODES, ST_REFLECT, ST_REFRACT, ST_SHADOW,
                    ST_SHADOW_CACHE, ST_TESTS, ST_TIR, ST_TRANSMIT)
from .compile import FlatScene
from .render import CAM_WIDTH, C_APERTURE, C_BLUR, C_DIR, C_FOCAL, C_KIND, C_LOC, C_RIGHT, C_UP, \
    render_jobs

TILE = 16


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    """Linear [0, 1] values to 8-bit sRGB codes, rounded as POV-Ray writes its PNGs."""
    c = np.clip(linear, 0.0, 1.0)
    s = np.where(c <= 0.0031308, 12.92 * c, 1.055 * np.power(c, 1.0 / 2.4) - 0.055)
    return np.floor(s * 255.0 + 0.5).astype(np.uint8)


@dataclass
class RenderStats:
    """What the last render did, in the spirit of POV-Ray's closing statistics."""
    width: int = 0
    height: int = 0
    camera_rays: int = 0
    shadow_rays: int = 0
    shadow_cache_hits: int = 0
    reflected_rays: int = 0
    refracted_rays: int = 0
    transmitted_rays: int = 0
    internal_reflections: int = 0
    intersection_tests: int = 0
    accel_nodes: int = 0
    supersampled_pixels: int = 0
    primitives: int = 0
    accel: str = "bvh"
    accel_build_s: float = 0.0
    flatten_s: float = 0.0
    trace_s: float = 0.0
    threads: int = 1
    extra: dict = field(default_factory=dict)

    def report(self) -> str:
        """Text block like POV-Ray's render statistics."""
        total = (self.camera_rays + self.reflected_rays + self.refracted_rays
                 + self.transmitted_rays + self.internal_reflections)
        lines = [
            "----------------------------------------------------------------------------",
            f"Render Statistics",
            f"Image Resolution {self.width} x {self.height}",
            "----------------------------------------------------------------------------",
            f"Primitives:          {self.primitives:>12}   acceleration: {self.accel}"
            f" (built in {self.accel_build_s:.3f} s)",
            f"Camera Rays:         {self.camera_rays:>12}",
            f"Reflected Rays:      {self.reflected_rays:>12}",
            f"Refracted Rays:      {self.refracted_rays:>12}",
            f"Transmitted Rays:    {self.transmitted_rays:>12}",
            f"Internal Reflected:  {self.internal_reflections:>12}",
            f"Total Rays:          {total:>12}   (excluding shadow rays)",
            f"Shadow Rays:         {self.shadow_rays:>12}   cache hits: {self.shadow_cache_hits}",
            f"Intersection Tests:  {self.intersection_tests:>12}   nodes/cells visited: {self.accel_nodes}",
            f"Supersampled Pixels: {self.supersampled_pixels:>12}",
            "----------------------------------------------------------------------------",
            f"Trace Time:       {self.trace_s:8.3f} s on {self.threads} thread(s)"
            f"  ({total / max(self.trace_s, 1e-9) / 1e6:.2f} Mrays/s)",
        ]
        return "\n".join(lines)


class Scene:
    """A loaded POV-Ray scene.  ``render`` returns an (H, W, 3) uint8 sRGB image."""

    def __init__(self, description: M.SceneDescription):
        self.description = description
        t0 = time.perf_counter()
        self.flat = FlatScene(description)
        self.flatten_seconds = time.perf_counter() - t0
        self.last_stats: RenderStats | None = None
        self.last_linear: np.ndarray | None = None

    @property
    def filename(self):
        return self.description.filename

    def camera_array(self, width, height):
        cam = self.description.camera
        c = np.zeros(CAM_WIDTH)
        c[C_KIND] = 1.0 if cam.kind == "orthographic" else 0.0
        c[C_LOC:C_LOC + 3] = cam.location
        d = np.asarray(cam.direction, float)
        c[C_DIR:C_DIR + 3] = d / np.linalg.norm(d) if cam.kind == "orthographic" else d
        c[C_RIGHT:C_RIGHT + 3] = cam.right
        c[C_UP:C_UP + 3] = cam.up
        c[C_APERTURE] = cam.aperture
        c[C_BLUR] = cam.blur_samples
        if cam.focal_point_set:
            dn = d / np.linalg.norm(d)
            c[C_FOCAL] = float(np.dot(np.asarray(cam.focal_point) - cam.location, dn))
        else:
            c[C_FOCAL] = float(np.linalg.norm(d))
        if not np.all(np.isfinite(c)):
            raise ValueError("camera has non-finite vectors")
        return c

    def render(self, width: int, height: int, threads: int | None = None, accel: str = "bvh",
               antialias: bool = False, aa_threshold: float = 0.3, aa_depth: int = 3,
               jitter: bool = False, jitter_amount: float = 1.0, progress: bool = False,
               seed: int = 0) -> np.ndarray:
        """Render at width x height; returns (height, width, 3) uint8 encoded like POV-Ray's
        default PNG (sRGB).  ``threads`` None uses all cores; ``accel`` 'bvh' or 'grid';
        ``antialias`` is POV-Ray's +A (adaptive supersampling of pixels that differ from
        a neighbour by more than ``aa_threshold``, on an aa_depth^2 grid, +J jitter)."""
        import numba

        width = int(width)
        height = int(height)
        if not (1 <= width <= 32768 and 1 <= height <= 32768):
            raise ValueError("image size must be between 1 and 32768 pixels per side")
        if not 1 <= aa_depth <= 9:
            raise ValueError("aa_depth must be between 1 and 9")
        S = self.flat.kernel_tuple(accel)
        cam = self.camera_array(width, height)
        n_threads = numba.config.NUMBA_NUM_THREADS if threads is None else int(threads)
        if n_threads < 1:
            raise ValueError("threads must be at least 1")
        n_threads = min(n_threads, numba.config.NUMBA_NUM_THREADS)
        old_threads = numba.get_num_threads()
        numba.set_num_threads(n_threads)
        try:
            image, stats, t_trace, n_ss = self._trace(S, cam, width, height, antialias,
                                                      aa_threshold, aa_depth, jitter,
                                                      jitter_amount, progress, seed)
        finally:
            numba.set_num_threads(old_threads)
        self.last_linear = image
        st = RenderStats(width=width, height=height, accel=accel, threads=n_threads,
                         primitives=self.flat.n_primitives, trace_s=t_trace,
                         flatten_s=self.flatten_seconds,
                         accel_build_s=self.flat.build_seconds.get(accel, 0.0),
                         supersampled_pixels=n_ss)
        tot = stats.sum(axis=0)
        st.camera_rays = int(tot[ST_CAMERA])
        st.shadow_rays = int(tot[ST_SHADOW])
        st.shadow_cache_hits = int(tot[ST_SHADOW_CACHE])
        st.reflected_rays = int(tot[ST_REFLECT])
        st.refracted_rays = int(tot[ST_REFRACT])
        st.transmitted_rays = int(tot[ST_TRANSMIT])
        st.internal_reflections = int(tot[ST_TIR])
        st.intersection_tests = int(tot[ST_TESTS])
        st.accel_nodes = int(tot[ST_NODES])
        self.last_stats = st
        return self.encode(image)

    def encode(self, linear):
        g = self.description.settings.assumed_gamma
        if g != 1.0:
            linear = np.power(np.clip(linear, 0.0, 1.0), g)
        return srgb_encode(linear)

    def _trace(self, S, cam, width, height, antialias, aa_threshold, aa_depth, jitter,
               jitter_amount, progress, seed):
        tiles = np.array([(x, y, min(x + TILE, width), min(y + TILE, height))
                          for y in range(0, height, TILE) for x in range(0, width, TILE)],
                         np.int64)
        image = np.zeros((height, width, 3), np.float32)
        stats = np.zeros((len(tiles), N_STATS), np.int64)
        max_cells = max(1, int(self.flat.max_area_cells))
        bar = None
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=height * width, unit="px", unit_scale=True, leave=False,
                       desc=os.path.basename(self.filename))
        t0 = time.perf_counter()
        nbatch = max(1, min(len(tiles), 24 if progress else 1))
        for k in range(nbatch):
            lo = k * len(tiles) // nbatch
            hi = (k + 1) * len(tiles) // nbatch
            sub = tiles[lo:hi]
            render_jobs(S, cam, sub, width, height, image, stats[lo:hi], seed, max_cells, 1, 0.0)
            if bar is not None:
                bar.update(int(((sub[:, 2] - sub[:, 0]) * (sub[:, 3] - sub[:, 1])).sum()))
        n_ss = 0
        if antialias:
            lin = image.astype(np.float64)
            diff = np.zeros((height, width), bool)
            d = np.abs(lin[:, 1:] - lin[:, :-1]).sum(axis=2) > aa_threshold
            diff[:, 1:] |= d
            diff[:, :-1] |= d
            d = np.abs(lin[1:] - lin[:-1]).sum(axis=2) > aa_threshold
            diff[1:] |= d
            diff[:-1] |= d
            ys, xs = np.nonzero(diff)
            pixels = np.stack([xs, ys], axis=1).astype(np.int64)
            n_ss = len(pixels)
            if n_ss:
                jobs = np.stack([xs, ys, xs + 1, ys + 1], axis=1).astype(np.int64)
                st2 = np.zeros((n_ss, N_STATS), np.int64)
                render_jobs(S, cam, jobs, width, height, image, st2, seed, max_cells,
                            int(aa_depth), float(jitter_amount if jitter else 0.0))
                stats = np.concatenate([stats, st2])
        t_trace = time.perf_counter() - t0
        if bar is not None:
            bar.close()
        return image, stats, t_trace, n_ss

    def save(self, image: np.ndarray, path: str):
        """Write an image returned by render() (PNG unless the extension says otherwise)."""
        from PIL import Image
        Image.fromarray(np.ascontiguousarray(image), "RGB").save(path)
