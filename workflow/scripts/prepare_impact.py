"""Write the case file of one drop-weight run (validated again by the package)."""

import sys

import yaml

from sphrc.impact import load_impact_case

sys.stderr = open(snakemake.log[0], "w")
case = snakemake.params.case
load_impact_case(case)
with open(snakemake.output[0], "w") as fh:
    yaml.safe_dump(case, fh, sort_keys=False)
