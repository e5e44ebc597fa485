# Shared helpers: config validation (before any job runs) and run naming.

from sphrc.config import load_yaml, validate

validate(config, load_yaml(workflow.source_path("../schemas/config.schema.yaml")))


def spacing_label(dx):
    """Spacing in mm as a file-name label, e.g. 0.0025 -> '2.5mm'."""
    return f"{dx * 1e3:g}mm"


SPACING = {spacing_label(dx): dx for dx in config["spacings"]}


def case_runs(wildcards):
    return expand("results/runs/{case}/dx{dx}.nc", case=wildcards.case, dx=list(SPACING))
