"""The notebook tooling in daily use (issue #13, findings 7 and 8): JupyterLab's autosave never makes a notebook
source dirty in a commit (the save hook and the git filter, one strip function), ``make lab`` runs as root, and a
quick ``tools/run_notebooks.py`` never writes into the tracked ``figures/``."""

from __future__ import annotations

import asyncio
import base64
import copy
import importlib.util
import json
import os
import shutil
import subprocess
import sys

import nbformat
import pytest
from traitlets.config.loader import PyFileConfigLoader

from rotorlib import paths


def _load(name):
    spec = importlib.util.spec_from_file_location(name, paths.REPO / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


nbtool = _load("nbtool")
run_notebooks = _load("run_notebooks")

EXPLORER = paths.NOTEBOOKS / "08_explorer.ipynb"
PNG = base64.b64encode(b"\x89PNG\r\n\x1a\n" + bytes(64)).decode()


def _autosaved(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """What JupyterLab's autosave writes after a session: every code cell run (out of order, one never), with its
    stream, image, widget and result outputs, timing and view metadata, and the notebook's widget state."""
    nb = copy.deepcopy(nb)
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {
        "state": {"a1": {"model_name": "FloatSliderModel", "state": {"value": 5000.0}}}, "version_major": 2}}
    nb.metadata["language_info"] = {"name": "python", "version": "3.11.9", "mimetype": "text/x-python"}
    code = [c for c in nb.cells if c.cell_type == "code"]
    for k, cell in enumerate(code):
        cell.execution_count = None if k == 1 else 3 * k + 7
        cell.metadata["scrolled"] = True
        cell.metadata["execution"] = {"iopub.status.idle": "2026-12-19T20:00:00.000Z"}
        cell.outputs = [
            nbformat.v4.new_output("stream", name="stdout", text=f"session output of cell {k}\n"),
            nbformat.v4.new_output("display_data", data={"image/png": PNG, "text/plain": "<Figure>"}),
            nbformat.v4.new_output("display_data", data={
                "application/vnd.jupyter.widget-view+json": {"model_id": "a1", "version_major": 2,
                                                             "version_minor": 0},
                "text/plain": "Explorer(...)"}),
            nbformat.v4.new_output("execute_result", data={"text/plain": f"{k}", "text/html": f"<b>{k}</b>"},
                                   execution_count=cell.execution_count),
        ]
    return nb


def _checked(nb: nbformat.NotebookNode) -> dict[str, list]:
    return {c.id: c.outputs for c in nb.cells if c.cell_type == "code" and nbtool.CHECK in c.source}


@pytest.fixture
def explorer():
    return nbformat.read(EXPLORER, as_version=4)


@pytest.mark.parametrize("nb", sorted(paths.NOTEBOOKS.glob("[0-9][0-9]_*.ipynb")), ids=lambda p: p.name)
def test_strip_leaves_a_clean_notebook_byte_for_byte(nb):
    # the git filter runs on every status and add: were a clean notebook not a fixed point, git would show it changed
    text = nb.read_text(encoding="utf-8")
    assert nbtool.strip_text(text) == text


def test_the_git_filter_stores_an_autosaved_explorer_clean(explorer, tmp_path):
    dirty = _autosaved(explorer)
    path = tmp_path / EXPLORER.name
    assert len(nbtool.problems(path, nbformat.writes(dirty))) > 20  # the finding: the suite failed on this file
    # the command `make venv` gives git (filter.nbstrip.clean, with this interpreter), run from the repository as git
    # runs it, in a C locale
    run = subprocess.run([sys.executable, "tools/nbtool.py", "strip"], cwd=paths.REPO, check=True,
                         input=nbformat.writes(dirty).encode(), capture_output=True, env=dict(os.environ, LANG="C"))
    stored = run.stdout.decode("utf-8")
    assert nbtool.problems(path, stored) == []
    nb = nbformat.reads(stored, as_version=4)
    # what a clean notebook keeps: cell ids and sources, the checked cells' text outputs (here the session's)
    assert [(c.id, c.source) for c in nb.cells] == [(c.id, c.source) for c in explorer.cells]
    checked = _checked(nb)
    assert len(checked) == 2
    for cell_id, outputs in checked.items():
        session = _checked(dirty)[cell_id]
        assert [o.output_type for o in outputs] == ["stream", "execute_result"]
        assert outputs[0].text == session[0].text and outputs[1].data == {"text/plain": session[3].data["text/plain"]}
    counts = [c.execution_count for c in nb.cells if c.cell_type == "code"]
    assert counts == list(range(1, len(counts) + 1))
    assert "widgets" not in nb.metadata and nb.metadata.kernelspec.name == "python3"
    assert all(c.metadata == {} for c in nb.cells)


# jupyter_server validates a configured hook twice and warns the second time that it overrides itself
@pytest.mark.filterwarnings("ignore:Overriding existing pre_save_hook")
@pytest.mark.parametrize("joined", [True, False], ids=["sources as strings (JupyterLab)", "sources as lines"])
def test_the_lab_save_hook_saves_an_autosaved_explorer_as_it_was_committed(explorer, tmp_path, joined):
    from jupyter_server.services.contents.filemanager import FileContentsManager

    config = PyFileConfigLoader("jupyter_server_config.py", path=str(paths.REPO / "tools" / "jupyter")).load_config()
    (tmp_path / "notebooks").mkdir()
    shutil.copy(EXPLORER, tmp_path / "notebooks")
    cm = FileContentsManager(root_dir=str(tmp_path), config=config)
    assert cm.pre_save_hook.__name__ == "pre_save_hook"
    dirty = _autosaved(explorer)
    # a session at full resolution prints other checked text than the QUICK=1 references nbval compares
    for outputs in _checked(dirty).values():
        outputs[0].text = "full-resolution text\n"
    content = json.loads(nbformat.writes(dirty))
    for cell in content["cells"] if joined else []:
        cell["source"] = "".join(cell["source"])
    cm.save({"type": "notebook", "format": "json", "content": content}, "notebooks/08_explorer.ipynb")
    saved = (tmp_path / "notebooks" / EXPLORER.name).read_text(encoding="utf-8")
    assert nbtool.problems(EXPLORER, saved) == []
    assert saved == EXPLORER.read_text(encoding="utf-8")  # the checked outputs on disk survive, nothing else changes

    # a scratch notebook is the user's: saved with its outputs
    cm.save({"type": "notebook", "format": "json", "content": json.loads(nbformat.writes(dirty))},
            "notebooks/Untitled.ipynb")
    assert "widgets" in nbformat.read(tmp_path / "notebooks" / "Untitled.ipynb", as_version=4).metadata


def test_the_hook_keeps_a_checked_cell_s_session_output_once_its_source_changed(explorer):
    dirty = _autosaved(explorer)
    cell = next(c for c in dirty.cells if nbtool.CHECK in c.source)
    cell.source += "\nprint('new line')"
    stripped = nbtool.strip(copy.deepcopy(dirty), checked_from=explorer)
    assert _checked(stripped)[cell.id][0].text == _checked(dirty)[cell.id][0].text  # not the stale reference


def _git(cwd, *args):
    return subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True, text=True).stdout


