"""The command line a new user meets: `python -m softgl run` on an unmodified PyOpenGL
program (frames to PNG files, input events), the import hook, and `python -m softgl demo`."""
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parent.parent

PROGRAM = textwrap.dedent('''
    from OpenGL.GL import *
    from OpenGL.GLUT import *
    import sys
    import OpenGL
    assert OpenGL.__name__ == "softgl"            # the hook made OpenGL resolve to softgl
    state = {"r": 0.0}

    def display():
        glClearColor(state["r"], 0.0, 0.0, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()

    def keyboard(key, x, y):
        assert isinstance(key, bytes)             # PyOpenGL delivers keys as bytes
        if key == b"r":
            state["r"] = 1.0
        glutPostRedisplay()

    def idle():
        glutPostRedisplay()

    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
    glutInitWindowSize(40, 30)
    glutCreateWindow(b"launcher test")
    glutDisplayFunc(display)
    glutKeyboardFunc(keyboard)
    glutIdleFunc(idle)
    print("argv", sys.argv[1:])
    glutMainLoop()
''')


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "softgl", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=900)


def test_run_writes_frames_and_delivers_events(tmp_path):
    prog = tmp_path / "prog.py"
    prog.write_text(PROGRAM)
    out = run("run", str(prog), "--frames", "3", "--output", str(tmp_path / "f%03d.png"),
              "--key", "r@2", "--", "extra", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "argv ['extra']" in out.stdout
    frames = [np.asarray(Image.open(tmp_path / ("f%03d.png" % i))) for i in range(3)]
    assert frames[0].shape == (30, 40, 3)
    assert frames[1][0, 0, 0] == 0 and frames[2][0, 0, 0] == 255   # the key arrived before frame 2


def test_run_reports_a_missing_program(tmp_path):
    out = run("run", str(tmp_path / "nope.py"), cwd=tmp_path)
    assert out.returncode == 2 and "no such program" in out.stderr


def test_demo_renders_a_png(tmp_path):
    out = run("demo", "-o", str(tmp_path / "demo.png"), "--size", "160x120", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    img = np.asarray(Image.open(tmp_path / "demo.png"))
    assert img.shape == (120, 160, 3)
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50       # a real picture


def test_run_program_in_process_returns_frames(tmp_path):
    from softgl.GLUT import events
    from softgl.launcher import run_program
    prog = tmp_path / "prog.py"
    prog.write_text(PROGRAM)
    frames = run_program(str(prog), frames=2, events=[events.parse("key", "r@1")])
    assert len(frames) == 2
    assert frames[0][0, 0, 0] == 0 and frames[1][0, 0, 0] == 255


def test_phong_shading_from_the_environment(monkeypatch):
    import softgl
    from softgl import GL
    from softgl.engine import phong
    for value, on, reflection in (("phong", True, "phong"), ("blinn", True, "blinn"),
                                  ("0", False, None), ("", False, None)):
        monkeypatch.setenv("SOFTGL_PHONG_SHADING", value)
        ctx = softgl.offscreen(8, 8)
        assert bool(GL.glIsEnabled(GL.SOFTGL_PHONG_SHADING)) == on
        if on:
            assert ctx.state.phong_reflection == phong.REFLECTIONS[reflection]
