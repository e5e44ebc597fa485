"""The Snakemake workflow: job graph, config validation, lint, and an end-to-end run of the CI
study (the CI profile) with its outputs, an idempotent second invocation and an extended study
that re-runs only the new jobs."""

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import matplotlib.image
import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml
from numpy.testing import assert_allclose

from sphrc.study_plots import ENERGY_PARTS
from snakemake_runs import CI_RESULTS, ROOT, copy_workflow, job_counts, snakemake


@pytest.fixture
def workdir(tmp_path):
    return copy_workflow(tmp_path)


def test_dry_run_lists_expected_jobs(workdir):
    out = snakemake("-n", "--cores", "2", cwd=workdir)
    assert out.returncode == 0, out.stderr
    # 2 specimens x 4 drop heights x 2 spacings = 16 runs; particles per specimen and spacing;
    # six study figures (two spacings: with convergence), one damage figure per specimen;
    # the verification case at two spacings; the material responses; a 2DOF run per specimen
    # and drop height, their aggregate and a design chart per specimen
    assert job_counts(out.stdout + out.stderr) == {
        "generate_specimen": 4, "prepare_impact": 16, "simulate_impact": 16, "postprocess_run": 16,
        "aggregate_study": 1, "plot_study": 6, "plot_damage": 2, "summarise_study": 1,
        "reduced_impact": 8, "aggregate_reduced": 1, "design_chart": 2, "compare_with_tests": 1,
        "prepare_case": 2, "simulate_case": 2, "plot_case": 1, "plot_materials": 1, "all": 1}


def test_a_study_config_can_switch_the_verification_cases_off(workdir):
    # config/validation.yaml sets verification.enabled: false ('cases: {}' on top of the
    # default's cases would be merged away): its dry run has the four series at three spacings
    # and no verification job
    out = snakemake("-n", "--cores", "2", "--configfile", "config/config.yaml", "config/validation.yaml", cwd=workdir)
    assert out.returncode == 0, out.stderr
    counts = job_counts(out.stdout + out.stderr)
    assert counts["simulate_impact"] == 12
    assert not {"prepare_case", "simulate_case", "plot_case"} & set(counts)


@pytest.mark.parametrize("overlay, runs", [
    ("validation_fine", 8),  # `make validation-fine`: the four series at 10 and 7.14 mm
    ("validation_peaks", 4),  # `make validation-peaks`: at 7.14 mm, to 24 ms
    ("validation_friction", 8),  # `make validation-friction`: crack friction at 10 and 7.14 mm
    ("validation_rotating", 8),  # `make validation-rotating`: the rotating crack frame at 10 and 7.14 mm
])
def test_a_validation_overlay_plans_the_four_series_at_its_spacings(workdir, overlay, runs):
    # the overlay on top of the validation config: the 7.14 mm runs in a results directory of its name
    out = snakemake("-n", "--cores", "2", "--configfile", "config/config.yaml", "config/validation.yaml",
                    f"config/{overlay}.yaml", cwd=workdir)
    assert out.returncode == 0, out.stderr
    assert job_counts(out.stdout + out.stderr)["simulate_impact"] == runs
    assert f"results/{overlay}/runs/Chalmers-20kg/H5m_dx7.14mm.nc" in out.stdout + out.stderr


def test_the_rotating_ladder_plans_both_beams_with_the_rotating_materials(workdir):
    # `make convergence-rotating`: S1616 and S1322 from 1.2 m at four spacings, with the
    # materials file that differs from the default one only by the crack frame
    out = snakemake("-n", "--cores", "2", "--configfile", "config/config.yaml", "config/convergence.yaml",
                    "config/convergence_rotating.yaml", cwd=workdir)
    assert out.returncode == 0, out.stderr
    assert job_counts(out.stdout + out.stderr)["simulate_impact"] == 8
    assert "results/convergence_rotating/runs/S1322/H1.2m_dx10mm.nc" in out.stdout + out.stderr
    default = yaml.safe_load((workdir / "resources/materials.yaml").read_text())
    rotating = yaml.safe_load((workdir / "resources/materials_rotating.yaml").read_text())
    assert rotating["materials"]["concrete"].pop("crack_frame") == "rotating"
    assert rotating["materials"] == default["materials"] and rotating["bond"] == default["bond"]


