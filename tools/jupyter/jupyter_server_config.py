"""Jupyter server settings for the notebook sources: ``make lab`` puts this folder on ``JUPYTER_CONFIG_PATH``.

Every save of a notebook source (``NN_name.ipynb``) goes through ``tools/nbtool.py``'s ``pre_save_hook``: JupyterLab's
autosave then writes no outputs, execution counts or widget state into ``notebooks/``, so the tests that check the
notebooks stay green however long the notebook was used. Copies and scratch notebooks are saved as they are. The
user's own Jupyter configuration still applies (this folder is searched in addition to it).
"""

import importlib.util
from pathlib import Path

# loaded from its file: tools/ is neither a package nor installed, and the server's sys.path stays as it is
_spec = importlib.util.spec_from_file_location("nbtool", Path(__file__).resolve().parent.parent / "nbtool.py")
_nbtool = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_nbtool)

c = get_config()  # noqa: F821 (defined by traitlets when it loads this file)
c.ContentsManager.pre_save_hook = _nbtool.pre_save_hook
