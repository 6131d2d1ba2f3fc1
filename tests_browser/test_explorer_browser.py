"""The explorer of notebook 08 in a real browser (issue #13, scope 6): JupyterLab in headless Chromium.

Starts JupyterLab on 127.0.0.1 in a temporary root holding a copy of ``notebooks/08_explorer.ipynb`` (never the
tracked file: the copy is what the browser edits; autosave is off as well), runs all its cells in QUICK mode, moves
the explorer's speed and phase sliders with the keyboard as a user would, and checks that each move puts a new
figure on the page and that the browser reported no error. It prints the notebook's run time and each slider's
latency (from the key press to the new picture decoded in the page).

Run with ``make test-browser`` (installs the system's Chromium if it is absent, ``tools/ensure_chromium.sh``). Not
part of ``make test``'s unit run: pytest's testpaths are ``tests`` and ``rotorlib``. Every wait has a timeout and
fails with what it was waiting for; there are no fixed sleeps. No wall-clock limit is asserted: the latencies are
printed, not judged (they depend on the machine).
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeout
from playwright.sync_api import sync_playwright

REPO = Path(__file__).resolve().parent.parent
NOTEBOOK = REPO / "notebooks" / "08_explorer.ipynb"
CHROMIUM = "/usr/bin/chromium"
# --no-sandbox: Chromium refuses to run as root with its sandbox (containers, CI); the rest keep it off the network
# (a closed network refuses its background connections, which then show up as errors) and off any profile state
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]

SERVER_START_TIMEOUT = 90  # s: JupyterLab's first start on a cold machine (imports, extension discovery)
NOTEBOOK_TIMEOUT = 600  # s: notebook 08 in QUICK mode, including numba's first compilation in a clean clone
UPDATE_TIMEOUT = 180  # s: one slider move; a phase move recomputes the cascade of the new configuration

# JupyterLab user settings for the test session (a fresh settings folder): no autosave, every cell in the DOM
# (windowing would leave cells that are scrolled out of view unrendered), the notebook's kernel started without
# asking (JupyterLab asks by default), no news or update checks (no network)
LAB_SETTINGS = {
    "@jupyterlab/docmanager-extension:plugin": {"autosave": False},
    "@jupyterlab/notebook-extension:tracker": {"windowingMode": "none", "autoStartDefaultKernel": True},
    "@jupyterlab/apputils-extension:notification": {"fetchNews": "false", "checkForUpdates": False},
}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _log_tail(path: Path, n: int = 40) -> str:
    lines = path.read_text(errors="replace").splitlines() if path.exists() else []
    return "\n".join(lines[-n:])


@pytest.fixture(scope="module")
def lab():
    """A JupyterLab server on 127.0.0.1 serving a temporary copy of notebook 08; yields url, token and the copy."""
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} not found: the browser test needs the system's Chromium "
                    "(make test-browser installs it with tools/ensure_chromium.sh)", pytrace=False)
    tmp = Path(tempfile.mkdtemp(prefix="rotorlib-browser-"))
    root = tmp / "root"
    root.mkdir()
    # the copy without stored outputs and execution counts, so that every numbered prompt is one of this run;
    # load_rotor finds data/rig.toml from the repo (editable install), wherever the copy is
    nb = json.loads(NOTEBOOK.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            cell["outputs"], cell["execution_count"] = [], None
    # laid out as in the repository: the static view's ../figures/explorer_default.png is served from the root
    copy = root / "notebooks" / NOTEBOOK.name
    copy.parent.mkdir()
    copy.write_text(json.dumps(nb), encoding="utf-8")
    (root / "figures").mkdir()
    shutil.copy2(REPO / "figures" / "explorer_default.png", root / "figures")
    for plugin, values in LAB_SETTINGS.items():  # <settings dir>/<package>/<plugin>.jupyterlab-settings
        package, name = plugin.split(":")
        f = tmp / "lab-settings" / package / f"{name}.jupyterlab-settings"
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text(json.dumps(values))
    port, token = _free_port(), os.urandom(16).hex()
    env = {
        **os.environ,
        "QUICK": "1",  # the notebook's quick mode, as make test runs it
        "ROTORLIB_FIGURES": str(tmp / "figures"),  # the notebook saves its static figure: not into figures/
        "ROTORLIB_CACHE": str(tmp / "cache"),  # a cold cache, as in a clean clone; the developer's is left alone
        "JUPYTERLAB_SETTINGS_DIR": str(tmp / "lab-settings"),
        "JUPYTERLAB_WORKSPACES_DIR": str(tmp / "lab-workspaces"),
        "JUPYTER_CONFIG_DIR": str(tmp / "jupyter-config"),  # no user configuration of this machine
        "JUPYTER_RUNTIME_DIR": str(tmp / "jupyter-runtime"),
        "IPYTHONDIR": str(tmp / "ipython"),
    }
    log = tmp / "jupyterlab.log"
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root", "--ip=127.0.0.1", f"--port={port}",
           "--port-retries=0", f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
           "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate", "--LabApp.news_url=None"]
    with open(log, "wb") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, env=env, cwd=root)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + SERVER_START_TIMEOUT
        while True:
            if proc.poll() is not None:
                pytest.fail(f"JupyterLab exited with code {proc.returncode} before serving; its log:\n"
                            f"{_log_tail(log)}", pytrace=False)
            try:
                with urllib.request.urlopen(f"{url}/api/status?token={token}", timeout=5) as r:
                    if r.status == 200:
                        break
            except (urllib.error.URLError, ConnectionError, TimeoutError):
                pass
            if time.monotonic() > deadline:
                pytest.fail(f"JupyterLab did not answer on {url} within {SERVER_START_TIMEOUT} s; its log:\n"
                            f"{_log_tail(log)}", pytrace=False)
            time.sleep(0.2)  # polling interval of the readiness check, not a wait for something to happen
        for plugin, values in LAB_SETTINGS.items():  # the server reads them (a misnamed file would be ignored)
            with urllib.request.urlopen(f"{url}/lab/api/settings/{plugin}?token={token}", timeout=10) as r:
                got = json.load(r).get("settings", {})
            if any(got.get(k) != v for k, v in values.items()):
                pytest.fail(f"JupyterLab does not use the test's settings for {plugin}: {got}", pytrace=False)
        yield url, token, copy
    finally:
        proc.terminate()  # jupyter_server shuts its kernels down on SIGTERM
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        if proc.returncode not in (0, -15):
            print(f"\nJupyterLab exited with code {proc.returncode}; its log:\n{_log_tail(log)}")
        shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture(scope="module")
def browser_page():
    """A page of headless system Chromium (new empty profile) and the list of errors it reports."""
    with tempfile.TemporaryDirectory(prefix="rotorlib-chromium-") as profile, sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(profile, executable_path=CHROMIUM, headless=True,
                                                   args=CHROMIUM_ARGS, viewport={"width": 1600, "height": 1000})
        page = ctx.pages[0] if ctx.pages else ctx.new_page()
        errors: list[str] = []
        page.on("console", lambda m: errors.append(f"console.{m.type}: {m.text} ({m.location.get('url', '')})")
                if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(f"pageerror: {e}"))
        try:
            yield page, errors
        finally:
            ctx.close()


# JavaScript run in the page --------------------------------------------------------------------------------------

# the notebook's code cells: their prompts ("[3]:" run, "[*]:" queued or running, "[ ]:" not run) and the text of
# any error output (JupyterLab renders a traceback as stderr)
CELLS_JS = """() => {
    const cells = [...document.querySelectorAll('.jp-Notebook .jp-CodeCell')];
    const prompts = cells.map(c => (c.querySelector('.jp-InputPrompt')?.textContent || '').trim());
    const errors = [...document.querySelectorAll(
            '.jp-Notebook .jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')]
        .map(o => o.textContent).filter(t => /Traceback|Error\\b/.test(t)).map(t => t.slice(0, 3000));
    return {prompts, errors};
}"""

# marks the explorer's output (the one holding the sliders) and records the time of every key press
INSTRUMENT_JS = """(sel) => {
    document.addEventListener('keydown', () => { window.__lastKey = performance.now(); }, true);
    const out = [...document.querySelectorAll('.jp-Notebook .jp-OutputArea-output')]
        .find(o => o.querySelector(sel));
    out.setAttribute('data-test', 'explorer');
}"""

# true once the explorer's picture is another one than `old` and decoded: then the time since the last key press
NEW_PICTURE_JS = """([sel, old]) => {
    const img = document.querySelector(sel);
    if (!img || img.src === old || !img.complete || img.naturalWidth === 0) return false;
    return {latency: performance.now() - window.__lastKey, src: img.src};
}"""

SLIDER = ".widget-hslider"
EXPLORER = "[data-test=explorer]"
PICTURE = f"{EXPLORER} .widget-output img"
TEXT = f"{EXPLORER} .widget-html pre"  # the explorer's text beside the figure (ExplorerState.summary)
STATUS = f"{EXPLORER} .widget-html"
KERNEL_STATUS = ".jp-StatusBar-TextItem[title^='Change kernel']"  # "Python 3 (ipykernel) | Idle"


def _fail(page, message: str) -> None:
    """Fail with `message`, keeping a screenshot and the page's HTML in build/browser-test/ (ignored by git)."""
    diag = REPO / "build" / "browser-test"
    diag.mkdir(parents=True, exist_ok=True)
    try:
        page.screenshot(path=str(diag / "page.png"), full_page=True)
        (diag / "page.html").write_text(page.content(), encoding="utf-8")
        kept = f" (screenshot and HTML of the page in {diag.relative_to(REPO)}/)"
    except Exception as e:  # the page itself may be gone: the message is what matters
        kept = f" (no screenshot: {type(e).__name__}: {e})"
    pytest.fail(message + kept, pytrace=False)


