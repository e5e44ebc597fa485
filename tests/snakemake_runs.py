"""Running the workflow from the tests: a scratch copy of it, a Snakemake call, and the job-stats
table of its output."""

import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CI_RESULTS = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())["results_dir"]
SNAKEMAKE = shutil.which("snakemake", path=str(Path(sys.executable).parent)) or "snakemake"


def snakemake(*args, cwd=ROOT, timeout=300, env=None):
    return subprocess.run([SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)


def copy_workflow(path):
    """A copy of the workflow, config and experiment data in a scratch directory (results go there)."""
    for name in ("Snakefile", "config", "workflow", "resources", "examples"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, path / name)
    return path


def job_counts(text):
    """{rule: count} from the job-stats table of a (dry) run."""
    counts, table = {}, False
    for line in text.splitlines():
        parts = line.split()
        if parts[:2] == ["job", "count"]:
            table = True
        elif table and len(parts) == 2 and parts[1].isdigit():
            if parts[0] == "total":
                break
            counts[parts[0]] = int(parts[1])
    return counts
