"""Checkpoint/restart, reproducibility and atomic output of `sphrc run`, through real processes
killed with SIGKILL or stopped with SIGTERM (what a cluster does at a time limit).

Reference: the uninterrupted run with the same thread count. Tolerance: none; the kernels are
deterministic for a fixed thread count, so a restarted run must give bit-identical variables."""

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from sphrc.checkpoint import Checkpointer, CheckpointMismatch, config_differences
from sphrc.config import load_yaml
from sphrc.impact import resolve_case_paths
from sphrc.simulation import Simulation

ROOT = Path(__file__).resolve().parents[1]
THREADS = "2"


def impact_case(tmp, **time):
    """S1616 from 1.2 m at 25 mm for 3 ms (about 2,000 steps), one snapshot."""
    example = ROOT / "examples" / "impacts" / "S1616_H1.2_dx25.yaml"
    case = resolve_case_paths(load_yaml(example), example)  # absolute paths: the case moves to tmp
    case.update(snapshots=[0.001], time={"end": 0.003, "output_interval": 1e-4, **time})
    path = tmp / "case.yaml"
    path.write_text(yaml.safe_dump(case))
    return path


def sphrc_cmd(*args):
    return [sys.executable, "-m", "sphrc.cli", "--threads", THREADS, "run", *map(str, args), "--quiet"]


def run(*args):
    return subprocess.run(sphrc_cmd(*args), capture_output=True, text=True, timeout=600)


def assert_same_variables(a, b):
    with xr.open_dataset(a) as x, xr.open_dataset(b) as y:
        assert set(x.data_vars) == set(y.data_vars)
        for name in x.data_vars:
            np.testing.assert_array_equal(x[name].values, y[name].values, err_msg=name)


def checkpoint_steps(directory):
    return [int(p.stem.split("-")[1]) for p in sorted(Path(directory).glob("checkpoint-*.npz"))]


def wait_for(predicate, proc, timeout=300):
    t0 = time.monotonic()
    while not predicate():
        assert proc.poll() is None, "the run ended before the event the test waits for"
        assert time.monotonic() - t0 < timeout
        time.sleep(0.005)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("reference")
    case = impact_case(tmp)
    out = run(case, "-o", tmp / "ref.nc")
    assert out.returncode == 0, out.stderr
    with xr.open_dataset(tmp / "ref.nc") as ds:
        steps = int(ds.attrs["steps"])
    return case, tmp / "ref.nc", steps


@pytest.mark.slow
@pytest.mark.xdist_group("checkpoint_reference")
def test_two_identical_runs_give_identical_variables(reference, tmp_path):
    case, ref, _ = reference
    assert run(case, "-o", tmp_path / "again.nc").returncode == 0
    assert_same_variables(ref, tmp_path / "again.nc")


