# reference: text
# text_raster_pos: the current raster position: glRasterPos goes through the modelview,
# projection and viewport transforms and latches the current colour and texture
# coordinate; a position outside the view volume is invalid; glBitmap advances a valid
# position only; glWindowPos sets window coordinates directly (always valid).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys


def fmt(values):
    return " ".join("%.3f" % (round(float(v), 3) + 0.0) for v in np.asarray(values).ravel())


def show(label):
    valid = bool(np.asarray(glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID)).ravel()[0])
    print(label)
    print("    position", fmt(glGetFloatv(GL_CURRENT_RASTER_POSITION)), "valid", int(valid))
    print("    colour", fmt(glGetFloatv(GL_CURRENT_RASTER_COLOR)),
          "distance", fmt(glGetFloatv(GL_CURRENT_RASTER_DISTANCE)),
          "texcoord", fmt(glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS)))


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(100, 80)
glutCreateWindow(b"text_raster_pos")
glViewport(0, 0, 100, 80)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glOrtho(0, 10, 0, 8, -1, 1)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glColor3f(0.25, 0.5, 0.75)
glTexCoord2f(0.5, 0.25)
glRasterPos2f(2, 3)
show("glRasterPos2f(2, 3) under glOrtho(0, 10, 0, 8)")
glColor3f(1, 0, 0)
show("after glColor3f(1, 0, 0): the raster colour is unchanged")
glTranslatef(1, 1, 0)
glRasterPos3f(2, 3, 0.5)
show("glTranslatef(1, 1, 0); glRasterPos3f(2, 3, 0.5)")
glBitmap(0, 0, 0, 0, 7.5, -2.25, None)
show("glBitmap moves by (7.5, -2.25)")
glRasterPos2f(20, 3)
show("glRasterPos2f(20, 3): outside the view volume")
glBitmap(0, 0, 0, 0, 5, 5, None)
show("glBitmap on an invalid position: nothing moves")
glLoadIdentity()
glWindowPos2f(-5, 300)
show("glWindowPos2f(-5, 300)")
glWindowPos3f(10, 20, 0.25)
show("glWindowPos3f(10, 20, 0.25)")
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(60, 1.25, 1, 10)
glMatrixMode(GL_MODELVIEW)
glRasterPos4f(1, 1, -4, 1)
show("glRasterPos4f(1, 1, -4, 1) in perspective")
glRasterPos4f(2, 2, -8, 2)
show("glRasterPos4f(2, 2, -8, 2): the same point")
print("glGetError", int(glGetError()))
