"""The workflow on a real SLURM cluster: a single-node cluster from Debian's packages
(workflow/slurm/local-cluster.sh) and the `slurm-local` profile, which is `slurm` with this
cluster's account and partition.

- The CI study through SLURM gives the same aggregated netCDF as the local run, bit for bit
  (same code, same config, same thread count: the runs are deterministic).
- sacct shows one job per rule instance, each with the threads, memory and time limit that
  Snakemake evaluated for it (read from Snakemake's own job graph).
- A simulation job whose time limit is shorter than the run gets SIGTERM from SLURM, writes a
  checkpoint, and the job Snakemake resubmits resumes from it and ends with the histories of an
  uninterrupted run, bit for bit.
- A job that fails is reported with its SLURM log, and the independent jobs still run.

Skipped, with the reason, only where the packages cannot be installed (not root, no apt-get or no
package registry); the tests need root because slurmd starts each job as its owner."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr
import yaml
from snakemake_runs import CI_RESULTS, ROOT, SNAKEMAKE, copy_workflow, job_counts, snakemake

pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("ci_study")]

SCRIPT = ROOT / "workflow" / "slurm" / "local-cluster.sh"
PROFILE = ("--profile", "workflow/profiles/slurm-local")
SUBMITTED = re.compile(r"submitted with SLURM jobid (\d+) \(log: (\S+)\)")


def cluster(command, env, timeout=600):
    return subprocess.run([str(SCRIPT), command], capture_output=True, text=True, env=env, timeout=timeout)


@pytest.fixture(scope="session")
def slurm(tmp_path_factory):
    """The environment that points sbatch, sacct, ... at a cluster started for this session."""
    if os.geteuid() != 0:
        pytest.skip("the local SLURM cluster needs root: slurmd starts each job as its owner")
    if shutil.which("apt-get") is None and shutil.which("slurmctld", path="/usr/sbin:/usr/bin") is None:
        pytest.skip("no apt-get to install slurm-wlm, slurmdbd, munge and mariadb-server")
    env = {**os.environ, "SPHRC_SLURM_DIR": str(tmp_path_factory.mktemp("slurm"))}
    installed = cluster("install", env, timeout=900)
    if installed.returncode != 0:
        pytest.skip(f"cannot install the SLURM packages: {installed.stderr.strip()[-500:]}")
    started = cluster("start", env)
    assert started.returncode == 0, started.stdout + started.stderr
    env.update(SLURM_CONF=f"{env['SPHRC_SLURM_DIR']}/etc/slurm.conf", PATH=f"{env['PATH']}:/usr/sbin")
    yield env
    stopped = cluster("stop", env)
    assert stopped.returncode == 0, stopped.stderr


def snakemake_in_background(*args, cwd, env):
    """A Snakemake run started now: finish() waits and gives its CompletedProcess."""
    proc = subprocess.Popen([SNAKEMAKE, *args], cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)

    def finish(timeout):
        out, _ = proc.communicate(timeout=timeout)
        return subprocess.CompletedProcess(proc.args, proc.returncode, out, "")
    return finish


@pytest.fixture(scope="session")
def cluster_runs(slurm, tmp_path_factory, ci_study):
    """Two workflows on the cluster at once, as users share one: the CI study (its directory
    and Snakemake's output) and the time-limit scenario (see its test). ``ci_study`` first: the
    local run fills the numba cache that the cluster's jobs then load."""
    path = copy_workflow(tmp_path_factory.mktemp("slurm-study"))
    study = snakemake_in_background(*PROFILE, "--configfile", "config/ci.yaml", cwd=path, env=slurm)
    timelimit = time_limit_scenario(copy_workflow(tmp_path_factory.mktemp("timelimit")), slurm)
    out = study(timeout=1800)
    assert out.returncode == 0, out.stdout[-8000:]
    return {"study": (path, out.stdout), "timelimit": timelimit}


@pytest.fixture(scope="session")
def slurm_study(cluster_runs):
    return cluster_runs["study"]


def time_limit_scenario(path, env):
    """One CI run, 40 ms simulated on 1 thread (about 2 min alone), with a 1 min time limit on its
    first submission: SLURM sends SIGTERM 60-90 s after the start (it checks limits every 30 s),
    the run checkpoints and exits; the retry (10 min) resumes from the checkpoint and ends. Beside
    it, the uninterrupted run of the same case (1 thread). Returns what the test checks."""
    (path / "timelimit.yaml").write_text(yaml.safe_dump({
        "study": {"specimens": ["S1616"], "drop_heights": [1.2], "end_time": 0.04},
        "results_dir": "results/timelimit", "threads": 1}))
    results = path / "results" / "timelimit"
    case = results / "cases" / "S1616" / "H1.2m_dx25mm.yaml"
    run = results / "runs" / "S1616" / "H1.2m_dx25mm.nc"
    configs = ("--configfile", "config/ci.yaml", "timelimit.yaml")
    out = snakemake(str(case.relative_to(path)), *PROFILE, *configs, cwd=path, timeout=900, env=env)
    assert out.returncode == 0, out.stdout[-3000:]
    reference = subprocess.Popen([sys.executable, "-m", "sphrc.cli", "--threads", "1", "run", str(case),
                                  "-o", str(path / "reference.nc"), "--quiet"], cwd=path, stderr=subprocess.PIPE,
                                 text=True)
    out = snakemake(str(run.relative_to(path)), *PROFILE, *configs,
                    "--set-resources", "simulate_impact:runtime=1 if attempt == 1 else 10",
                    cwd=path, timeout=1500, env=env)
    assert reference.wait(timeout=900) == 0, reference.stderr.read()
    return {"out": out, "run": run, "reference": path / "reference.nc",
            "log": results / "logs" / "simulate_impact" / "S1616_H1.2m_dx25mm.log"}


def sacct(env, jobs, fields="JobID,Comment,ReqCPUS,ReqMem,Timelimit,State"):
    """{job id: {field: value}} of the allocations (not their steps) of ``jobs``."""
    out = subprocess.run(["sacct", "-X", "-n", "-P", "-j", ",".join(jobs), "-o", fields],
                         capture_output=True, text=True, env=env, check=True)
    rows = [dict(zip(fields.split(","), line.split("|"))) for line in out.stdout.splitlines()]
    return {row["JobID"]: row for row in rows}


def submitted(text):
    """[(SLURM job id, its log file)] in the order Snakemake submitted them."""
    return SUBMITTED.findall(text)


def planned_jobs(workdir, configfiles):
    """{sacct comment: (threads, mem_mb, runtime)} of every job Snakemake plans for the study,
    from its own job graph (Snakemake's internal API: the resources as it evaluates them)."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.types import ConfigSettings, OutputSettings, Quietness, ResourceSettings

    cwd = os.getcwd()
    try:
        os.chdir(workdir)
        with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
            workflow = api.workflow(resource_settings=ResourceSettings(cores=2),
                                    config_settings=ConfigSettings(configfiles=[Path(f) for f in configfiles]),
                                    snakefile=Path("Snakefile"), workdir=Path("."))
            workflow.dag()  # sets the DAG settings on the workflow
            wf = workflow._workflow
            wf._prepare_dag(forceall=True, ignore_incomplete=True, lock_warn_only=True)
            wf._build_dag()
            jobs = {}
            for job in wf.dag.jobs:
                if job.rule.norun or job.rule.name in wf._localrules:  # the plugin runs these itself
                    continue
                wildcards = "_".join(str(v) for v in job.wildcards_dict.values())
                comment = f"rule_{job.rule.name}" + (f"_wildcards_{wildcards}" if wildcards else "")
                jobs[comment] = (job.threads, job.resources["mem_mb"], job.resources["runtime"])
            return jobs
    finally:
        os.chdir(cwd)


def test_a_second_start_is_refused_and_names_the_running_cluster(slurm):
    again = cluster("start", slurm)
    assert again.returncode != 0
    assert "refused: a cluster is already running" in again.stderr and "slurmctld" in again.stderr


def test_ci_study_through_slurm_equals_the_local_run(ci_study, slurm_study):
    path, _ = slurm_study
    with xr.open_dataset(ci_study / CI_RESULTS / "study" / "histories.nc") as local, \
            xr.open_dataset(path / CI_RESULTS / "study" / "histories.nc") as cluster_run:
        assert set(local.data_vars) == set(cluster_run.data_vars) and set(local.coords) == set(cluster_run.coords)
        # the same threads in both (config `threads`): every variable bit-identical with its
        # attributes, but the wall-clock time (the global attributes hold dates and paths)
        for name in set(local.variables) - {"wall_time"}:
            xr.testing.assert_identical(local[name], cluster_run[name])
        assert local.attrs["config"] == cluster_run.attrs["config"]
        assert local.attrs["numba_threads"] == cluster_run.attrs["numba_threads"]


def test_sacct_shows_one_job_per_rule_instance_with_its_resources(slurm_study, slurm):
    path, text = slurm_study
    jobs = submitted(text)
    planned = planned_jobs(path, ["config/ci.yaml"])
    accounted = sacct(slurm, [job for job, _ in jobs])
    assert len(accounted) == len(jobs)
    comments = [row["Comment"] for row in accounted.values()]
    assert sorted(comments) == sorted(planned), "one SLURM job per rule instance, none twice"
    for row in accounted.values():
        threads, mem_mb, runtime = planned[row["Comment"]]
        assert row["State"] == "COMPLETED", row
        assert (int(row["ReqCPUS"]), row["ReqMem"]) == (threads, f"{mem_mb}M"), row
        hours, minutes, seconds = (int(x) for x in row["Timelimit"].split(":"))
        assert (hours * 60 + minutes, seconds) == (runtime, 0), row
    assert any(row["Comment"].startswith("rule_simulate_impact_") and row["ReqCPUS"] == "2" for row in accounted.values())


def test_a_job_killed_at_its_time_limit_resumes_from_its_checkpoint(cluster_runs, slurm):
    scenario = cluster_runs["timelimit"]
    out, run = scenario["out"], scenario["run"]
    assert out.returncode == 0, out.stdout[-5000:]
    jobs = submitted(out.stdout + out.stderr)
    accounted = sacct(slurm, [job for job, _ in jobs])
    assert [(row["State"], row["Timelimit"]) for row in accounted.values()] == [
        ("TIMEOUT", "00:01:00"), ("COMPLETED", "00:10:00")]
    # the first job: killed by SLURM at its time limit, after the run wrote its checkpoint
    first_log = Path(jobs[0][1]).read_text()
    assert "DUE TO TIME LIMIT" in first_log, first_log[-2000:]
    log = scenario["log"].read_text()
    assert "resuming from results/timelimit/runs/S1616/H1.2m_dx25mm.nc.checkpoint/checkpoint-" in log, log[-2000:]
    with xr.open_dataset(run) as resumed, xr.open_dataset(scenario["reference"]) as uninterrupted:
        assert resumed.attrs["restarted_from_step"] > 0
        assert set(resumed.data_vars) == set(uninterrupted.data_vars)
        for name in uninterrupted.data_vars:
            xr.testing.assert_identical(resumed[name], uninterrupted[name])
    assert not Path(f"{run}.checkpoint").exists()


def test_a_failing_job_is_reported_with_its_slurm_log_and_the_others_still_run(slurm_study, slurm, tmp_path):
    path = Path(shutil.copytree(slurm_study[0], tmp_path / "copy", symlinks=True))
    results = path / CI_RESULTS
    bad_case = results / "cases" / "S1322" / "H0.3m_dx25mm.yaml"
    bad_case.write_text(bad_case.read_text().replace("end:", "end: -1.0 #"))  # a case sphrc refuses
    bad_run, good = results / "runs" / "S1322" / "H0.3m_dx25mm.nc", results / "postprocessed" / "S1616" / "H0.3m_dx25mm.nc"
    bad_run.unlink()
    good.unlink()
    out = snakemake(str(bad_run.relative_to(path)), str(good.relative_to(path)), *PROFILE, "--configfile", "config/ci.yaml",
                    "--retries", "0", cwd=path, timeout=600, env=slurm)
    text = out.stdout + out.stderr
    assert out.returncode != 0
    assert job_counts(text).get("simulate_impact") == 1
    jobs = dict((log, job) for job, log in submitted(text))
    failed = [log for log in jobs if "rule_simulate_impact" in log]
    assert len(failed) == 1 and Path(failed[0]).is_file()
    error = text[text.index("Error in rule simulate_impact"):]
    assert failed[0] in error and "FAILED" in error, error[:2000]
    assert "config key 'time.end' = -1.0 is not allowed" in (results / "logs" / "simulate_impact" /
                                                            "S1322_H0.3m_dx25mm.log").read_text()
    assert good.is_file() and not bad_run.exists()  # --keep-going (the profile): the other job ran