@pytest.mark.parametrize("base, overlays, case", [
    ("convergence", ["convergence_rotating"], "S1322/H1.2m_dx10mm"),
    ("validation", ["validation_rotating"], "Chalmers-20kg/H5m_dx7.14mm"),
])
def test_the_variational_overlays_run_the_rotating_studies_with_the_variational_control(workdir, base, overlays, case):
    # `make convergence-rotating-variational` and `make validation-rotating-variational`: the
    # rotating study's runs, in a results directory of their own, with the variational form in
    # every case file and the rotating materials; the case file of the finest run is built
    overlay = f"{overlays[-1]}_variational"
    configs = ["config/config.yaml", f"config/{base}.yaml"] + [f"config/{o}.yaml" for o in overlays + [overlay]]
    plan = snakemake("-n", "--cores", "2", "--configfile", *configs, cwd=workdir)
    assert plan.returncode == 0, plan.stderr
    assert job_counts(plan.stdout + plan.stderr)["simulate_impact"] == 8
    target = f"results/{overlay}/cases/{case}.yaml"
    out = snakemake("--cores", "1", "--configfile", *configs, "--", target, cwd=workdir)
    assert out.returncode == 0, out.stdout[-3000:]
    built = yaml.safe_load((workdir / target).read_text())
    assert built["solver"]["hourglass_form"] == "variational"
    assert Path(built["materials"]).name == ("materials_rotating.yaml" if base == "convergence"
                                             else "materials_chalmers2018_rotating.yaml")


@pytest.mark.parametrize("config, message", [
    ("study: {specimens: [S1616], drop_heights: [-0.3], spacings: [0.025]}",
     "'study.drop_heights.0' = -0.3 is not allowed: must be > 0"),
    ("study: {specimens: [S9999], drop_heights: [0.3], spacings: [0.025]}",
     "'study.specimens' = 'S9999' is not allowed: no file resources/specimens/S9999.yaml"),
    ("study: {solver: {cfl: 3.0}}", "config key 'solver.cfl' = 3.0 is not allowed"),
    ("study: {model: eighth}", "'study.model' = 'eighth' is not allowed"),
    ("threads: 0", "'threads' = 0 is not allowed"),
])
def test_bad_config_value_stops_before_any_job(workdir, config, message):
    (workdir / "bad.yaml").write_text(config + "\n")
    out = snakemake("-n", "--cores", "1", "--configfile", "config/config.yaml", "bad.yaml", cwd=workdir)
    assert out.returncode != 0
    text = out.stdout + out.stderr  # snakemake reports errors on stdout
    assert message in text, text
    assert "generate_specimen" not in text and "simulate_impact" not in text


def test_a_run_that_goes_unstable_keeps_its_history_and_the_workflow_goes_on(workdir):
    # the brief's "nothing is lost": `sphrc run` writes the history up to the stop and exits 3;
    # in the workflow that file is the job's output (a failed job's output would be deleted by
    # Snakemake), marked by its status. The case is test_cli's bar with CFL 1, beyond the
    # explicit limit, as a verification case of a scratch config
    from test_cli import BAR

    case = dict(BAR, name="unstable-bar", solver={"cfl": 1.0}, time={"end": 1e-4, "output_interval": 1e-6})
    (workdir / "unstable.yaml").write_text(yaml.safe_dump(case))
    (workdir / "overlay.yaml").write_text("verification: {cases: {unstable_bar: unstable.yaml}, spacings: [0.005]}\n")
    target = "results/verification/runs/unstable_bar/dx5mm.nc"
    out = snakemake("--cores", "1", "--configfile", "config/config.yaml", "overlay.yaml", "--", target, cwd=workdir)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    assert f"sphrc: {target} stopped as unstable (kept, marked incomplete)" in text
    with xr.open_dataset(workdir / target) as ds:
        assert ds.attrs["status"].startswith("unstable: run became unstable at step")
        assert ds.sizes["time"] >= 1 and np.isfinite(ds.kinetic_energy).all()


def test_slurm_local_profile_is_the_slurm_profile_but_for_account_partition_and_status_checks():
    profiles = ROOT / "workflow" / "profiles"
    cluster = yaml.safe_load((profiles / "slurm" / "config.yaml").read_text())
    local = yaml.safe_load((profiles / "slurm-local" / "config.yaml").read_text())
    assert local.pop("slurm-init-seconds-before-status-checks") == 5
    for profile in (cluster, local):
        assert set(profile.pop("default-resources")) == {"slurm_account", "slurm_partition"}
    assert local == cluster and cluster["executor"] == "slurm" and cluster["retries"] >= 1


