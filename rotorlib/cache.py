"""On-disk cache of expensive results: keyed by every input and by the code that computes them, checked on load.

**Keys.** A key is the SHA-256 of the canonical JSON of a dictionary of inputs (:func:`input_key`; floats written
with ``repr``, so two inputs differing in the last bit get different keys). Every cached result's inputs include
:func:`source_key` of the module that computes it: a hash of that module's code and of every rotorlib module it
imports, directly or through others, read from their ``import`` statements (:func:`source_modules`). Editing the
numerics (``capone.py``, ``newmark.py``...) changes the key of every result that depends on them; editing a module
they do not import (the plotting modules) or a docstring or comment (the hash reads the syntax tree, without
docstrings) keeps them.

**Entries** are written to a temporary file in the cache folder and moved into place with :func:`os.replace`, so a
reader sees a whole file or none, even if the writer is killed midway. Each entry holds its own key: sweeps
(:mod:`rotorlib.sweeps`) and run-ups (:mod:`rotorlib.runup`) their inputs, ``.npz`` files whose members carry zip
CRC-32 checksums; :func:`memoize`'d results (any picklable object, ``.pkl``) the key and a SHA-256 of the pickle. On
load the entry's key is compared with the one asked for (:func:`read_entry`): an entry that cannot be read, fails
its checksum or holds another key is recomputed and replaced, with a :class:`~rotorlib.errors.CacheWarning` naming
the file. The atlas (:mod:`rotorlib.atlas`) keeps its chunk files the same way.

**No cache.** A cache folder that cannot be created or written (``ROTORLIB_CACHE`` pointing at a file, a read-only
folder, a full disk) gives one :class:`~rotorlib.errors.CacheWarning` per folder and process; the results are then
computed and returned, not kept. Every cached function takes ``cache=False`` to neither read nor write, and the
environment variable ``ROTORLIB_NO_CACHE=1`` does that for all of them (:mod:`rotorlib.paths`).

Cache files are this machine's own products: never load a cache folder from an untrusted source (pickle).
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import os
import pickle
import tempfile
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from . import paths
from .errors import CacheWarning, InputError

__all__ = ["atomic_save_npz", "atomic_write", "atomic_write_bytes", "cache_path", "enabled", "input_key", "memoize",
           "read_entry", "source_hash", "source_key", "source_modules", "write_entry"]

T = TypeVar("T")

_PACKAGE_DIR = Path(__file__).resolve().parent
_PACKAGE = __name__.rpartition(".")[0]  # "rotorlib"
# Every module's source as it was when this module was imported (with the package, so as its modules were): the
# keys describe the code this process runs, even if a file is edited later in the session (the key follows the
# edit once the process restarts and imports it)
def _module_name(f: Path) -> str:
    """``sweeps.py`` -> ``"sweeps"``, ``bearings/short.py`` -> ``"bearings.short"``, ``bearings/__init__.py`` ->
    ``"bearings"`` (the package's own ``__init__.py`` stays ``"__init__"``)."""
    parts = list(f.relative_to(_PACKAGE_DIR).with_suffix("").parts)
    if parts[-1] == "__init__" and len(parts) > 1:
        parts.pop()
    return ".".join(parts)


_SOURCES: dict[str, bytes] = {_module_name(f): f.read_bytes() for f in sorted(_PACKAGE_DIR.rglob("*.py"))}
# header of a memoized entry: magic, then the key and the SHA-256 of the pickle that follows, one line each
_MEMO_MAGIC = b"rotorlib-memo-1\n"
# cache folders found unusable in this process: each is warned about once
_UNUSABLE: set[str] = set()


def _canonical(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {str(k): _canonical(v) for k, v in sorted(obj.items())}
    if isinstance(obj, list | tuple):
        return [_canonical(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return [_canonical(v) for v in obj.tolist()]
    if isinstance(obj, np.generic):
        return _canonical(obj.item())
    if isinstance(obj, float):
        return repr(obj)
    return obj


def input_key(inputs: dict[str, Any]) -> str:
    """Hex SHA-256 of the inputs' canonical JSON.

    Examples
    --------
    >>> input_key({"a": 1.0, "b": [1, 2]}) == input_key({"b": [1, 2], "a": 1.0})
    True
    >>> input_key({"a": 1.0}) == input_key({"a": 1.0000000000000002})
    False
    """
    text = json.dumps(_canonical(inputs), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


# ---------------------------------------------------------------------------------------------------------------
# The code a result depends on
# ---------------------------------------------------------------------------------------------------------------
def _all_modules() -> list[str]:
    return sorted(_SOURCES)


def _short(name: str) -> str:
    """``"rotorlib.sweeps"`` or ``"sweeps"`` -> ``"sweeps"`` (refusing a name that is not a rotorlib module)."""
    short = name.removeprefix(_PACKAGE + ".")
    if short == _PACKAGE:
        short = "__init__"
    if short not in _SOURCES:
        raise InputError(f"source_modules: {name!r} is not a module of {_PACKAGE}: allowed: one of "
                         f"{', '.join(_all_modules())}")
    return short


@functools.cache
def _analysed(name: str) -> tuple[frozenset[str], str]:
    """Module ``name``'s rotorlib imports (anywhere in its code, inside functions too), and its code for the hash.

    The code is the syntax tree without docstrings: comments, layout and docstrings are not code, so editing them
    keeps the cached results. Parsed once per process, from the source read at import (``_SOURCES``).
    """
    tree = ast.parse(_SOURCES[name], filename=f"{name}.py")
    found: set[str] = set()
    # the package a relative import starts from: a subpackage's own name for its __init__, else the module's parent
    is_package = name != "__init__" and any(m.startswith(name + ".") for m in _SOURCES)
    here = name.split(".") if is_package else name.split(".")[:-1]

    def module_of(dotted: str) -> str:
        """The longest prefix of ``dotted`` that is a rotorlib module (``"__init__"`` for the package itself)."""
        parts = dotted.split(".") if dotted else []
        while parts:
            if ".".join(parts) in _SOURCES:
                return ".".join(parts)
            parts.pop()
        return "__init__"

    def add(target: str, names: list[str]) -> None:
        # from .x import a, b / from rotorlib.x import a / from . import x (a module, or a name of the __init__)
        for n in names:
            sub = f"{target}.{n}" if target else n
            found.add(sub if sub in _SOURCES else module_of(target))

    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            names = [a.name for a in node.names]
            if node.level >= 1:
                base = here[:len(here) - (node.level - 1)] if node.level > 1 else here
                add(".".join([*base, *([node.module] if node.module else [])]), names)
            elif node.level == 0 and node.module and node.module.split(".")[0] == _PACKAGE:
                add(node.module.partition(".")[2], names)
        elif isinstance(node, ast.Import):
            for a in node.names:
                head, _, rest = a.name.partition(".")
                if head == _PACKAGE:
                    found.add(module_of(rest))
        elif isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                node.body = body[1:] or [ast.Pass()]
    return frozenset(found - {name}), ast.dump(tree)


def _imports(name: str) -> frozenset[str]:
    return _analysed(name)[0]


def _module_code(name: str) -> str:
    """Module ``name``'s code as :func:`source_key` hashes it (tests replace it to simulate an edit)."""
    return _analysed(name)[1]


def source_modules(*roots: str) -> tuple[str, ...]:
    """The rotorlib modules whose code a result of the ``roots`` modules depends on: those, and what they import.

    Read from the ``import`` statements (all of them, including those inside functions), followed through the
    modules imported; sorted. With no root, every module of the package.

    Examples
    --------
    >>> mods = source_modules("rotorlib.newmark")
    >>> {"newmark", "bearings.short", "fem", "lmm"} <= set(mods), "plots" in mods, list(mods) == sorted(mods)
    (True, False, True)
    """
    if not roots:
        return tuple(_all_modules())
    todo = [_short(r) for r in roots]
    seen: set[str] = set()
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo.extend(_imports(m))
    return tuple(sorted(seen))


def source_key(*roots: str) -> str:
    """SHA-256 of the code of :func:`source_modules` of ``roots`` (module names and code, docstrings left out).

    Part of every cached result's key, so that a change to the numerics it depends on recomputes it.

    Examples
    --------
    >>> source_key("rotorlib.sweeps") == source_key("sweeps") != source_key("rotorlib.stability")
    True
    """
    h = hashlib.sha256()
    for m in source_modules(*roots):
        h.update(m.encode() + b"\0" + _module_code(m).encode() + b"\0")
    return h.hexdigest()


@functools.cache
def source_hash() -> str:
    """SHA-256 of every rotorlib source file, byte for byte (names, contents): "the same rotorlib" (atlas workers)."""
    h = hashlib.sha256()
    for name, source in sorted(_SOURCES.items()):
        h.update(f"{name}.py".encode() + b"\0" + source + b"\0")
    return h.hexdigest()


# ---------------------------------------------------------------------------------------------------------------
# Reading and writing entries
# ---------------------------------------------------------------------------------------------------------------
def enabled(cache: bool) -> bool:
    """Whether a cached function called with ``cache`` uses the cache (not when ``ROTORLIB_NO_CACHE`` is set).

    Examples
    --------
    >>> enabled(False), enabled(True) == (not paths.NO_CACHE)
    (False, True)
    """
    return bool(cache) and not paths.NO_CACHE


def _unusable(folder: Path, exc: OSError) -> None:
    """Warn, once per folder and process, that ``folder`` cannot be used as a cache."""
    name = str(Path(folder).absolute())
    if name in _UNUSABLE:
        return
    _UNUSABLE.add(name)
    why = " ".join(str(exc).split())
    warnings.warn(f"rotorlib cache folder {name} cannot be used ({type(exc).__name__}: {why}): results are computed "
                  "and not kept; set ROTORLIB_CACHE to a writable folder, or ROTORLIB_NO_CACHE=1 to turn the cache "
                  "off", CacheWarning, stacklevel=4)


def cache_path(kind: str, key: str, suffix: str = ".npz") -> Path | None:
    """Where the entry of this kind and key lives (the folder is created); None if the cache folder cannot be made.

    The second case (``ROTORLIB_CACHE`` pointing at a file, or below one; no permission) warns once.
    """
    folder = paths.CACHE / kind
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        _unusable(paths.CACHE, exc)
        return None
    return folder / f"{key}{suffix}"


def read_entry(path: Path | None, load: Callable[[Path], T], key_of: Callable[[T], str]) -> T | None:
    """The entry at ``path`` if it can be read and holds the key its name says; else None (recompute it).

    ``load`` reads the file, ``key_of`` gives the key of what was read (the key the entry was stored under). A file
    that cannot be read (truncated, empty, damaged: any exception of ``load`` or ``key_of``) or that holds another
    key is not trusted: a :class:`~rotorlib.errors.CacheWarning` names it, and the caller's fresh result replaces
    it. None too when there is no such file, or no path (the cache is off or unusable).

    Examples
    --------
    >>> import tempfile, warnings
    >>> p = Path(tempfile.mkdtemp()) / "0123abcd.pkl"
    >>> _ = p.write_bytes(b"")
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     print(read_entry(p, lambda f: pickle.loads(f.read_bytes()), lambda e: "0123abcd"))
    None
    >>> "0123abcd.pkl is unreadable (EOFError" in str(w[0].message)
    True
    """
    if path is None or not path.is_file():
        return None
    try:
        entry = load(path)
        found = key_of(entry)
    except Exception as exc:  # whatever a damaged file makes the reader raise: the entry is not usable
        lines = str(exc).strip().splitlines()
        why = f"is unreadable ({type(exc).__name__}{': ' + lines[0] if lines else ''})"
    else:
        if found == path.stem:
            return entry
        why = f"holds the entry of key {str(found)[:16]}..., not of {path.stem[:16]}..."
    warnings.warn(f"rotorlib cache: {path} {why}: recomputing it (the new result replaces the file)", CacheWarning,
                  stacklevel=3)
    return None


def write_entry(path: Path | None, write: Callable[[Path], None], folder: Path | None = None) -> bool:
    """``write(path)``; False if there is no path, or (after one warning per folder) if the write fails.

    ``folder`` is the cache folder named in the warning (default ``rotorlib.paths.CACHE``). A computed result is
    never lost to a cache that cannot be written: the caller returns it all the same.
    """
    if path is None:
        return False
    try:
        write(path)
    except OSError as exc:
        _unusable(paths.CACHE if folder is None else folder, exc)
        return False
    return True


def atomic_write(path: str | Path, write: Callable[[str], None]) -> Path:
    """Write a file so that ``path`` is either absent (or its old content) or complete (folder created).

    ``write(tmp)`` writes the content to ``tmp``, a temporary file beside ``path``, which then replaces ``path``
    (:func:`os.replace`); if anything fails, the temporary file is removed and ``path`` left as it was.

    Examples
    --------
    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = atomic_write(Path(d) / "a.txt", lambda tmp: Path(tmp).write_text("done"))
    ...     p.read_text(), sorted(x.name for x in Path(d).iterdir())
    ('done', ['a.txt'])
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.stem + ".", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def atomic_save_npz(path: Path, **arrays: Any) -> None:
    """Write an ``.npz`` so that ``path`` is either absent (or its old content) or complete."""
    def write(tmp: str) -> None:
        with open(tmp, "wb") as fh:  # a file, not a name: np.savez would append ".npz" to the name
            np.savez(fh, **arrays)

    atomic_write(path, write)


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` so that ``path`` is either absent (or its old content) or complete (folder created)."""
    atomic_write(path, lambda tmp: Path(tmp).write_bytes(data))


def _memo_bytes(key: str, result: Any) -> bytes:
    payload = pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL)
    return _MEMO_MAGIC + key.encode() + b"\n" + hashlib.sha256(payload).hexdigest().encode() + b"\n" + payload


def _memo_read(path: Path) -> tuple[str, Any]:
    """(key, result) of a memoized entry; ValueError if it is not one or fails its checksum."""
    data = path.read_bytes()
    if not data.startswith(_MEMO_MAGIC):
        raise ValueError("not a rotorlib memoize entry (no header)")
    key, digest, payload = data[len(_MEMO_MAGIC):].split(b"\n", 2)
    if hashlib.sha256(payload).hexdigest().encode() != digest:
        raise ValueError("SHA-256 of the content does not match its header")
    return key.decode(), pickle.loads(payload)


def memoize(kind: str, inputs: dict[str, Any], compute: Callable[[], T], *, depends: str | None = None,
            cache: bool = True) -> T:
    """Return ``compute()``, reusing the stored result when ``kind``, ``inputs`` and the code are unchanged.

    ``inputs`` must name everything the result depends on besides rotorlib's code (rotor fingerprints, speeds,
    settings). The code is :func:`source_key` of ``depends``, the module that computes the result (callers in
    rotorlib pass their ``__name__``), or of all of rotorlib if it is not given (a notebook's own study). The result
    is pickled to ``CACHE/<kind>/<key>.pkl`` atomically, with its key and a checksum; a damaged entry is recomputed
    (:func:`read_entry`). With ``cache=False`` (or ``ROTORLIB_NO_CACHE``) it only computes.

    Examples
    --------
    >>> import tempfile
    >>> from rotorlib import paths
    >>> old, paths.CACHE = paths.CACHE, Path(tempfile.mkdtemp())
    >>> calls = []
    >>> def work():
    ...     calls.append(1)
    ...     return {"x": 2.0}
    >>> memoize("demo", {"a": 1}, work), memoize("demo", {"a": 1}, work), len(calls)
    ({'x': 2.0}, {'x': 2.0}, 1)
    >>> _ = memoize("demo", {"a": 2}, work); len(calls)
    2
    >>> paths.CACHE = old
    """
    if not enabled(cache):
        return compute()
    found = memo_lookup(kind, inputs, depends)
    if found is not None:
        return found[0]
    result = compute()
    memo_store(kind, inputs, result, depends)
    return result


def _memo_key(kind: str, inputs: dict[str, Any], depends: str | None) -> tuple[str, Path | None]:
    code = source_key() if depends is None else source_key(depends)
    key = input_key({"kind": kind, "inputs": inputs, "code": code})
    return key, cache_path(kind, key, ".pkl")


def memo_lookup(kind: str, inputs: dict[str, Any], depends: str | None = None) -> tuple[Any] | None:
    """The stored result of :func:`memoize`'s entry for these arguments as a 1-tuple, or None if there is none
    (or the cache is off): for a caller that computes the missing results elsewhere (Dask workers) and stores
    them itself with :func:`memo_store`."""
    if not enabled(True):
        return None
    _, path = _memo_key(kind, inputs, depends)
    found = read_entry(path, _memo_read, lambda entry: entry[0])
    return None if found is None else (found[1],)


def memo_store(kind: str, inputs: dict[str, Any], result: Any, depends: str | None = None) -> None:
    """Store ``result`` as :func:`memoize` would (atomically, with its key and checksum)."""
    if not enabled(True):
        return
    key, path = _memo_key(kind, inputs, depends)
    write_entry(path, lambda p: atomic_write_bytes(p, _memo_bytes(key, result)))
