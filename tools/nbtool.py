"""Keep the notebooks reviewable.

    python tools/nbtool.py from-py notebooks/NN_name.py      # percent-format script -> NN_name.ipynb (new notebook)
    python tools/nbtool.py clean notebooks/NN_name.ipynb ... # run in QUICK mode, keep only checked outputs
    python tools/nbtool.py strip notebooks/NN_name.ipynb ... # strip in place, without running (as git stores it)
    python tools/nbtool.py strip < in.ipynb > out.ipynb      # the same as a filter (git's clean filter, nbstrip)
    python tools/nbtool.py check notebooks/*.ipynb           # fail if a notebook, as git would store it, is not clean

A clean notebook has kernelspec ``python3``, no widget state, execution counts on every code cell, and stored
outputs only in cells marked ``# NBVAL_CHECK_OUTPUT`` (plain text, from a QUICK=1 run: what nbval compares in CI).
Cell ids are kept as they are, so that cleaning a notebook changes only what really changed.

Working in JupyterLab never leaves a notebook source dirty in a commit, by two uses of one function, :func:`strip`:
``make lab`` saves every ``NN_name.ipynb`` through :func:`pre_save_hook` (``tools/jupyter/jupyter_server_config.py``),
and ``make venv`` installs :func:`strip` as git's clean filter ``nbstrip`` for ``notebooks/*.ipynb``, so that a
notebook saved by any other editor is stored stripped by ``git add`` (the working file itself stays as saved).
"""

from __future__ import annotations

import copy
import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import nbformat

KERNELSPEC = {"display_name": "Python 3", "language": "python", "name": "python3"}
CHECK = "# NBVAL_CHECK_OUTPUT"
REPO = Path(__file__).resolve().parent.parent
SOURCE_NAME = re.compile(r"\d\d_[a-z0-9-]+\.ipynb")  # the notebook sources; copies and scratch notebooks differ


def from_py(path: Path) -> Path:
    """Convert a ``# %%`` / ``# %% [markdown]`` script into a notebook next to it."""
    cells = []
    kind, buf = None, []

    def flush() -> None:
        text = "\n".join(buf).strip("\n")
        if kind == "markdown":
            text = "\n".join(re.sub(r"^# ?", "", line) for line in text.splitlines())
            cells.append(nbformat.v4.new_markdown_cell(text))
        elif kind == "code" and text:
            cells.append(nbformat.v4.new_code_cell(text))

    for line in path.read_text().splitlines():
        if line.startswith("# %%"):
            flush()
            kind, buf = ("markdown" if "[markdown]" in line else "code"), []
        else:
            buf.append(line)
    flush()
    for i, cell in enumerate(cells):
        cell.id = f"c{i:03d}"  # stable ids: a clean or a re-run never rewrites them
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata = {"kernelspec": KERNELSPEC, "language_info": {"name": "python"}}
    out = path.with_suffix(".ipynb")
    nbformat.write(nb, out)
    return out


def _text_outputs(outputs: list, count: int) -> list:
    """The outputs nbval compares: streams and the plain text of results (renumbered to the cell's count)."""
    kept = [o for o in outputs
            if o.output_type == "stream" or (o.output_type == "execute_result" and "text/plain" in o.data)]
    for o in kept:
        if o.output_type == "execute_result":
            o.data = {"text/plain": o.data["text/plain"]}
            o.metadata = {}
            o.execution_count = count
    return kept


def strip(nb: nbformat.NotebookNode, checked_from: nbformat.NotebookNode | None = None) -> nbformat.NotebookNode:
    """Reduce a notebook, in place, to what a clean notebook stores, and return it.

    Kept: the sources, cell ids, ``tags``, the text outputs of ``# NBVAL_CHECK_OUTPUT`` cells. The notebook metadata
    becomes the python3 kernelspec (so widget state goes); every other output and cell metadata goes; the code
    cells are numbered 1, 2, ... in order, as the single run of ``clean`` numbers them, so that a notebook run in
    any order in an editor strips to the same file.

    ``checked_from``: a notebook whose checked outputs to keep instead, for each checked cell with the same id and
    source. :func:`pre_save_hook` passes the file on disk: checked outputs are nbval's references from a QUICK=1
    run, and only ``clean`` makes them; a session at full resolution would otherwise replace them.
    """
    reference = {}
    if checked_from is not None:
        reference = {c.get("id"): c for c in checked_from.cells if c.cell_type == "code" and CHECK in c.source}
    nb.metadata = {"kernelspec": dict(KERNELSPEC), "language_info": {"name": "python"}}
    count = 0
    for cell in nb.cells:
        cell.metadata = {k: v for k, v in cell.metadata.items() if k == "tags"}
        if cell.cell_type != "code":
            continue
        count += 1
        cell.execution_count = count
        if CHECK in cell.source:
            ref = reference.get(cell.get("id"))
            outputs = copy.deepcopy(ref.outputs) if ref is not None and ref.source == cell.source else cell.outputs
            cell.outputs = _text_outputs(outputs, count)
        else:
            cell.outputs = []
    return nb