def test_lint_is_clean():
    out = snakemake("--lint")
    assert out.returncode == 0 and "good condition" in out.stdout + out.stderr


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_ci_study_aggregated_netcdf(ci_study):
    ci = yaml.safe_load((ci_study / "config" / "ci.yaml").read_text())["study"]
    with xr.open_dataset(ci_study / CI_RESULTS / "study" / "histories.nc") as ds:
        assert dict(ds.sizes) == {"specimen": 2, "drop_height": 2, "spacing": 1,
                                  "time": round(ci["end_time"] / ci["output_interval"]) + 1}
        assert list(ds.specimen.values) == ci["specimens"]
        assert list(ds.drop_height.values) == ci["drop_heights"] and list(ds.spacing.values) == ci["spacings"]
        assert ds.drop_height.attrs["units"] == "m" and ds.time.attrs["units"] == "s"
        for name in ds.data_vars:
            assert {"units", "long_name"} <= set(ds[name].attrs), name
        assert ds.midspan_displacement.attrs["units"] == "m" and ds.impact_force.attrs["units"] == "N"
        assert ds.midspan_displacement.dims == ("specimen", "drop_height", "spacing", "time")
        assert ds.attrs["Conventions"].startswith("CF-") and ds.attrs["sphrc_version"]
        assert yaml.safe_load(ds.attrs["config"])["study"]["drop_heights"] == ci["drop_heights"]
        # every run reached its end and struck the beam: a downward deflection
        assert (ds.complete == 1).all() and (ds.peak_midspan_displacement > 0).all()
        assert ds.midspan_displacement.encoding.get("zlib") or ds.midspan_displacement.encoding.get("compression")
        # reference: the energy balance. The energy-budget figure's parts add up to the input
        # (drop energy plus gravity work) within the run's own balance error and 0.1 % of the
        # input; without the bond-slip work (before 2026-12-22) they fell 2.8-5.3 % short
        parts = sum(f(ds) for _, f, _ in ENERGY_PARTS)
        inp = ds.drop_energy + ds.gravity_work
        assert np.isfinite(parts).all() and np.isfinite(inp).all()
        gap = abs(parts - inp) - abs(ds.energy_error)
        assert (gap <= 1e-3 * inp.max("time")).all()


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_ci_study_figures_and_summary(ci_study):
    figures = ci_study / CI_RESULTS / "figures" / "study"
    names = ["displacement_histories", "force_histories", "moment_histories", "peaks", "energy_budget",
             "damage_S1616", "damage_S1322", "comparison"]
    for name in names:
        image = matplotlib.image.imread(figures / f"{name}.png")
        assert image.shape[0] > 200 and image.shape[1] > 200 and image.std() > 0.01, name
        assert (figures / f"{name}.pdf").read_bytes()[:4] == b"%PDF"
    assert not (figures / "convergence.png").exists()  # one spacing: no convergence figure
    for specimen in ("S1616", "S1322"):
        image = matplotlib.image.imread(ci_study / CI_RESULTS / "figures" / "design" / f"{specimen}.png")
        assert image.shape[0] > 200 and image.std() > 0.01, specimen
        with xr.open_dataset(ci_study / CI_RESULTS / "design" / f"{specimen}.nc") as sweep:
            assert dict(sweep.sizes) == {"drop_mass": 60, "impact_speed": 60}
            assert (sweep.peak_midspan_displacement > 0).all()
            # more energy, more deflection: monotonic in speed at every mass
            assert (sweep.peak_midspan_displacement.diff("impact_speed") > 0).all()
    summary = pd.read_csv(ci_study / CI_RESULTS / "report" / "summary.csv")
    assert len(summary) == 4 and {"peak_displacement_mm", "residual_displacement_mm", "time_to_peak_ms",
                                  "impact_impulse_Ns", "measured_peak_midspan_displacement_mm",
                                  "peak_displacement_2dof_mm", "residual_displacement_2dof_mm"} <= set(summary.columns)
    with xr.open_dataset(ci_study / CI_RESULTS / "study" / "reduced.nc") as reduced:
        assert_allclose(summary.peak_displacement_2dof_mm,  # the CSV keeps 6 significant digits
                        [float(reduced.peak_midspan_displacement.sel(specimen=r.specimen, drop_height=r.drop_height_m)) * 1e3
                         for r in summary.itertuples()], rtol=1e-5)
    text = (ci_study / CI_RESULTS / "report" / "summary.md").read_text()
    assert "## Comparisons without a measured value" in text and "peak_midspan_displacement" in text


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_case_files_name_their_inputs_relative_to_themselves(ci_study):
    case_file = ci_study / CI_RESULTS / "cases" / "S1616" / "H1.2m_dx25mm.yaml"
    case = yaml.safe_load(case_file.read_text())
    for key, target in (("specimen", "resources/specimens/S1616.yaml"),
                        ("particles", f"{CI_RESULTS}/specimens/S1616/dx25mm.nc")):
        assert not Path(case[key]).is_absolute()
        assert (case_file.parent / case[key]).resolve() == (ci_study / target).resolve(), key


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_ci_study_second_invocation_does_nothing(ci_study):
    out = snakemake("-n", "--profile", "workflow/profiles/ci", cwd=ci_study)
    assert out.returncode == 0 and "Nothing to be done" in out.stdout + out.stderr


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_adding_a_drop_height_reruns_only_the_new_jobs(ci_study):
    ci = yaml.safe_load((ci_study / "config" / "ci.yaml").read_text())
    ci["study"]["drop_heights"] = sorted(ci["study"]["drop_heights"] + [0.6])
    (ci_study / "more.yaml").write_text(yaml.safe_dump(ci))
    out = snakemake("-n", "--profile", "workflow/profiles/ci", "--configfile", "more.yaml", cwd=ci_study)
    assert out.returncode == 0, out.stdout
    # the new height of both specimens: its case, run and measurements; then everything that
    # gathers all runs (aggregate, figures, summary). No specimen or old run is redone.
    assert job_counts(out.stdout + out.stderr) == {
        "prepare_impact": 2, "simulate_impact": 2, "postprocess_run": 2, "aggregate_study": 1,
        "plot_study": 5, "plot_damage": 2, "summarise_study": 1, "reduced_impact": 2, "aggregate_reduced": 1,
        "design_chart": 2, "compare_with_tests": 1, "all": 1}


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_a_changed_end_time_reruns_the_cases_and_runs_but_not_the_specimens(ci_study):
    # Snakemake's params trigger: the case is a param of prepare_impact (not derived from input)
    ci = yaml.safe_load((ci_study / "config" / "ci.yaml").read_text())
    ci["study"]["end_time"] *= 2
    (ci_study / "longer.yaml").write_text(yaml.safe_dump(ci))
    out = snakemake("-n", "--profile", "workflow/profiles/ci", "--configfile", "longer.yaml", cwd=ci_study)
    assert out.returncode == 0, out.stdout
    counts = job_counts(out.stdout + out.stderr)
    assert counts["prepare_impact"] == 4 and counts["simulate_impact"] == 4 and "generate_specimen" not in counts
    assert "Params have changed since last execution" in out.stdout + out.stderr


