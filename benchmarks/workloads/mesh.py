"""Lit torus workloads: mesh_lit, mesh_lit_small (vertex arrays + glDrawElements),
immediate (glBegin/glNormal3f/glVertex3f from a Python loop) and accum (8 jittered
passes summed in the accumulation buffer).  Plain PyOpenGL programs."""
import math

from OpenGL.GL import *
from OpenGL.GLU import *

from . import scene


def light_the_scene():
    """Depth test, smooth shading, one directional white light, an orange shiny surface."""
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LESS)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene.MODEL_AMBIENT)
    for pname in (GL_DIFFUSE, GL_SPECULAR):
        glLightfv(GL_LIGHT0, pname, scene.LIGHT_COLOR)
    for pname in (GL_AMBIENT, GL_DIFFUSE):
        glMaterialfv(GL_FRONT_AND_BACK, pname, scene.SURFACE_COLOR)
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, scene.SURFACE_SPECULAR)
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, scene.SURFACE_SHININESS)
    glClearColor(*scene.BACKGROUND)


def perspective_camera(width, height, fovy=scene.FIELD_OF_VIEW):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(fovy, width / height, scene.NEAR, scene.FAR)
    glMatrixMode(GL_MODELVIEW)


def place_torus(spin):
    """Light in eye space (identity modelview), then the camera, then the spin."""
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, scene.LIGHT_DIRECTION)
    gluLookAt(*scene.EYE_POINT, *scene.LOOK_AT, *scene.UP_VECTOR)
    glRotatef(spin, 0.0, 0.0, 1.0)


class TorusArrays:
    """The torus as client-side vertex and normal arrays, drawn with one glDrawElements."""

    def __init__(self, rings, segments):
        self.positions, self.normals, triangles = scene.torus_mesh(rings, segments)
        self.elements = triangles.ravel()

    def draw(self):
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_NORMAL_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, self.positions)
        glNormalPointer(GL_FLOAT, 0, self.normals)
        glDrawElements(GL_TRIANGLES, len(self.elements), GL_UNSIGNED_INT, self.elements)
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisableClientState(GL_NORMAL_ARRAY)


class LitTorus:
    """A spinning lit torus at 1024x768 drawn from vertex arrays."""
    size = (1024, 768)
    accum = False

    def __init__(self, tessellation):
        self.tessellation = tessellation
        self.counts = {}

    def setup(self, width, height):
        self.mesh = TorusArrays(*self.tessellation)
        self.spin = 0.0
        light_the_scene()
        perspective_camera(width, height)
        self.counts = scene.torus_counts(*self.tessellation, width, height)

    def frame(self):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        place_torus(self.spin)
        self.spin += scene.SPIN_PER_FRAME
        self.mesh.draw()


class ImmediateTorus(LitTorus):
    """The 50k-triangle torus sent one glNormal3f + glVertex3f per corner from Python."""

    def __init__(self):
        super().__init__(scene.TORUS_SMALL)

    def setup(self, width, height):
        positions, normals, triangles = scene.torus_mesh(*self.tessellation)
        # Python floats in draw order, as a course program keeps its model
        self.corners = [(*map(float, normals[k]), *map(float, positions[k]))
                        for k in triangles.ravel()]
        self.spin = 0.0
        light_the_scene()
        perspective_camera(width, height)
        self.counts = scene.torus_counts(*self.tessellation, width, height)
        self.counts["gl_calls"] = 2 * len(self.corners) + 2

    def frame(self):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        place_torus(self.spin)
        self.spin += scene.SPIN_PER_FRAME
        glBegin(GL_TRIANGLES)
        for nx, ny, nz, x, y, z in self.corners:
            glNormal3f(nx, ny, nz)
            glVertex3f(x, y, z)
        glEnd()


class AccumulatedTorus:
    """8-pass jittered antialiasing of the small torus at 512x512: each pass shifts the
    frustum by a sub-pixel offset, draws, and adds 1/8 of the image to the accumulation
    buffer; GL_RETURN writes the average back."""
    size = (512, 512)
    accum = True
    passes = 8

    def __init__(self):
        self.counts = {}

    def setup(self, width, height):
        self.width, self.height = width, height
        self.mesh = TorusArrays(*scene.TORUS_SMALL)
        self.spin = 0.0
        glViewport(0, 0, width, height)
        light_the_scene()
        glClearAccum(0.0, 0.0, 0.0, 0.0)
        one = scene.torus_counts(*scene.TORUS_SMALL, width, height,
                                 fovy=scene.FIELD_OF_VIEW_SQUARE)
        self.counts = {k: self.passes * v for k, v in one.items()}

    def jittered_frustum(self, dx_pixels, dy_pixels):
        top = scene.NEAR * math.tan(math.radians(scene.FIELD_OF_VIEW_SQUARE) / 2.0)
        right = top * self.width / self.height
        # moving the window by (dx, dy) pixels moves the scene by (-dx, -dy)
        shift_x = -dx_pixels * 2.0 * right / self.width
        shift_y = -dy_pixels * 2.0 * top / self.height
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glFrustum(-right + shift_x, right + shift_x, -top + shift_y, top + shift_y,
                  scene.NEAR, scene.FAR)

    def frame(self):
        glClear(GL_ACCUM_BUFFER_BIT)
        for jx, jy in scene.JITTER_8[:self.passes]:
            self.jittered_frustum(jx - 0.5, jy - 0.5)
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
            place_torus(self.spin)
            self.mesh.draw()
            glAccum(GL_ACCUM, 1.0 / self.passes)
        glAccum(GL_RETURN, 1.0)
        self.spin += scene.SPIN_PER_FRAME
