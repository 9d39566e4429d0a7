"""The softgl command line: `python -m softgl COMMAND ...` (or `softgl COMMAND ...`).

    demo                      render the demo scene to demo.png
    run PROGRAM.py [...]      run a PyOpenGL/GLUT program headless (softgl.launcher)
    trace SCENE.pov [...]     ray trace a POV-Ray scene (softgl.raytrace)
    figures [OUTDIR]          the course's algorithm and colour figures as PNGs
"""
import sys


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(__doc__.strip())
        return 0
    cmd, rest = argv[0], argv[1:]
    if cmd == "demo":
        from softgl import demo
        return demo.main(rest)
    if cmd == "run":
        from softgl import launcher
        return launcher.main(rest)
    if cmd == "trace":
        from softgl.raytrace import cli
        return cli.main(rest)
    if cmd == "figures":
        from softgl import figures
        return figures.main(rest)
    print("softgl: unknown command %r (try: demo, run, trace, figures)" % cmd, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
