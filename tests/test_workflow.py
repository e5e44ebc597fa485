"""The Snakemake workflow: job graph, config validation, lint."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake", path=str(Path(sys.executable).parent)) or "snakemake"


def snakemake(*args, cwd=ROOT):
    return subprocess.run([SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, timeout=300)


@pytest.fixture
def workdir(tmp_path):
    """A copy of the workflow and config in a scratch directory (results go there)."""
    for name in ("Snakefile", "config", "workflow"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp_path / name)
    return tmp_path


def test_dry_run_lists_expected_jobs(workdir):
    out = snakemake("-n", "--cores", "1", cwd=workdir)
    assert out.returncode == 0, out.stderr
    text = out.stdout + out.stderr
    # one case x two spacings: 2 prepare_case, 2 simulate, 1 plot_case; 1 plot_materials, 1 all
    for rule, count in [("prepare_case", 2), ("simulate", 2), ("plot_case", 1), ("plot_materials", 1),
                        ("all", 1)]:
        assert any(line.split()[:2] == [rule, str(count)] for line in text.splitlines()), text


def test_bad_config_value_stops_before_any_job(workdir):
    (workdir / "bad.yaml").write_text("spacings: [-0.001]\n")
    out = snakemake("-n", "--cores", "1", "--configfile", "bad.yaml", cwd=workdir)
    assert out.returncode != 0
    text = out.stdout + out.stderr  # snakemake reports errors on stdout
    assert "'spacings.0' = -0.001" in text and "must be > 0" in text
    assert "prepare_case" not in text


def test_lint_is_clean():
    out = snakemake("--lint")
    assert out.returncode == 0 and "good condition" in out.stdout + out.stderr
