# light_mixed_eight: all eight lights at once, of every kind: directional, point lights
# with constant / linear / quadratic attenuation, spotlights with several cutoffs and
# exponents, a light with an ambient part and one given in homogeneous coordinates
# (w = 2); local viewer and the separate specular colour on a fine sphere and floor.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

LIGHTS = [
    dict(position=[1, 1, 1, 0], diffuse=[0.3, 0.1, 0.1, 1]),
    dict(position=[-2, 1, 1, 1], diffuse=[0.1, 0.5, 0.1, 1], attenuation=(0.5, 0.3, 0)),
    dict(position=[2, -1, 1, 1], diffuse=[0.1, 0.1, 0.6, 1], attenuation=(0.2, 0, 0.4)),
    dict(position=[0, 2, 0, 1], diffuse=[0.6, 0.6, 0.2, 1], spot=([0, -1, -0.3], 25, 2)),
    dict(position=[-1, 0, 2, 1], diffuse=[0.5, 0.2, 0.5, 1], spot=([0.4, 0, -1], 10, 0)),
    dict(position=[3, 3, 3, 2], diffuse=[0.2, 0.3, 0.3, 1], ambient=[0.1, 0.05, 0, 1]),
    dict(position=[0, -2, 1, 1], diffuse=[0.3, 0.3, 0.3, 1], spot=([0, 1, -0.5], 60, 30),
         attenuation=(1, 0.2, 0)),
    dict(position=[0, 0, 1, 0], diffuse=[0.1, 0.1, 0.1, 1]),
]


def display():
    glClearColor(0.05, 0.05, 0.05, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1])
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glLoadIdentity()
    glTranslatef(0, 0, -5)
    for i, spec in enumerate(LIGHTS):
        light = GL_LIGHT0 + i
        glEnable(light)
        glLightfv(light, GL_POSITION, spec["position"])
        glLightfv(light, GL_DIFFUSE, spec["diffuse"])
        glLightfv(light, GL_SPECULAR, spec["diffuse"])
        glLightfv(light, GL_AMBIENT, spec.get("ambient", [0, 0, 0, 1]))
        kc, kl, kq = spec.get("attenuation", (1, 0, 0))
        glLightf(light, GL_CONSTANT_ATTENUATION, kc)
        glLightf(light, GL_LINEAR_ATTENUATION, kl)
        glLightf(light, GL_QUADRATIC_ATTENUATION, kq)
        if "spot" in spec:
            direction, cutoff, exponent = spec["spot"]
            glLightfv(light, GL_SPOT_DIRECTION, direction)
            glLightf(light, GL_SPOT_CUTOFF, cutoff)
            glLightf(light, GL_SPOT_EXPONENT, exponent)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [1, 1, 1, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.9, 0.9, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.8, 0.8, 0.8, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 24)
    glutSolidSphere(1.0, 40, 30)
    glNormal3f(0, 1, 0)
    for i in range(16):
        z0, z1 = -3 + 0.25 * i, -3 + 0.25 * (i + 1)
        glBegin(GL_QUAD_STRIP)
        for j in range(25):
            x = -3 + 0.25 * j
            glVertex3f(x, -1.2, z1)
            glVertex3f(x, -1.2, z0)
        glEnd()
    for i in range(8):
        glDisable(GL_LIGHT0 + i)
    glDisable(GL_LIGHTING)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"light_mixed_eight")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
