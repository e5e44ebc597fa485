"""Write the case file of one run: the configured case at the run's particle spacing."""

import sys

import yaml

from sphrc.config import load_case

sys.stderr = open(snakemake.log[0], "w")
case = load_case(snakemake.input.case)
case["geometry"]["spacing"] = float(snakemake.params.spacing)
load_case(case)  # the new spacing must fit the geometry too
with open(snakemake.output[0], "w") as fh:
    yaml.safe_dump(case, fh, sort_keys=False)
