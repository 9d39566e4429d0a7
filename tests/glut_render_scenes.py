"""Scenes that draw GLUT shapes and text, shared by tools/check_glut_shapes.py (which
renders them with freeglut on Mesa into tests/data/glut_render_mesa.npz) and
tests/pending_test_glut_render.py (which renders them with softgl).

Each scene is a function (GL, GLUT) -> None drawing one WIDTH x HEIGHT frame, where GL is
an OpenGL.GL-like module and GLUT provides the glut* shape and font functions and the font
handles (OpenGL.GLUT for freeglut, softgl.GLUT for softgl).
"""
WIDTH, HEIGHT = 128, 96


def _lit_scene(GL):
    GL.glViewport(0, 0, WIDTH, HEIGHT)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.8, 0.6, 0.3, 1))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glTranslatef(0, 0, -4)
    GL.glRotatef(25, 1, 0, 0)
    GL.glRotatef(-35, 0, 1, 0)


def _at(GL, x, y, z, draw):
    GL.glPushMatrix()
    GL.glTranslatef(x, y, z)
    draw()
    GL.glPopMatrix()


def teapot(GL, GLUT):
    _lit_scene(GL)
    GLUT.glutSolidTeapot(0.9)


def round_shapes(GL, GLUT):
    _lit_scene(GL)
    _at(GL, -1.1, 0.4, 0, lambda: GLUT.glutSolidSphere(0.6, 14, 10))
    _at(GL, 1.0, -0.5, 0, lambda: GLUT.glutSolidCone(0.5, 1.0, 12, 4))
    _at(GL, 0.3, 0.6, -1.2, lambda: GLUT.glutSolidTorus(0.2, 0.5, 10, 16))
    _at(GL, -0.2, -0.7, 0.8, lambda: GLUT.glutSolidCylinder(0.3, 0.6, 10, 3))


def polyhedra(GL, GLUT):
    _lit_scene(GL)
    _at(GL, -1.2, 0.5, 0, lambda: GLUT.glutSolidIcosahedron())
    _at(GL, 1.1, 0.5, 0, lambda: GLUT.glutSolidCube(1.1))
    _at(GL, -0.9, -0.8, 0.5, lambda: GLUT.glutSolidOctahedron())
    GL.glEnable(GL.GL_NORMALIZE)             # the dodecahedron is scaled down
    _at(GL, 0.8, -0.8, 0.5, lambda: (GL.glScalef(0.45, 0.45, 0.45),
                                    GLUT.glutSolidDodecahedron()))
    GL.glDisable(GL.GL_NORMALIZE)


def wireframes(GL, GLUT):
    _lit_scene(GL)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glColor3f(1, 1, 0.6)
    _at(GL, -1.1, 0.3, 0, lambda: GLUT.glutWireSphere(0.7, 10, 8))
    _at(GL, 1.0, 0.3, 0, lambda: GLUT.glutWireTorus(0.2, 0.5, 8, 12))
    _at(GL, 0, -0.8, 0.5, lambda: GLUT.glutWireTeapot(0.5))


def _pixel_scene(GL):
    GL.glViewport(0, 0, WIDTH, HEIGHT)
    GL.glClearColor(0, 0, 0, 1)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, WIDTH, 0, HEIGHT, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def bitmap_text(GL, GLUT):
    _pixel_scene(GL)
    lines = [("GLUT_BITMAP_8_BY_13", b"8x13 AgWy\nline 2"), ("GLUT_BITMAP_9_BY_15", b"9x15 Qj"),
             ("GLUT_BITMAP_HELVETICA_10", b"Helvetica 10"),
             ("GLUT_BITMAP_HELVETICA_12", b"Helvetica 12"),
             ("GLUT_BITMAP_HELVETICA_18", b"Helv 18"),
             ("GLUT_BITMAP_TIMES_ROMAN_10", b"Times Roman 10"),
             ("GLUT_BITMAP_TIMES_ROMAN_24", b"Times")]
    y = HEIGHT - 12
    for i, (font, text) in enumerate(lines):
        GL.glColor3f(1, 0.5 + 0.07 * i, 0.3)
        GL.glRasterPos2i(3 + 2 * i, y)
        GLUT.glutBitmapString(getattr(GLUT, font), text)
        y -= 12 if i else 24
    GL.glRasterPos2f(90.5, 20.25)
    for c in b"#@~":
        GLUT.glutBitmapCharacter(GLUT.GLUT_BITMAP_HELVETICA_18, c)


def stroke_text(GL, GLUT):
    _pixel_scene(GL)
    GL.glColor3f(0.6, 1, 0.6)
    GL.glTranslatef(3.5, 62.25, 0)
    GL.glScalef(0.15, 0.15, 1)
    GLUT.glutStrokeString(GLUT.GLUT_STROKE_ROMAN, b"Roman 0.15\nAbc{}")
    GL.glLoadIdentity()
    GL.glTranslatef(2.25, 8.5, 0)
    GL.glRotatef(8, 0, 0, 1)
    GL.glScalef(0.11, 0.13, 1)
    for c in b"Mono ~&%":
        GLUT.glutStrokeCharacter(GLUT.GLUT_STROKE_MONO_ROMAN, c)


SCENES = {"teapot": teapot, "round_shapes": round_shapes, "polyhedra": polyhedra,
          "wireframes": wireframes, "bitmap_text": bitmap_text, "stroke_text": stroke_text}