def strip_text(text: str) -> str:
    """:func:`strip` on the text of a notebook file; the text of the stripped file (as ``nbformat.write`` writes)."""
    out = nbformat.writes(strip(nbformat.reads(text, as_version=4)))
    return out if out.endswith("\n") else out + "\n"


def pre_save_hook(model: dict, path: str, contents_manager, **kwargs) -> None:
    """Jupyter server pre-save hook: save a notebook source (``NN_name.ipynb``) stripped.

    Configured by ``tools/jupyter/jupyter_server_config.py`` (``make lab``). The checked outputs already on disk are
    kept (see :func:`strip`); other notebooks (copies, scratch notebooks) are saved as they are.
    """
    if model.get("type") != "notebook" or not SOURCE_NAME.fullmatch(Path(path).name):
        return
    os_path = Path(contents_manager._get_os_path(path))  # the file this save replaces
    try:
        on_disk = nbformat.read(os_path, as_version=4) if os_path.exists() else None
    except (OSError, ValueError):  # unreadable (e.g. a merge conflict in it): keep the checked outputs saved
        on_disk = None
    # through JSON text, as a file is read: sources may come as lists of lines, and strip matches on the joined text
    model["content"] = strip(nbformat.reads(json.dumps(model["content"]), as_version=4), checked_from=on_disk)


def clean(path: Path) -> None:
    """Execute in QUICK mode from the notebook's folder (figures to build/figures-quick), then strip it."""
    from nbclient import NotebookClient  # imported here: the git filter (strip) starts without it

    nb = nbformat.read(path, as_version=4)
    os.environ["QUICK"] = "1"
    # as make notebooks and run_notebooks --quick: a QUICK run never overwrites the full-resolution figures/
    os.environ["ROTORLIB_FIGURES"] = str(REPO / "build" / "figures-quick")
    os.environ.setdefault("MPLBACKEND", "Agg")
    client = NotebookClient(nb, timeout=1800, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    strip(nb)
    nbformat.write(nb, path)


def as_committed(path: Path) -> str:
    """The text ``git add`` would store for ``path``: the file through the clean filter its attributes name.

    The file as it is when it is not in a git work tree, when no filter applies or is configured, or when the
    filter fails (git, too, then stores the file unfiltered).
    """
    text = path.read_text(encoding="utf-8")

    def git(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(["git", *args], cwd=path.parent, capture_output=True, text=True)

    try:
        attr = git("check-attr", "filter", "--", path.name)
    except FileNotFoundError:  # no git installed
        return text
    name = attr.stdout.rsplit(": ", 1)[-1].strip()
    if attr.returncode != 0 or name in ("", "unspecified", "unset", "set"):
        return text
    command = git("config", "--get", f"filter.{name}.clean").stdout.strip()
    if not command:
        return text
    top = Path(git("rev-parse", "--show-toplevel").stdout.strip())
    command = command.replace("%f", shlex.quote(str(path.resolve().relative_to(top.resolve()))))
    run = subprocess.run(command, shell=True, cwd=top, input=text.encode("utf-8"), capture_output=True)
    if run.returncode != 0:
        print(f"{path}: git's clean filter {name!r} failed: {run.stderr.decode(errors='replace').strip()}",
              file=sys.stderr)
        return text
    return run.stdout.decode("utf-8")


def problems(path: Path, text: str | None = None) -> list[str]:
    """What keeps a notebook from being clean (empty if it is): the file, or ``text`` as the content of ``path``."""
    nb = nbformat.read(path, as_version=4) if text is None else nbformat.reads(text, as_version=4)
    out = []
    if nb.metadata.get("kernelspec", {}).get("name") != "python3":
        out.append("kernelspec is not python3")
    if "widgets" in nb.metadata:
        out.append("stored widget state")
    if not SOURCE_NAME.fullmatch(path.name):
        out.append("name is not NN_short-name.ipynb")
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        if cell.execution_count is None:
            out.append(f"cell {i} has no execution count (run tools/nbtool.py clean)")
        if cell.outputs and CHECK not in cell.source:
            out.append(f"cell {i} stores outputs but is not a checked cell")
        for o in cell.outputs:
            if o.output_type not in ("stream", "execute_result"):
                out.append(f"cell {i} stores a {o.output_type} output")
    return out


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in ("from-py", "clean", "strip", "check") or (len(argv) < 2 and argv[0] != "strip"):
        print(__doc__)
        return 2
    if argv == ["strip"]:  # git's clean filter: notebook in, stripped notebook out, UTF-8 whatever the locale
        sys.stdout.buffer.write(strip_text(sys.stdin.buffer.read().decode("utf-8")).encode("utf-8"))
        return 0
    status = 0
    for name in argv[1:]:
        p = Path(name)
        if argv[0] == "from-py":
            print(from_py(p))
        elif argv[0] == "clean":
            clean(p)
            print(f"cleaned {p}")
        elif argv[0] == "strip":
            p.write_text(strip_text(p.read_text(encoding="utf-8")), encoding="utf-8")
            print(f"stripped {p}")
        else:
            bad = problems(p, as_committed(p))
            for b in bad:
                print(f"{p}: {b}")
            status |= bool(bad)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