def _wait_for(page, selector: str, what: str, timeout_s: float, **kw) -> None:
    try:
        page.locator(selector, **kw).first.wait_for(state="attached", timeout=timeout_s * 1000)
    except PlaywrightTimeout:
        _fail(page, f"{what}: not there within {timeout_s:.0f} s (waited for {selector!r} {kw or ''})")


def _kernel_state(url: str, token: str) -> str | None:
    """The execution state of the kernel of the notebook's session (None while there is none)."""
    with urllib.request.urlopen(f"{url}/api/sessions?token={token}", timeout=10) as r:
        sessions = json.load(r)
    states = [s["kernel"]["execution_state"] for s in sessions if s["path"].endswith(NOTEBOOK.name) and s["kernel"]]
    return states[0] if states else None


def _run_all(page, url: str, token: str) -> tuple[float, int]:
    """Run > Run All Cells; wait until every code cell has a number and the kernel is idle. Run time and cells."""
    deadline = time.monotonic() + SERVER_START_TIMEOUT
    while _kernel_state(url, token) != "idle":
        if time.monotonic() > deadline:
            _fail(page, f"the notebook's kernel was not idle within {SERVER_START_TIMEOUT} s of opening it "
                  f"(state {_kernel_state(url, token)!r})")
        page.wait_for_timeout(200)  # polling interval
    t0 = time.perf_counter()
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
    deadline = time.monotonic() + NOTEBOOK_TIMEOUT
    while True:
        state = page.evaluate(CELLS_JS)
        if state["errors"]:
            _fail(page, "notebook 08 failed in the browser:\n" + "\n---\n".join(state["errors"]))
        done = state["prompts"] and all(p[1:-2].isdigit() for p in state["prompts"])
        if done and _kernel_state(url, token) == "idle":
            return time.perf_counter() - t0, len(state["prompts"])
        if time.monotonic() > deadline:
            _fail(page, f"notebook 08 did not finish within {NOTEBOOK_TIMEOUT} s; cell prompts: {state['prompts']}")
        page.wait_for_timeout(250)  # polling interval of the completion check


