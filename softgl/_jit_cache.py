"""Where Numba caches softgl's compiled kernels, and when the cache is stale.

Numba's own cache checks only the source file of the cached function, so a kernel that
inlines functions from other modules (the rasterizer calls the fragment stages, which call
blend.py, ...) would keep running old code after one of those modules changed.  softgl
therefore stamps the cache of each module with a hash of that module and of the softgl
modules it imports (found by reading the import statements; followed further through the
ones that hold kernels): a change to any of them recompiles its kernels, a change elsewhere
does not, and nothing stale is ever loaded.  The cache lives in `__pycache__/numba/` inside the package when that is
writable, else in ~/.cache/softgl (or $SOFTGL_CACHE_DIR).
"""
import ast
import hashlib
import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
_imports = {}
_hashes = {}


def _module_file(name):
    """The file of softgl module `name` (dotted), or None."""
    parts = name.split(".")
    if parts[0] != "softgl":
        return None
    base = PACKAGE_DIR.joinpath(*parts[1:]) if len(parts) > 1 else PACKAGE_DIR
    if base.with_suffix(".py").is_file():
        return base.with_suffix(".py")
    if (base / "__init__.py").is_file():
        return base / "__init__.py"
    return None


def _direct_imports(path):
    """softgl files a module imports: `from a.b import c` means a/b/c.py when that is a
    module, else a/b/__init__.py (package __init__ files that merely re-export are not
    followed into)."""
    deps = _imports.get(path)
    if deps is not None:
        return deps
    deps = set()
    try:
        tree = ast.parse(path.read_text(encoding="utf-8"))
    except (OSError, SyntaxError, ValueError):
        tree = None
    rel = path.relative_to(PACKAGE_DIR)
    pkg = ["softgl"] + list(rel.parts[:-1])
    for node in ast.walk(tree) if tree is not None else ():
        if isinstance(node, ast.Import):
            for alias in node.names:
                f = _module_file(alias.name)
                if f is not None:
                    deps.add(f)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg[:len(pkg) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            for alias in node.names:
                f = _module_file(mod + "." + alias.name)
                if f is None:
                    f = _module_file(mod)
                if f is not None:
                    deps.add(f)
    deps.discard(path)
    _imports[path] = deps
    return deps


def _has_kernels(path):
    try:
        return "njit" in path.read_text(encoding="utf-8")
    except OSError:
        return False


def source_hash(py_file):
    """A short hash of a module and of the softgl modules its kernels can depend on: the
    modules it imports, and theirs in turn as long as they hold kernels themselves (a
    module without kernels can only lend constants, not code, to a compiled function)."""
    path = Path(py_file).resolve()
    h = _hashes.get(path)
    if h is None:
        seen, todo = set(), [path]
        while todo:
            p = todo.pop()
            if p in seen:
                continue
            seen.add(p)
            if p == path or _has_kernels(p):
                todo.extend(_direct_imports(p))
        digest = hashlib.sha1()
        for f in sorted(seen):
            digest.update(str(f.relative_to(PACKAGE_DIR)).encode())
            digest.update(f.read_bytes())
        h = _hashes[path] = digest.hexdigest()[:16]
    return h


def _in_package(py_file):
    try:
        Path(py_file).resolve().relative_to(PACKAGE_DIR)
        return True
    except (ValueError, OSError):
        return False


def _base_dir():
    env = os.environ.get("SOFTGL_CACHE_DIR")
    if env:
        return Path(env)
    in_tree = PACKAGE_DIR / "__pycache__"
    try:
        in_tree.mkdir(exist_ok=True)
        if os.access(in_tree, os.W_OK):
            return in_tree
    except OSError:
        pass
    return Path.home() / ".cache" / "softgl"


def install():
    """Register the locator with Numba (idempotent); without Numba's internals, keep its
    default cache."""
    try:
        from numba.core import caching
        _CacheLocator = caching._CacheLocator
        _CacheImpl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl")
    except (ImportError, AttributeError):
        return

    class SoftglCacheLocator(_CacheLocator):
        def __init__(self, py_func, py_file):
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            self._stamp = source_hash(py_file)
            rel = Path(py_file).resolve().relative_to(PACKAGE_DIR)
            self._cache_path = str(_base_dir() / "numba" / rel.parent)

        def ensure_cache_path(self):
            os.makedirs(self._cache_path, exist_ok=True)
            super().ensure_cache_path()

        def get_cache_path(self):
            return self._cache_path

        def get_source_stamp(self):
            return self._stamp

        def get_disambiguator(self):
            return str(self._lineno)

        @classmethod
        def from_function(cls, py_func, py_file):
            if not _in_package(py_file):
                return None
            return cls(py_func, py_file)

    if not any(c.__name__ == "SoftglCacheLocator" for c in _CacheImpl._locator_classes):
        _CacheImpl._locator_classes.insert(0, SoftglCacheLocator)