def test_what_git_add_stores_is_what_the_cleanliness_check_checks(explorer, tmp_path):
    # a repository with this one's .gitattributes; the filter as `make venv` sets it, with this interpreter
    _git(tmp_path, "init", "-q")
    shutil.copy(paths.REPO / ".gitattributes", tmp_path)
    (tmp_path / "notebooks").mkdir()
    path = tmp_path / "notebooks" / EXPLORER.name
    nbformat.write(_autosaved(explorer), path)
    assert nbtool.problems(path, nbtool.as_committed(path)) != []  # no filter configured: stored as it is

    _git(tmp_path, "config", "filter.nbstrip.clean", f"'{sys.executable}' '{paths.REPO}/tools/nbtool.py' strip")
    committed = nbtool.as_committed(path)
    assert nbtool.problems(path, committed) == []
    assert nbtool.problems(path) != []  # the working file stays as the editor saved it
    _git(tmp_path, "add", "notebooks")
    assert _git(tmp_path, "show", f":notebooks/{EXPLORER.name}") == committed
    assert nbtool.main(["check", str(path)]) == 0


def test_make_venv_installs_the_filter_gitattributes_names():
    attributes = (paths.REPO / ".gitattributes").read_text()
    assert "notebooks/*.ipynb filter=nbstrip" in attributes
    recipe = subprocess.run(["make", "--no-print-directory", "-n", "venv"], cwd=paths.REPO, check=True,
                            capture_output=True, text=True).stdout
    assert "git config filter.nbstrip.clean '.venv/bin/python tools/nbtool.py strip'" in recipe


def _lab_command(user_id: str) -> str:
    # --no-print-directory: under make (make test) a nested make prints directory lines around the recipe
    out = subprocess.run(["make", "--no-print-directory", "-n", "lab", f"USER_ID={user_id}"], cwd=paths.REPO,
                         check=True, capture_output=True, text=True).stdout
    return out[out.index("JUPYTER_CONFIG_PATH="):]


def test_make_lab_runs_as_root_with_the_save_hook():
    root = _lab_command("0")
    assert "jupyter lab" in root and root.rstrip().endswith("--allow-root")
    assert "--allow-root" not in _lab_command("1000")
    assert f'JUPYTER_CONFIG_PATH="{paths.REPO}/tools/jupyter' in root
    assert f'--ServerApp.root_dir="{paths.REPO}"' in root  # notebook 08's ../figures/ image is inside the root


@pytest.mark.parametrize(("flag", "quick_env", "quick"), [
    (True, None, True), (False, "1", True), (True, "0", True), (False, "0", False), (False, None, False)])
