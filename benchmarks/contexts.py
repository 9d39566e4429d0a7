"""GL contexts for the measuring child process.

softgl      softgl.offscreen (no window); OpenGL.* already maps to softgl via softgl.compat
egl         Mesa through PyOpenGL: EGL surfaceless platform, a pbuffer surface (the child
            is started with PYOPENGL_PLATFORM=egl EGL_PLATFORM=surfaceless)
glut        Mesa through PyOpenGL's GLUT (freeglut on GLX) in a window on an Xvfb display
            (LIBGL_ALWAYS_SOFTWARE=1): the only way to get an accumulation buffer on Mesa,
            whose EGL configs have none
"""
import ctypes


def softgl_context(width, height, accum):
    import softgl
    from OpenGL.GL import GL_BACK, glDrawBuffer, glReadBuffer
    softgl.offscreen(width, height, double=True, accum=accum)
    glDrawBuffer(GL_BACK)
    glReadBuffer(GL_BACK)


def egl_context(width, height):
    """RGBA8 + depth 24 + stencil 8 pbuffer with a desktop-GL (compatibility) context."""
    from OpenGL import EGL
    display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(display, ctypes.byref(major), ctypes.byref(minor)):
        raise RuntimeError("eglInitialize failed")
    wanted = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
              EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
              EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
              EGL.EGL_ALPHA_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_STENCIL_SIZE, 8,
              EGL.EGL_NONE]
    config = EGL.EGLConfig()
    found = EGL.EGLint()
    if not EGL.eglChooseConfig(display, (EGL.EGLint * len(wanted))(*wanted),
                               ctypes.byref(config), 1, ctypes.byref(found)) or found.value == 0:
        raise RuntimeError("no EGL config with a pbuffer, RGBA8, depth 24, stencil 8")
    size = [EGL.EGL_WIDTH, width, EGL.EGL_HEIGHT, height, EGL.EGL_NONE]
    surface = EGL.eglCreatePbufferSurface(display, config, (EGL.EGLint * len(size))(*size))
    if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
        raise RuntimeError("eglBindAPI(EGL_OPENGL_API) failed")
    context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)
    if not EGL.eglMakeCurrent(display, surface, surface, context):
        raise RuntimeError("eglMakeCurrent failed")
    # keep the handles alive for the life of the process
    egl_context.handles = (display, surface, context)


def glut_context(width, height, accum):
    from OpenGL import GLUT
    from OpenGL.GL import GL_BACK, glDrawBuffer, glReadBuffer
    GLUT.glutInit()
    mode = GLUT.GLUT_RGBA | GLUT.GLUT_DOUBLE | GLUT.GLUT_DEPTH | GLUT.GLUT_STENCIL
    if accum:
        mode |= GLUT.GLUT_ACCUM
    GLUT.glutInitDisplayMode(mode)
    GLUT.glutInitWindowSize(width, height)
    GLUT.glutCreateWindow(b"softgl benchmark")
    GLUT.glutDisplayFunc(lambda: None)
    for _ in range(3):       # let the window be mapped before drawing
        GLUT.glutMainLoopEvent()
    glDrawBuffer(GL_BACK)
    glReadBuffer(GL_BACK)


def create(kind, width, height, accum):
    if kind == "softgl":
        softgl_context(width, height, accum)
    elif kind == "egl":
        if accum:
            raise RuntimeError("Mesa's EGL configs have no accumulation buffer; use glut")
        egl_context(width, height)
    elif kind == "glut":
        glut_context(width, height, accum)
    else:
        raise ValueError(f"unknown context kind {kind!r}")
