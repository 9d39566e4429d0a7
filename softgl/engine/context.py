"""A GL context: its state, matrix stacks, framebuffer, objects, and the error flag.

One context is current at a time (`current`), as with glutSetWindow / eglMakeCurrent.
The facades look it up through `get()`, which raises NoContext when there is none.
"""
import os

import softgl
from softgl.error import GLError, NoContext
from softgl.GL import constants as C
from softgl.engine import state as S
from softgl.engine.framebuffer import Framebuffer
from softgl.engine.matrices import MatrixStack

current = None          # the current Context, or None


def get():
    """The current context; NoContext when none exists (a GL call before glutCreateWindow)."""
    ctx = current
    if ctx is None:
        raise NoContext("no current GL context: create a window (glutCreateWindow) or "
                        "call softgl.offscreen() first")
    return ctx


def make_current(ctx):
    global current
    current = ctx


class Context:
    """All the state behind the GL calls, and the objects they create."""

    def __init__(self, width, height, double=True, stereo=False, alpha=True, depth=True,
                 stencil=True, accum=False):
        self.framebuffer = Framebuffer(width, height, double, stereo, alpha, depth, stencil,
                                       accum)
        self.state = S.State(double_buffered=double, stereo=stereo)
        self.modelview = MatrixStack(S.MAX_MODELVIEW_STACK_DEPTH)
        self.projection = MatrixStack(S.MAX_PROJECTION_STACK_DEPTH)
        self.texture_matrix = [MatrixStack(S.MAX_TEXTURE_STACK_DEPTH)
                               for _ in range(S.MAX_TEXTURE_UNITS)]
        self.color_matrix = MatrixStack(2)
        self.error_flag = 0
        self.attrib_stack = []
        self.client_attrib_stack = []
        # display lists: name -> list of recorded operations (softgl.engine.display_list)
        self.lists = {}
        self.list_compiling = None         # the DisplayListRecorder while glNewList is open
        self.list_call_depth = 0
        # texture and buffer objects; name 0 is each target's default texture
        self.textures = {}
        self.default_textures = {t: S.TextureObject(0, t) for t in
                                 (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D,
                                  C.GL_TEXTURE_CUBE_MAP)}
        self.buffers = {}
        self.queries = {}
        # glBegin/glEnd
        self.begin_mode = None             # the primitive mode while inside glBegin/glEnd
        # selection and feedback (glRenderMode)
        self.select_buffer = None
        self.select_size = 0
        self.feedback_buffer = None
        self.feedback_type = 0
        self.feedback_records = []         # parsed records, as PyOpenGL returns them
        self.feedback_values = []          # the raw float stream of the feedback buffer
        self.name_stack = []
        self.select_hits = []
        self.select_overflow = False
        self.select_hit_pending = False
        self.select_min_z = 1.0
        self.select_max_z = 0.0
        # set by the window system (GLUT) to present the front buffer
        self.on_flush = None
        self.window = None
        # bumped by every state change that affects rendering, for the pipeline's caches
        self.version = 0
        w, h = self.framebuffer.width, self.framebuffer.height
        self.state.viewport = [0, 0, w, h]
        self.state.scissor_box = [0, 0, w, h]
        # softgl extension for unchanged programs: SOFTGL_PHONG_SHADING=blinn|phong
        phong = os.environ.get("SOFTGL_PHONG_SHADING", "").strip().lower()
        if phong not in ("", "0", "off", "no", "false"):
            from softgl.engine import phong as _phong
            _phong.set_phong_shading(True, "phong" if phong == "phong" else "blinn", ctx=self)

    # ------------------------------------------------------------------ errors
    def record_error(self, code):
        """Set the error flag unless an earlier error is still pending (§2.5)."""
        if self.error_flag == 0:
            self.error_flag = code

    def take_error(self):
        code, self.error_flag = self.error_flag, 0
        return code

    def matrix_stack(self, mode=None):
        """The stack glMatrixMode selects."""
        mode = self.state.matrix_mode if mode is None else mode
        if mode == C.GL_MODELVIEW:
            return self.modelview
        if mode == C.GL_PROJECTION:
            return self.projection
        if mode == C.GL_TEXTURE:
            return self.texture_matrix[self.state.active_texture]
        return self.color_matrix

    def bound_texture(self, target, unit=None):
        """The texture object bound to target on a unit (default: the active unit)."""
        unit = self.state.active_texture if unit is None else unit
        name = self.state.texture_units[unit].binding[target]
        if name == 0:
            return self.default_textures[target]
        return self.textures[name]


def fail(ctx, code, op, args=()):
    """Record a GL error for operation op; raise GLError at once when error checking is on.

    Inside glBegin/glEnd the error is only recorded (PyOpenGL checks errors at glEnd)."""
    ctx.record_error(code)
    if softgl.ERROR_CHECKING and ctx.begin_mode is None:
        ctx.error_flag = 0
        raise GLError(err=code, baseOperation=op, cArguments=tuple(args))
