"""Display lists (§5.4): GL commands recorded for later execution.

As in TinyGL, a list is a sequence of operations, and executing it goes through the same
entry points as immediate mode: a recorded GL call is the facade function and its
arguments (its errors are raised when the list executes, as the spec says); a primitive
from glBegin/glEnd or from vertex arrays is stored as the data it had at compile time;
current-value calls (glColor, glNormal, ...) are stored as such.
"""
from softgl.engine import context as _cx
from softgl.engine import immediate
from softgl.engine.state import MAX_LIST_NESTING

replaying = 0           # > 0 while a list executes: its calls must not be recorded again


class DisplayListRecorder:
    def __init__(self, name, execute):
        self.name = name
        self.execute = execute          # GL_COMPILE_AND_EXECUTE
        self.ops = []

    def record_call(self, func, args):
        self.ops.append(("call", func, args))

    def record_current(self, attribute, values):
        self.ops.append(("current", attribute, values))
        if self.execute:
            set_current(_cx.get().state, attribute, values)

    def record_primitive(self, mode, primitive):
        self.ops.append(("primitive", mode, primitive))

    def record_batch(self, mode, batch, indices):
        self.ops.append(("batch", mode, batch, indices))


def set_current(state, attribute, values):
    if attribute == "color":
        state.current_color = [float(v) for v in values]
    elif attribute == "normal":
        state.current_normal = [float(v) for v in values]
    elif attribute == "texcoord":
        state.current_texcoord[values[0]] = [float(v) for v in values[1:]]
    elif attribute == "secondary_color":
        state.current_secondary_color = [float(v) for v in values] + [0.0]
    elif attribute == "fog_coord":
        state.current_fog_coord = float(values[0])
    elif attribute == "edge_flag":
        state.current_edge_flag = bool(values[0])


def recording():
    """The recorder if GL calls are to be recorded now (compiling, not replaying)."""
    rec = immediate.compiling
    if rec is not None and replaying == 0:
        return rec
    return None


def execute(ctx, name, depth=0):
    """Execute list `name` (nothing if it does not exist), nesting at most 64 deep."""
    global replaying
    ops = ctx.lists.get(name)
    if ops is None or depth >= MAX_LIST_NESTING:
        return
    from softgl.engine import pipeline
    replaying += 1
    saved_compiling = immediate.compiling
    immediate.compiling = None
    try:
        for op in ops:
            kind = op[0]
            if kind == "call":
                func, args = op[1], op[2]
                if getattr(func, "_calls_list", False):
                    func(*args, _depth=depth + 1)
                else:
                    func(*args)
            elif kind == "current":
                set_current(ctx.state, op[1], op[2])
            elif kind == "primitive":
                prim = op[2]
                pipeline.draw(ctx, op[1], prim.batch(ctx.state))
                prim.update_current(ctx.state)
            elif kind == "batch":
                pipeline.draw(ctx, op[1], op[2], op[3])
    finally:
        immediate.compiling = saved_compiling
        replaying -= 1