def _move(page, slider: str, key: str, expect_text: str) -> dict:
    """Press `key` on the handle of the explorer's slider labelled `slider`; wait for a new picture, then for the
    explorer's text to say `expect_text`. Returns the latency (ms) and hashes of the old and new pictures."""
    handle = page.locator(f"{EXPLORER} {SLIDER}", has_text=slider).locator(".noUi-handle")
    old = page.eval_on_selector(PICTURE, "img => img.src")
    handle.focus()
    handle.press(key)
    try:
        got = page.wait_for_function(NEW_PICTURE_JS, arg=[PICTURE, old], polling="raf",
                                     timeout=UPDATE_TIMEOUT * 1000).json_value()
    except PlaywrightTimeout:
        _fail(page, f"{slider}: no new explorer figure within {UPDATE_TIMEOUT} s of pressing {key}; the explorer "
              f"says: {page.locator(STATUS).all_inner_texts()}")
    _wait_for(page, TEXT, f"{slider}: the explorer's text after {key} saying {expect_text!r}", UPDATE_TIMEOUT,
              has_text=expect_text)
    # the kernel's idle status comes after every widget message of the update (iopub is ordered): then the status
    # line is this update's, the explorer's own account of it timed in the kernel (the rest is transport and page)
    _wait_for(page, KERNEL_STATUS, f"{slider}: the kernel idle again after the update", UPDATE_TIMEOUT,
              has_text="| Idle")
    status = page.locator(STATUS, has_text="Updated in").first.inner_text().strip()
    digest = lambda src: hashlib.sha256(src.encode()).hexdigest()[:12]  # noqa: E731
    return {"latency_ms": got["latency"], "old": digest(old), "new": digest(got["src"]), "kernel": status}