@pytest.mark.slow
@pytest.mark.xdist_group("ci_study")
def test_a_resubmitted_simulation_job_resumes_from_its_checkpoint(ci_study, tmp_path):
    # what a cluster does at a time limit: the job's `sphrc run` gets SIGTERM, writes a
    # checkpoint and exits; Snakemake then re-runs the job, which resumes instead of restarting.
    # On a copy of the CI study, so no other test sees the changes.
    ci_study = Path(shutil.copytree(ci_study, tmp_path / "copy", symlinks=True))
    run_nc = ci_study / CI_RESULTS / "runs" / "S1616" / "H1.2m_dx25mm.nc"
    run_nc.unlink()
    cmd = [sys.executable, "-m", "sphrc.cli", "--threads", "2", "run", f"{CI_RESULTS}/cases/S1616/H1.2m_dx25mm.yaml",
           "-o", str(run_nc), "--quiet", "--checkpoint-steps", "300"]
    proc = subprocess.Popen(cmd, cwd=ci_study, stderr=subprocess.PIPE, text=True)
    checkpoints = Path(f"{run_nc}.checkpoint")
    while not list(checkpoints.glob("checkpoint-*.npz")):
        assert proc.poll() is None, proc.stderr.read()
        time.sleep(0.01)
    proc.send_signal(signal.SIGTERM)
    proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM and not run_nc.exists()
    # the re-submission: the run file as the target (its downstream files are still there)
    out = snakemake("--profile", "workflow/profiles/ci", f"{CI_RESULTS}/runs/S1616/H1.2m_dx25mm.nc", cwd=ci_study,
                    timeout=1200)
    assert out.returncode == 0, out.stdout[-3000:]
    assert job_counts(out.stdout + out.stderr) == {"simulate_impact": 1}
    log = (ci_study / CI_RESULTS / "logs" / "simulate_impact" / "S1616_H1.2m_dx25mm.log").read_text()
    assert f"resuming from {CI_RESULTS}/runs/S1616/H1.2m_dx25mm.nc.checkpoint/checkpoint-" in log
    assert run_nc.exists() and not checkpoints.exists()
