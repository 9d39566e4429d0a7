# core_pixel_transfer: glPixelTransfer scale and bias per channel, and colour maps
# (glPixelMapfv with GL_MAP_COLOR, red and green), applied by glDrawPixels (and glCopyPixels) to a grey
# ramp; then everything is reset.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

ramp = np.tile(np.linspace(0, 255, 120).astype(np.uint8)[None, :, None], (16, 1, 3))


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glWindowPos2i(4, 108)
    glDrawPixels(120, 16, GL_RGB, GL_UNSIGNED_BYTE, ramp)
    glPixelTransferf(GL_RED_SCALE, 0.5)
    glPixelTransferf(GL_BLUE_BIAS, 0.3)
    glWindowPos2i(4, 88)
    glDrawPixels(120, 16, GL_RGB, GL_UNSIGNED_BYTE, ramp)
    glPixelTransferf(GL_GREEN_SCALE, -1.0)
    glPixelTransferf(GL_GREEN_BIAS, 1.0)                # green inverted
    glWindowPos2i(4, 68)
    glDrawPixels(120, 16, GL_RGB, GL_UNSIGNED_BYTE, ramp)
    for name in ("RED", "GREEN", "BLUE"):
        glPixelTransferf(globals()["GL_%s_SCALE" % name], 1.0)
        glPixelTransferf(globals()["GL_%s_BIAS" % name], 0.0)
    # smooth 256-entry maps (a neighbouring entry is never far off): red squared, green
    # inverted.  The image has no blue: Mesa 22's gallium drivers get the blue map wrong
    # (llvmpipe ignores it, softpipe applies the red map), but all agree on blue 0 -> 0.
    entries = np.arange(256) / 255.0
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, (entries ** 2).astype(np.float32))
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, (1.0 - entries).astype(np.float32))
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE)
    glWindowPos2i(4, 48)
    no_blue = ramp.copy()
    no_blue[:, :, 2] = 0
    glDrawPixels(120, 16, GL_RGB, GL_UNSIGNED_BYTE, no_blue)
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE)
    glPixelTransferf(GL_RED_BIAS, -0.5)                 # applied to glCopyPixels too
    glWindowPos2i(4, 28)
    glCopyPixels(4, 108, 120, 16, GL_COLOR)
    glPixelTransferf(GL_RED_BIAS, 0.0)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_pixel_transfer")
glutDisplayFunc(display)
glutMainLoop()
