"""Shared plumbing for the Mesa reference tools (tools/mesa_reference.py, tools/mesa_errors.py).

These tools are for maintainers only: they drive Mesa (llvmpipe / softpipe, both CPU
rasterizers) through PyOpenGL and freeglut under a virtual X server, and write the reference
data that softgl's tests compare against.  Nothing here is imported by softgl or its tests.

Requirements (not needed by users or CI):
    python -m venv .mesa-venv && .mesa-venv/bin/pip install pyopengl numpy pillow
    apt-get install xvfb freeglut3-dev libgl1-mesa-dri
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

PROJECT_ROOT = Path(__file__).resolve().parent.parent
REFERENCE_DIR = PROJECT_ROOT / "tests" / "references"
PROGRAM_DIR = PROJECT_ROOT / "tests" / "programs"
EXAMPLE_DIR = PROJECT_ROOT / "examples"
MESA_VENV_PYTHON = PROJECT_ROOT / ".mesa-venv" / "bin" / "python"

DRIVERS = ("llvmpipe", "softpipe")
XVFB_SCREEN = "1024x768x24"
_UNDER_XVFB_FLAG = "SOFTGL_MESA_TOOL_UNDER_XVFB"


def mesa_python():
    """The interpreter that has PyOpenGL: this one if it can import OpenGL, else .mesa-venv's."""
    try:
        import OpenGL  # noqa: F401
        return sys.executable
    except ImportError:
        pass
    if MESA_VENV_PYTHON.exists():
        return str(MESA_VENV_PYTHON)
    raise SystemExit(
        "PyOpenGL not found.  Create the tools venv first:\n"
        "    python -m venv .mesa-venv && .mesa-venv/bin/pip install pyopengl numpy pillow")


def ensure_display(argv):
    """Re-run this tool under `xvfb-run` when there is no X display (GLUT needs one).

    Returns only when a display is available; otherwise replaces the process.
    """
    if os.environ.get("DISPLAY") or os.environ.get(_UNDER_XVFB_FLAG):
        return
    xvfb_run = shutil.which("xvfb-run")
    if not xvfb_run:
        raise SystemExit("No DISPLAY and no xvfb-run (apt-get install xvfb).")
    env = dict(os.environ)
    env[_UNDER_XVFB_FLAG] = "1"
    cmd = [xvfb_run, "-a", "-s", "-screen 0 %s +extension GLX" % XVFB_SCREEN,
           mesa_python(), *argv]
    sys.stdout.flush()
    sys.stderr.flush()
    completed = subprocess.run(cmd, env=env)
    raise SystemExit(completed.returncode)


def mesa_env(driver):
    """Environment for a child process that must render with Mesa's `driver` through GLX."""
    if driver not in DRIVERS:
        raise ValueError("driver must be one of %s, not %r" % (DRIVERS, driver))
    env = dict(os.environ)
    for key in ("EGL_PLATFORM", "MESA_LOADER_DRIVER_OVERRIDE", "PYTHONPATH"):
        env.pop(key, None)
    env.update({
        "PYOPENGL_PLATFORM": "glx",
        "LIBGL_ALWAYS_SOFTWARE": "1",
        "GALLIUM_DRIVER": driver,
        "LP_NUM_THREADS": "1",       # deterministic and kind to the shared cores
        "PYTHONHASHSEED": "0",
        "PYTHONDONTWRITEBYTECODE": "1",
        "PYTHONUNBUFFERED": "1",
    })
    return env
