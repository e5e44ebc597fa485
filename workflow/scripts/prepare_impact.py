"""Write the case file of one drop-weight run (validated again by the package). Its file paths
are written relative to the case file's directory, where `sphrc run` reads them from."""

import os
import sys

import yaml

from sphrc.impact import PATH_KEYS, load_impact_case

sys.stderr = open(snakemake.log[0], "w")
case = dict(snakemake.params.case)
load_impact_case(case)  # paths relative to the working directory here
here = os.path.dirname(snakemake.output[0])
case.update({key: os.path.relpath(case[key], here) for key in PATH_KEYS if key in case})
with open(snakemake.output[0], "w") as fh:
    yaml.safe_dump(case, fh, sort_keys=False)
