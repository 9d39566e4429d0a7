"""POV-Ray-compatible ray tracer: a POV-Ray 3.7 SDL subset parser and a Whitted tracer.

    import softgl.raytrace as rt
    scene = rt.load("scene.pov")
    image = scene.render(640, 480)          # (480, 640, 3) uint8, sRGB like POV-Ray's PNG
    print(scene.last_stats.report())

Independent of the OpenGL pipeline (no softgl.GL / softgl.engine imports).
"""
from .lexer import SceneError
from .parser import INCLUDE_DIR, parse_file, parse_string
from .scene import RenderStats, Scene, srgb_encode

__all__ = ["load", "loads", "Scene", "SceneError", "RenderStats", "srgb_encode", "INCLUDE_DIR"]


def load(path, library_paths=(), clock=0.0) -> Scene:
    """Parse a .pov file into a Scene (raises SceneError as file:line:column: message)."""
    return Scene(parse_file(str(path), library_paths=library_paths, clock=clock))


def loads(text, filename="<string>", scene_dir=".", library_paths=(), clock=0.0) -> Scene:
    """Parse scene text given as a string."""
    return Scene(parse_string(text, filename=filename, scene_dir=scene_dir,
                              library_paths=library_paths, clock=clock))
