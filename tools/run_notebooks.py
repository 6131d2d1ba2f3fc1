"""Regenerate every figure and table: execute the notebooks at full resolution (the README's main command).

    python tools/run_notebooks.py              # every notebooks/NN_*.ipynb, in order, at full resolution
    python tools/run_notebooks.py 05 06        # only the notebooks whose names start with these numbers
    python tools/run_notebooks.py --quick 02   # the CI resolution (QUICK=1; so does QUICK=1 in the environment)

A full run writes the figures to ``figures/`` and the executed copies (with their outputs) to ``build/notebooks/``.
A quick run never touches the tracked full-resolution figures: its figures go to ``build/figures-quick/`` (as
``make notebooks`` does), its copies to ``build/notebooks-quick/``. ``ROTORLIB_FIGURES`` names another figure folder
(never ``figures/`` for a quick run). The notebooks in ``notebooks/`` stay clean. Long sweeps are cached in
``.cache/`` keyed by their inputs, so a second run reuses them and recomputes only what changed. At the end of a full
run of every notebook, every figure listed in ``figures/README.md`` must have been written by this run, and every PNG
in the figure folder must be listed (no stale files), or the command fails.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import re
import sys
import time
from collections.abc import Mapping
from pathlib import Path
from queue import Empty

import nbformat
from nbclient import NotebookClient

REPO = Path(__file__).resolve().parent.parent
NOTEBOOKS = REPO / "notebooks"
FIGURES = REPO / "figures"  # tracked, full resolution only
QUICK_FIGURES = REPO / "build" / "figures-quick"
BUILD = REPO / "build" / "notebooks"
QUICK_BUILD = REPO / "build" / "notebooks-quick"


class UsageError(Exception):
    """A setting this command refuses (one line: what, the value, what is allowed)."""


def is_quick(flag: bool, environ: Mapping[str, str]) -> bool:
    """Quick mode if ``--quick`` is given or ``QUICK=1`` is in the environment (the notebooks' own switch)."""
    value = environ.get("QUICK", "")
    if value not in ("", "0", "1"):
        raise UsageError(f"QUICK={value!r} in the environment: allowed are 1 (quick), 0 or unset (full resolution)")
    return flag or value == "1"


def destinations(quick: bool, environ: Mapping[str, str]) -> tuple[Path, Path]:
    """Absolute (figure folder, executed-copy folder) of a run.

    The figure folder is ``ROTORLIB_FIGURES`` if set (relative to the current folder), else ``figures/`` for a full
    run and ``build/figures-quick/`` for a quick one; a quick run is refused a folder in ``figures/``. Absolute,
    because the kernels run in ``notebooks/``.
    """
    figures = Path(environ.get("ROTORLIB_FIGURES") or (QUICK_FIGURES if quick else FIGURES)).resolve()
    if quick and figures.is_relative_to(FIGURES.resolve()):
        raise UsageError(f"ROTORLIB_FIGURES={environ['ROTORLIB_FIGURES']!r} is in {FIGURES}, which holds the "
                         "full-resolution figures: a quick run writes elsewhere (unset it: build/figures-quick)")
    return figures, (QUICK_BUILD if quick else BUILD)


def listed_figures(readme: Path) -> list[str]:
    """PNG names in the figure table of figures/README.md (first column, in backticks)."""
    if not readme.exists():
        return []
    return re.findall(r"`([\w.-]+\.png)`", readme.read_text())


def poll_in_slices(channel, slice_s: float = 1.0) -> None:
    """Make ``channel.get_msg(timeout)`` wait in polls of at most ``slice_s`` seconds, to the same deadline.

    A widget cell can leave nbclient waiting on a reply that has arrived: a send on the same socket consumes the
    wake-up of the one long poll, and the client sleeps until the cell's timeout (jupyter/nbclient#312; notebook 08
    hung so once in ``make figures``). Each new poll looks at the socket's queue first, so the reply is read within
    ``slice_s``.
    """
    get = channel.get_msg

    async def get_msg(timeout: float | None = None, **kwargs):
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = slice_s if deadline is None else max(0.0, deadline - time.monotonic())
            try:
                return await get(timeout=min(slice_s, left), **kwargs)
            except Empty:
                if deadline is not None and time.monotonic() >= deadline:
                    raise
            await asyncio.sleep(0)  # let the other channel's poller run between slices

    channel.get_msg = get_msg


def _sliced_polls(client: NotebookClient):
    """nbclient's notebook-start hook (its kernel client exists then): both channels it waits on poll in slices."""
    def hook(notebook) -> None:
        poll_in_slices(client.kc.shell_channel)
        poll_in_slices(client.kc.iopub_channel)
    return hook


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("only", nargs="*", help="notebook number prefixes to run (default: all)")
    ap.add_argument("--quick", action="store_true",
                    help="run at the CI resolution (QUICK=1, also set by QUICK=1 in the environment)")
    args = ap.parse_args(argv)
    try:
        quick = is_quick(args.quick, os.environ)
        figures, build = destinations(quick, os.environ)
    except UsageError as exc:
        print(f"run_notebooks: {exc}", file=sys.stderr)
        return 2

    os.environ["QUICK"] = "1" if quick else "0"  # the kernels inherit these
    os.environ.setdefault("MPLBACKEND", "Agg")
    os.environ["ROTORLIB_FIGURES"] = str(figures)
    figures.mkdir(parents=True, exist_ok=True)
    build.mkdir(parents=True, exist_ok=True)

    books = sorted(p for p in NOTEBOOKS.glob("[0-9][0-9]_*.ipynb"))
    if args.only:
        books = [p for p in books if any(p.name.startswith(o) for o in args.only)]
        if not books:
            print(f"no notebook starts with {args.only}", file=sys.stderr)
            return 2
    start = time.time()
    total = time.perf_counter()
    for p in books:
        t0 = time.perf_counter()
        nb = nbformat.read(p, as_version=4)
        client = NotebookClient(nb, timeout=3600, kernel_name="python3",
                                resources={"metadata": {"path": str(NOTEBOOKS)}})
        client.on_notebook_start = _sliced_polls(client)
        try:
            client.execute()
        except Exception as exc:  # report which notebook and keep the executed copy for inspection
            nbformat.write(nb, build / p.name)
            print(f"FAILED {p.name} after {time.perf_counter() - t0:.1f} s: {type(exc).__name__}", file=sys.stderr)
            print(str(exc)[-3000:], file=sys.stderr)
            return 1
        nbformat.write(nb, build / p.name)
        print(f"{p.name:40s} {time.perf_counter() - t0:8.1f} s", flush=True)
    print(f"{'all notebooks':40s} {time.perf_counter() - total:8.1f} s")
    print(f"{'quick' if quick else 'full-resolution'} run: figures in {figures}, executed notebooks in {build}")

    if not args.only and not quick:  # only a full run of every notebook regenerates every listed figure
        listed = listed_figures(FIGURES / "README.md")  # the tracked list, wherever this run's figures went
        missing = [f for f in listed if not (figures / f).exists() or (figures / f).stat().st_mtime < start - 1]
        unlisted = sorted(p.name for p in figures.glob("*.png") if p.name not in listed)
        if missing or unlisted:
            if missing:
                print(f"listed in figures/README.md but not written by this run: {', '.join(missing)}",
                      file=sys.stderr)
            if unlisted:
                print(f"in figures/ but not listed in figures/README.md (stale?): {', '.join(unlisted)}",
                      file=sys.stderr)
            return 1
        print(f"{len(listed)} figures listed in figures/README.md, all regenerated, none unlisted")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
