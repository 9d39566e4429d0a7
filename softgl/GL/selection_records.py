"""The hit records PyOpenGL's glRenderMode returns when selection mode ends."""


class GLSelectRecord:
    """One hit: near and far window depth in [0, 1] and the name stack at the time."""

    def __init__(self, near, far, names):
        self.near = near
        self.far = far
        self.names = names

    def __iter__(self):
        return iter((self.near, self.far, self.names))

    def __getitem__(self, i):
        return (self.near, self.far, self.names)[i]

    def __repr__(self):
        return "GLSelectRecord(%r, %r, %r)" % (self.near, self.far, self.names)


class SelectionRecords(list):
    """The hits of a selection pass; len() is the hit count glRenderMode returns in C."""

    def __init__(self, hits):
        scale = float(0xFFFFFFFF)
        super().__init__(GLSelectRecord(h[1] / scale, h[2] / scale, list(h[3:])) for h in hits)