def test_explorer_in_chromium(lab, browser_page):
    url, token, copy = lab
    written = copy.read_bytes()
    page, errors = browser_page
    page.goto(f"{url}/lab/tree/notebooks/{NOTEBOOK.name}?token={token}")
    _wait_for(page, ".jp-Notebook .jp-CodeCell", "notebook 08 opened in JupyterLab", SERVER_START_TIMEOUT)
    run_seconds, n_cells = _run_all(page, url, token)

    _wait_for(page, f".jp-OutputArea-output {SLIDER}", "the explorer's sliders", UPDATE_TIMEOUT)
    page.evaluate(INSTRUMENT_JS, SLIDER)
    n_quick = len(range(600, 16001, 400))  # the notebook's QUICK cascade: the kernel saw QUICK=1
    _wait_for(page, STATUS, "the explorer's help text naming the quick cascade", UPDATE_TIMEOUT,
              has_text=f"cascade ({n_quick} speeds)")
    _wait_for(page, PICTURE, "the explorer's figure", UPDATE_TIMEOUT)
    _wait_for(page, TEXT, "the explorer's text at the default speed", UPDATE_TIMEOUT, has_text="Speed 5,000 rev/min")

    speed = _move(page, "Speed (rev/min)", "ArrowRight", "Speed 5,010 rev/min")  # one step: 10 rev/min
    phase = _move(page, "Phase disc 2 (deg)", "PageUp", "phase of disc 2: 25 deg")  # five steps of 5 deg
    failed = page.locator(STATUS, has_text="Update failed").count()

    print(f"\nbrowser test of notebook 08: Chromium {page.context.browser.version}, JupyterLab at {url}")
    print(f"notebook run time: {run_seconds:.1f} s (Run All Cells to the last of {n_cells} code cells, QUICK=1)")
    print(f"slider-to-picture latency, speed 5,000 -> 5,010 rev/min: {speed['latency_ms']:.0f} ms "
          f"(figure {speed['old']} -> {speed['new']})\n  explorer: {speed['kernel']}")
    print(f"slider-to-picture latency, phase 0 -> 25 deg (a new cascade): {phase['latency_ms']:.0f} ms "
          f"(figure {phase['old']} -> {phase['new']})\n  explorer: {phase['kernel']}")
    print(f"console errors: {len(errors)}" + ("".join(f"\n  {e}" for e in errors) if errors else " (none)"))
    assert speed["old"] != speed["new"] and phase["old"] != phase["new"]
    assert failed == 0, "the explorer says an update failed"
    assert not errors, f"the browser reported {len(errors)} errors: {errors}"
    assert copy.read_bytes() == written, "JupyterLab saved the notebook: its autosave must be off in the test"
