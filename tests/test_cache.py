"""The numba cache cannot go stale: it is keyed on every source of the package, and every
kernel takes its options from the one decorator in sphrc/jit.py."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "sphrc"


def _cache_dir(root):
    env = {k: v for k, v in os.environ.items() if k != "SPHRC_NUMBA_CACHE_BASE"}
    env["PYTHONPATH"] = str(root)
    out = subprocess.run([sys.executable, "-c", "import sphrc, numba.core.config as c; print(c.CACHE_DIR)"],
                         env=env, capture_output=True, text=True, check=True)
    return out.stdout.strip()


def test_an_edit_in_any_module_changes_the_cache_directory(tmp_path):
    """numba keys a cached kernel on its own file only, so an edit of the state layout
    (state.py, read by kernels in other modules) would be missed; the package's cache
    directory is keyed on a hash of all its sources instead."""
    for name in ("a", "b"):
        shutil.copytree(PACKAGE, tmp_path / name / "sphrc", ignore=shutil.ignore_patterns("__pycache__"))
    with open(tmp_path / "b" / "sphrc" / "state.py", "a") as fh:
        fh.write("\n# an edit\n")
    a, b = _cache_dir(tmp_path / "a"), _cache_dir(tmp_path / "b")
    assert a != b and Path(a).name.startswith("numba-") and Path(b).name.startswith("numba-")
    assert _cache_dir(tmp_path / "a") == a  # and the same sources give the same directory


def test_every_kernel_uses_the_package_decorator():
    for path in PACKAGE.glob("*.py"):
        if path.name != "jit.py":
            assert "@njit" not in path.read_text(), path.name