def test_a_quick_run_never_writes_into_figures(flag, quick_env, quick):
    environ = {} if quick_env is None else {"QUICK": quick_env}
    assert run_notebooks.is_quick(flag, environ) is quick
    figures, executed = run_notebooks.destinations(quick, environ)
    tracked = (paths.REPO / "figures").resolve()
    if quick:
        assert figures == (paths.REPO / "build" / "figures-quick").resolve() and not figures.is_relative_to(tracked)
        assert executed == paths.REPO / "build" / "notebooks-quick"
    else:
        assert figures == tracked and executed == paths.REPO / "build" / "notebooks"


def test_run_notebooks_refuses_a_quick_run_into_figures_and_an_unknown_quick():
    with pytest.raises(run_notebooks.UsageError, match="full-resolution figures"):
        run_notebooks.destinations(True, {"ROTORLIB_FIGURES": str(paths.REPO / "figures" / "sub")})
    with pytest.raises(run_notebooks.UsageError, match=r"QUICK='yes'.*allowed are 1"):
        run_notebooks.is_quick(False, {"QUICK": "yes"})


def test_run_notebooks_says_what_it_refuses_and_runs_nothing(monkeypatch, capsys):
    monkeypatch.setenv("QUICK", "1")
    monkeypatch.setenv("ROTORLIB_FIGURES", "figures")
    monkeypatch.chdir(paths.REPO)
    assert run_notebooks.main(["02"]) == 2
    assert "ROTORLIB_FIGURES='figures'" in capsys.readouterr().err


def test_a_quick_run_of_a_notebook_writes_its_figure_to_the_quick_folder(tmp_path, monkeypatch, capsys):
    # a tiny notebook stands for one that saves a figure; the folders are moved to tmp_path
    (tmp_path / "notebooks").mkdir()
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
        "from rotorlib import paths\n(paths.FIGURES / 'tiny.png').write_bytes(b'png')")])
    nbformat.write(nb, tmp_path / "notebooks" / "01_tiny.ipynb")
    for name, folder in [("NOTEBOOKS", "notebooks"), ("FIGURES", "figures"), ("QUICK_FIGURES", "build/fq"),
                         ("BUILD", "build/nb"), ("QUICK_BUILD", "build/nbq")]:
        monkeypatch.setattr(run_notebooks, name, tmp_path / folder)
    # main sets these for its kernels: monkeypatch restores them afterwards
    monkeypatch.setenv("QUICK", "1")
    monkeypatch.setenv("ROTORLIB_FIGURES", "")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    assert run_notebooks.main([]) == 0  # QUICK=1 from the environment, no --quick, every notebook
    assert (tmp_path / "build" / "fq" / "tiny.png").exists() and (tmp_path / "build" / "nbq" / "01_tiny.ipynb").exists()
    assert not (tmp_path / "figures").exists()
    out = capsys.readouterr().out
    assert f"quick run: figures in {tmp_path / 'build' / 'fq'}" in out and "all regenerated" not in out


def test_nbtool_clean_writes_its_quick_figures_outside_figures(tmp_path, monkeypatch):
    # `nbtool clean` runs QUICK=1 too: it overwrote figures/explorer_default.png with a quick-mode figure
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
        "from rotorlib import paths\npaths.FIGURES.mkdir(parents=True)\n"
        "(paths.FIGURES / 'tiny.png').write_bytes(b'png')")])
    path = tmp_path / "01_tiny.ipynb"
    nbformat.write(nb, path)
    monkeypatch.setattr(nbtool, "REPO", tmp_path)
    monkeypatch.setenv("QUICK", "0")  # clean sets these for its kernel: monkeypatch restores them afterwards
    monkeypatch.setenv("ROTORLIB_FIGURES", str(paths.REPO / "figures"))
    nbtool.clean(path)
    assert (tmp_path / "build" / "figures-quick" / "tiny.png").exists()
    assert nbtool.problems(path) == []


class _Channel:
    """A kernel channel whose message is there from the third poll on, recording each poll's timeout."""

    def __init__(self):
        self.asked = []

    async def get_msg(self, timeout=None):
        self.asked.append(timeout)
        if len(self.asked) < 3:
            raise run_notebooks.Empty
        return {"msg_type": "execute_reply"}


def test_a_long_wait_for_a_reply_polls_in_slices_to_the_same_deadline():
    # nbclient#312: one long poll can sleep through a reply that has arrived; short polls read it
    ch = _Channel()
    run_notebooks.poll_in_slices(ch, slice_s=0.5)
    assert asyncio.run(ch.get_msg(timeout=3600)) == {"msg_type": "execute_reply"}
    assert len(ch.asked) == 3 and all(0 < t <= 0.5 for t in ch.asked)
    ch = _Channel()
    run_notebooks.poll_in_slices(ch, slice_s=0.5)
    assert asyncio.run(ch.get_msg(timeout=None)) == {"msg_type": "execute_reply"}  # no deadline: slices forever
    assert ch.asked == [0.5, 0.5, 0.5]
    ch = _Channel()
    run_notebooks.poll_in_slices(ch, slice_s=0.5)
    with pytest.raises(run_notebooks.Empty):  # the deadline still holds: a reply that never comes times out
        asyncio.run(ch.get_msg(timeout=0))
    assert ch.asked == [0.0]