@pytest.mark.slow
@pytest.mark.xdist_group("checkpoint_reference")
def test_sigkill_at_half_then_restart_gives_identical_histories(reference, tmp_path):
    case, ref, steps = reference
    out = tmp_path / "run.nc"
    proc = subprocess.Popen(sphrc_cmd(case, "-o", out, "--checkpoint-steps", 100), stderr=subprocess.DEVNULL)
    wait_for(lambda: max(checkpoint_steps(f"{out}.checkpoint"), default=0) >= steps // 2, proc)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not out.exists()
    kept = checkpoint_steps(f"{out}.checkpoint")
    assert len(kept) <= 2 and max(kept) >= steps // 2  # the latest two are kept
    again = run(case, "-o", out, "--checkpoint-steps", 100)
    assert again.returncode == 0, again.stderr
    assert f"resuming from {out}.checkpoint/checkpoint-{max(kept):010d}.npz" in again.stderr
    assert_same_variables(ref, out)
    with xr.open_dataset(out) as ds:
        assert ds.attrs["restarted_from_step"] == max(kept) and ds.attrs["steps"] == steps
    assert not Path(f"{out}.checkpoint").exists()  # removed once the output is written


@pytest.mark.slow
@pytest.mark.xdist_group("checkpoint_reference")
def test_sigterm_checkpoints_and_an_edited_config_is_refused(reference, tmp_path):
    case, ref, _ = reference
    out = tmp_path / "run.nc"
    proc = subprocess.Popen(sphrc_cmd(case, "-o", out, "--checkpoint-steps", 400), stderr=subprocess.PIPE, text=True)
    wait_for(lambda: checkpoint_steps(f"{out}.checkpoint"), proc)  # in the time loop
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "run the same command again to resume" in err and not out.exists()
    # the run wrote a checkpoint at the step after the signal, between the regular ones
    stopped = int(err.split("stopped on request at step ")[1].split(",")[0])
    assert checkpoint_steps(f"{out}.checkpoint")[-1] == stopped
    edited = load_yaml(case)
    edited["time"]["output_interval"] = 2e-4
    edited["gap"] = 0.002
    (tmp_path / "edited.yaml").write_text(yaml.safe_dump(edited))
    refused = run(tmp_path / "edited.yaml", "-o", out)
    assert refused.returncode == 2 and not out.exists()
    assert "gap: 0.001 -> 0.002" in refused.stderr and "time.output_interval: 0.0001 -> 0.0002" in refused.stderr
    resumed = run(case, "-o", out)
    assert resumed.returncode == 0 and "resuming from" in resumed.stderr
    assert_same_variables(ref, out)


@pytest.mark.slow
def test_no_partial_output_from_a_run_killed_while_writing(tmp_path):
    # snapshots every 0.1 ms make the output large enough that writing it takes a while
    case = impact_case(tmp_path, end=0.002, output_interval=1e-4)
    c = load_yaml(case)
    c["snapshots"] = [k * 1e-4 for k in range(21)]
    case.write_text(yaml.safe_dump(c))
    out = tmp_path / "run.nc"
    proc = subprocess.Popen(sphrc_cmd(case, "-o", out), stderr=subprocess.DEVNULL)
    wait_for(lambda: any(tmp_path.glob(".run.nc.*.part")), proc)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    # the kill came while writing the temporary file: the output name never holds a part file
    assert not out.exists()
    assert run(case, "-o", out).returncode == 0
    assert not list(tmp_path.glob(".*.part"))  # the next run removed the stale part
    with xr.open_dataset(out) as ds:
        assert ds.sizes["snapshot"] == 21 and ds.attrs["status"] == "complete"


# --- in-process checks of the checkpointer --------------------------------------------------
def bar_case():
    return {"name": "bar", "geometry": {"lower": [0, 0, 0], "upper": [0.1, 0.01, 0.01], "spacing": 0.005},
            "material": {"model": "elastic", "density": 7850.0, "youngs_modulus": 2e11, "poisson_ratio": 0.3},
            "initial_velocity": [1.0, 0.0, 0.0], "walls": [{"name": "wall", "point": [0.1025, 0, 0], "normal": [-1, 0, 0]}],
            "time": {"end": 2e-5, "output_interval": 2e-6}}


def test_checkpointer_keeps_the_latest_two_and_restores_exactly(tmp_path):
    sim = Simulation(bar_case())
    ck = Checkpointer(tmp_path, sim.case, every_steps=5)
    sim.run(progress=False, checkpointer=ck)
    assert len(ck.files()) == 2 and checkpoint_steps(tmp_path)[-1] == (sim.step_count - 1) // 5 * 5
    other = Simulation(bar_case())
    meta = Checkpointer(tmp_path, other.case).restore(other)
    assert meta["step"] == other.step_count == checkpoint_steps(tmp_path)[-1]
    other.run(progress=False)
    np.testing.assert_array_equal(other.particles.x, sim.particles.x)
    np.testing.assert_array_equal(np.array(other.history.time), np.array(sim.history.time))


def test_a_mismatched_checkpoint_names_the_difference_unless_forced(tmp_path):
    sim = Simulation(bar_case())
    sim.step()
    Checkpointer(tmp_path, sim.case, every_steps=1).save(sim)
    edited = bar_case()
    edited["material"]["youngs_modulus"] = 1e11
    other = Simulation(edited)
    with pytest.raises(CheckpointMismatch, match=r"material.youngs_modulus: 200000000000.0 -> 100000000000.0"):
        Checkpointer(tmp_path, other.case).restore(other)
    Checkpointer(tmp_path, other.case).restore(other, force=True)
    assert other.step_count == 1


def test_config_differences_lists_changed_added_and_removed_keys():
    assert config_differences({"a": {"b": 1, "c": 2}, "d": 3}, {"a": {"b": 1, "c": 5}, "e": 4}) == [
        "a.c: 2 -> 5", "d: 3 -> '(absent)'", "e: '(absent)' -> 4"]


def test_a_concrete_case_with_derived_defaults_checkpoints(tmp_path):
    # regression: f_t and E derived from f'c were numpy floats, which the YAML config of a
    # checkpoint cannot hold; saving crashed
    case = {"geometry": {"lower": [0, 0, 0], "upper": [0.04, 0.02, 0.02], "spacing": 0.01},
            "material": {"model": "concrete", "compressive_strength": 42e6},
            "initial_velocity": [0.0, 0.0, -1.0], "time": {"end": 1e-5, "output_interval": 1e-6}}
    sim = Simulation(case)
    for _ in range(3):
        sim.step()
    path = Checkpointer(tmp_path, sim.case, every_steps=1).save(sim)
    assert path.is_file()
    assert type(sim.case["material"]["tensile_strength"]) is float
