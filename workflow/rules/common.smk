# Shared helpers: config validation (before any job runs), run naming and resource estimates.

from pathlib import Path

from sphrc.config import ConfigError, load_yaml, schema_default, validate
from sphrc.impact import load_impact_case
from sphrc.study import estimate_cost, label, load_histories, load_measurements, measured, run_case

validate(config, load_yaml(workflow.source_path("../schemas/config.schema.yaml")))
STUDY = config["study"]
RESULTS = config["results_dir"]
SPECIMENS = {name: f"{config['specimen_dir']}/{name}.yaml" for name in STUDY["specimens"]}
HEIGHTS = {label(h, "m"): h for h in STUDY["drop_heights"]}
SPACINGS = {label(dx, "mm"): dx for dx in STUDY["spacings"]}
EXPERIMENTS = {key: config["experiments"].get(key, f"resources/experiments/{key}.csv")
               for key in ("measurements", "histories")}
PARTICLES = f"{RESULTS}/specimens/{{specimen}}/dx{{dx}}.nc"  # a specimen's particles at one spacing
VERIFICATION = config["verification"]
VERIFICATION_CASES = VERIFICATION["cases"] if VERIFICATION["enabled"] else {}
VERIFICATION_SPACING = {label(dx, "mm"): dx for dx in VERIFICATION["spacings"]}

if config.get("sensitivity_base") and config["sensitivity_base"] not in SPECIMENS:
    raise ConfigError(f"config key 'sensitivity_base' = {config['sensitivity_base']!r} is not allowed: "
                      f"must be one of study.specimens {list(SPECIMENS)}")
for name, path in SPECIMENS.items():
    if not Path(path).is_file():
        raise ConfigError(f"config key 'study.specimens' = {name!r} is not allowed: no file {path} "
                          f"(specimen_dir = {config['specimen_dir']!r})")
if not Path(config["materials_file"]).is_file():
    raise ConfigError(f"config key 'materials_file' = {config['materials_file']!r} is not allowed: no such file")
MATERIALS = load_yaml(config["materials_file"])["materials"]
for key, path in EXPERIMENTS.items():
    if Path(path).is_file():
        (load_measurements if key == "measurements" else load_histories)(path)
MEASURED = load_measurements(EXPERIMENTS["measurements"]) if Path(EXPERIMENTS["measurements"]).is_file() else None


def run_name(specimen, height, dx):
    return f"{specimen}-H{height}-dx{dx}"


def measured_speed(specimen, height):
    """The measured impact speed of a run (study.impact_speed: measured), else None."""
    if STUDY["impact_speed"] != "measured":
        return None
    speed = measured(MEASURED, specimen, HEIGHTS[height], "impact_speed")[0] if MEASURED is not None else float("nan")
    if not speed == speed:  # NaN: no such row
        raise ConfigError(f"config key 'study.impact_speed' = 'measured' is not allowed for {specimen} at "
                          f"H = {HEIGHTS[height]} m: {EXPERIMENTS['measurements']} has no impact_speed for it")
    return speed


def impact_case(specimen, height, dx, particles=None):
    """The case of one run (see sphrc.study.run_case)."""
    return run_case(STUDY, SPECIMENS[specimen], HEIGHTS[height], SPACINGS[dx], config["materials_file"],
                    run_name(specimen, height, dx), particles, measured_speed(specimen, height))


RUNS = [(s, h, dx) for s in SPECIMENS for h in HEIGHTS for dx in SPACINGS]
COST = {}
for run in RUNS:  # every run's case is checked now, before any job starts
    try:
        COST[run] = estimate_cost(load_impact_case(impact_case(*run)), MATERIALS)
    except ConfigError as err:
        raise ConfigError(f"study run {run_name(*run)} (config key 'study'): {err}") from None


def run_files(pattern):
    return [pattern.format(specimen=s, height=h, dx=dx) for s, h, dx in RUNS]


def run_runtime(wildcards):
    """Minutes a simulation job asks for: particle-steps / throughput, plus 10 min of set-up (numba
    compiles the kernels in a job that finds no cache: up to 5 min seen on a loaded 2-core node)."""
    n, steps = COST[(wildcards.specimen, wildcards.height, wildcards.dx)]
    return int(10 + n * steps / config["throughput"] / 60)


def run_mem_mb(wildcards):
    """MB a simulation job asks for: measured ~300 MB at 8,500 particles; 10 kB per particle
    for neighbours and state, plus the interpreter and numba."""
    n, _ = COST[(wildcards.specimen, wildcards.height, wildcards.dx)]
    return int(600 + n * 0.01)


def published_models():
    """The published model predictions file of the study's experiments, or none."""
    path = config["experiments"].get("published_models")
    return [path] if path else []


def verification_runs(wildcards):
    return expand(f"{RESULTS}/verification/runs/{{case}}/dx{{dx}}.nc", case=wildcards.case, dx=list(VERIFICATION_SPACING))


def study_figures():
    names = ["displacement_histories", "force_histories", "moment_histories", "peaks", "energy_budget"]
    names += [f"damage_{s}" for s in SPECIMENS]
    if len(SPACINGS) > 1:
        names.append("convergence")
    if config.get("sensitivity_base"):
        names.append("sensitivity")
    return (expand(f"{RESULTS}/figures/study/{{name}}.{{ext}}", name=names, ext=["png", "pdf"])
            + expand(f"{RESULTS}/figures/design/{{specimen}}.{{ext}}", specimen=list(SPECIMENS), ext=["png", "pdf"]))


wildcard_constraints:
    specimen="[A-Za-z0-9_-]+",
    height="[0-9.]+m",
    dx="[0-9.]+mm",
