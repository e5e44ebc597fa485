"""The command line: netCDF output with CF attributes, progress, errors, instability."""

import numpy as np
import pytest
import xarray as xr
import yaml

from references import STEEL
from sphrc.cli import main
from sphrc.impact import resolve_case_paths

BAR = {
    "name": "bar-on-wall",
    "geometry": {"lower": [0, 0, 0], "upper": [0.02, 0.02, 0.1], "spacing": 0.005},
    "material": STEEL,
    "initial_velocity": [0, 0, -5.0],
    "walls": [{"point": [0, 0, 0], "normal": [0, 0, 1]}],
    "probes": {"top": [0.01, 0.01, 0.1]},
    "time": {"end": 4e-5, "output_interval": 2e-6},
}


def write_case(tmp_path, case):
    f = tmp_path / "case.yaml"
    f.write_text(yaml.safe_dump(case))
    return f


def test_run_writes_cf_netcdf_and_shows_progress(tmp_path, capsys):
    out = tmp_path / "out" / "bar.nc"
    assert main(["run", str(write_case(tmp_path, BAR)), "-o", str(out)]) == 0
    err = capsys.readouterr().err
    assert "ms simulated" in err and "steps/s" in err
    ds = xr.open_dataset(out)
    for name in list(ds.data_vars) + ["time"]:
        assert "units" in ds[name].attrs or ds[name].dtype.kind in "OU", name
        assert "long_name" in ds[name].attrs, name
    assert ds.attrs["Conventions"].startswith("CF-")
    assert ds.attrs["status"] == "complete"
    assert yaml.safe_load(ds.attrs["config"])["name"] == "bar-on-wall"
    assert ds.attrs["sphrc_version"]
    assert ds.sizes["time"] == 21
    assert np.isfinite(ds.kinetic_energy).all()
    assert not list(out.parent.glob("*.part"))


def test_quiet_run_prints_no_progress(tmp_path, capsys):
    assert main(["run", str(write_case(tmp_path, BAR)), "-o", str(tmp_path / "q.nc"), "-q"]) == 0
    assert "steps/s" not in capsys.readouterr().err


def test_invalid_case_fails_before_computing(tmp_path, capsys):
    bad = dict(BAR, material=dict(STEEL, poisson_ratio=0.5))
    out = tmp_path / "bad.nc"
    assert main(["run", str(write_case(tmp_path, bad)), "-o", str(out)]) == 2
    assert "'material.poisson_ratio' = 0.5" in capsys.readouterr().err
    assert not out.exists()


def test_unstable_run_stops_and_keeps_history(tmp_path, capsys):
    # CFL = 1 exceeds the explicit stability limit of the scheme (h = 1.2 dx): the run must
    # stop with step, time and particle named, and the file written so far must be readable
    unstable = dict(BAR, solver={"cfl": 1.0}, time={"end": 1e-4, "output_interval": 1e-6})
    out = tmp_path / "unstable.nc"
    assert main(["run", str(write_case(tmp_path, unstable)), "-o", str(out), "-q"]) == 3
    err = capsys.readouterr().err
    assert "unstable at step" in err and "t = " in err and "particle" in err
    ds = xr.open_dataset(out)
    assert ds.attrs["status"].startswith("unstable")
    assert ds.sizes["time"] >= 1
    assert np.isfinite(ds.kinetic_energy).all()


@pytest.mark.parametrize("keep", [False, True])
def test_an_unstable_run_removes_its_checkpoints_unless_asked_to_keep_them(tmp_path, keep):
    # its file holds the history; resuming the same case would stop at the same step, and a
    # changed case would refuse the checkpoint (a workflow re-run after a config change)
    unstable = dict(BAR, solver={"cfl": 1.0}, time={"end": 1e-4, "output_interval": 1e-6})
    out = tmp_path / "unstable.nc"
    args = ["run", str(write_case(tmp_path, unstable)), "-o", str(out), "-q", "--checkpoint-steps", "2"]
    assert main(args + ["--keep-checkpoints"] * keep) == 3
    assert bool(list(tmp_path.glob("unstable.nc.checkpoint/checkpoint-*.npz"))) == keep


def test_specimen_command_and_paraview_series(tmp_path, capsys):
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    out = tmp_path / "s1616.nc"
    assert main(["specimen", str(root / "resources/specimens/S1616.yaml"), "-o", str(out),
                 "--materials", str(root / "resources/materials.yaml"), "--figure", str(tmp_path / "s.png")]) == 0
    text = capsys.readouterr().out
    assert "area  198.60 mm^2 (nominal 198.60)" in text and "mass" in text
    ds = xr.open_dataset(out)
    assert ds.sizes["particle"] > 1000 and "units" in ds.mass.attrs
    assert (tmp_path / "s.png").stat().st_size > 10000
    # a short impact run with one snapshot written for ParaView
    example = root / "examples/impacts/S1616_H1.2_dx25.yaml"
    case = resolve_case_paths(yaml.safe_load(example.read_text()), example)
    case.update(snapshots=[2e-4], time={"end": 4e-4, "output_interval": 1e-4})
    assert main(["run", str(write_case(tmp_path, case)), "-o", str(tmp_path / "run.nc"), "-q",
                 "--vtk", str(tmp_path / "vtk")]) == 0
    pvd = (tmp_path / "vtk" / "run.pvd").read_text()
    assert "run_000.vtu" in pvd
    vtu = (tmp_path / "vtk" / "run_000.vtu").read_text()
    assert 'Name="damage"' in vtu and f'NumberOfPoints="{ds.sizes["particle"]}"' in vtu


def test_missing_files_exit_2_with_a_message(tmp_path, capsys):
    missing = str(tmp_path / "nothere.yaml")
    for argv in (["run", missing, "-o", "x.nc"], ["reduced", missing, "-o", "x.nc"],
                 ["material", missing, "-o", "x.nc"], ["specimen", missing, "-o", "x.nc"]):
        assert main(argv) == 2, argv
        assert "cannot read" in capsys.readouterr().err


def test_version_and_defaults_in_help(capsys):
    import pytest

    from sphrc import __version__

    with pytest.raises(SystemExit):
        main(["--version"])
    assert __version__ in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["specimen", "--help"])
    assert "(default: quarter)" in capsys.readouterr().out


def test_unknown_key_suggests_the_close_one_and_names_the_kind(tmp_path, capsys):
    case = {**BAR, "intial_velocity": [0, 0, -5.0]}
    assert main(["run", str(write_case(tmp_path, case)), "-o", str(tmp_path / "x.nc")]) == 2
    err = capsys.readouterr().err
    assert "'intial_velocity': did you mean 'initial_velocity'?" in err and "read as a case" in err
    # the explicit kind: a verification case read as an impact case fails on the impact schema
    assert main(["run", str(write_case(tmp_path, BAR)), "--kind", "impact", "-o", str(tmp_path / "x.nc")]) == 2
    assert "read as" not in capsys.readouterr().err
