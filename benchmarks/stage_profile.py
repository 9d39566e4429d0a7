"""Time per pipeline stage for one softgl frame (`run.py --profile`).

softgl exposes no stage timers, so this wraps the engine's stage functions (found by
module and name) in timers for the length of one frame: every loaded module attribute
that *is* such a function is replaced, so callers that imported it by name are timed
too.  Times are exclusive (a stage's time excludes the stages it calls); whatever runs
outside all of them (the GL facade, Python glue, the workload's own loop) is reported as
"API + Python glue".  Call only after the warm-up frames, so no kernel gets compiled
while its callers are swapped out.
"""
import sys
import time
from collections import defaultdict

# (module, attribute, stage).  Missing ones are skipped: the engine moves on.
STAGES = [
    ("softgl.GL.framebuffer_ops", "glClear", "clear"),
    ("softgl.engine.immediate", "end", "immediate: glEnd batch"),
    ("softgl.engine.arrays", "read_batch", "vertex arrays: read"),
    ("softgl.engine.arrays", "read_indices", "vertex arrays: read"),
    ("softgl.engine.pipeline", "draw", "pipeline glue"),
    ("softgl.engine.vertex", "process", "vertex: transform"),
    ("softgl.engine.lighting", "shade_vertices", "vertex: lighting"),
    ("softgl.engine.texgen", "texture_coordinates", "vertex: texcoords"),
    ("softgl.engine.assembly", "assemble", "primitive assembly"),
    ("softgl.engine.pipeline", "RasterSetup", "state packing"),
    ("softgl.engine.clip", "outcodes", "clip"),
    ("softgl.engine.clip", "clip_polygons", "clip"),
    ("softgl.engine.clip", "clip_segments", "clip"),
    ("softgl.engine.clip", "window_coordinates", "viewport transform"),
    ("softgl.engine.pipeline", "_draw_polygons", "facing, culling, polygon mode"),
    ("softgl.engine.pipeline", "_draw_segments", "line setup"),
    ("softgl.engine.pipeline", "_draw_points", "point setup"),
    ("softgl.engine.raster.line_setup", "line_quads", "line setup"),
    ("softgl.engine.raster.line_setup", "stipple_pieces", "line setup"),
    ("softgl.engine.raster.triangles", "snap_vertices", "raster: snapping vertices"),
    ("softgl.engine.raster.triangles", "raster_triangles", "raster + fragment ops"),
    ("softgl.engine.raster.points", "draw_points", "raster + fragment ops"),
    ("softgl.engine.antialias", "draw_smooth_triangles", "raster + fragment ops (smooth)"),
    ("softgl.engine.antialias", "draw_smooth_lines", "raster + fragment ops (smooth)"),
    ("softgl.engine.antialias", "draw_smooth_points", "raster + fragment ops (smooth)"),
    ("softgl.engine.accumulation", "accum", "glAccum"),
]
GLUE = "API + Python glue"


class StageTimer:
    def __init__(self):
        self.seconds = defaultdict(float)
        self.calls = defaultdict(int)
        self._inner = []        # per active timed call: time spent in timed callees
        self._swapped = []      # (namespace, name, original)

    def _timed(self, function, stage):
        def timed(*args, **kwargs):
            start = time.perf_counter()
            self._inner.append(0.0)
            try:
                return function(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - start
                self.seconds[stage] += elapsed - self._inner.pop()
                self.calls[stage] += 1
                if self._inner:
                    self._inner[-1] += elapsed
        timed.__wrapped__ = function
        return timed

    def install(self, extra_namespaces=()):
        originals = {}
        for module_name, attribute, stage in STAGES:
            module = sys.modules.get(module_name)
            target = getattr(module, attribute, None) if module else None
            if target is not None and id(target) not in originals:
                originals[id(target)] = (target, self._timed(target, stage))
        namespaces = [vars(m) for m in list(sys.modules.values()) if m is not None
                      and getattr(m, "__name__", "").startswith("softgl")]
        namespaces += [ns for ns in extra_namespaces]
        for ns in namespaces:
            for name, value in list(ns.items()):
                hit = originals.get(id(value))
                if hit is not None and hit[0] is value:
                    ns[name] = hit[1]
                    self._swapped.append((ns, name, value))

    def uninstall(self):
        for ns, name, value in reversed(self._swapped):
            ns[name] = value
        self._swapped.clear()

    def report(self, frame_seconds):
        """[(stage, ms, calls)] by descending time, with the untimed rest as GLUE."""
        rows = sorted(((s, 1e3 * t, self.calls[s]) for s, t in self.seconds.items()),
                      key=lambda r: -r[1])
        rest = 1e3 * frame_seconds - sum(ms for _, ms, _ in rows)
        rows.append((GLUE, max(rest, 0.0), 0))
        return rows


def profile_frame(frame, finish, extra_namespaces=()):
    """Run frame() + finish() once with stage timers; returns (frame ms, rows)."""
    timer = StageTimer()
    timer.install(extra_namespaces)
    try:
        start = time.perf_counter()
        frame()
        finish()
        elapsed = time.perf_counter() - start
    finally:
        timer.uninstall()
    return 1e3 * elapsed, timer.report(elapsed)
