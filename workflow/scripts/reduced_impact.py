"""The 2DOF run of one study run's impact case (same specimen, materials and drop)."""

import sys

from sphrc.output import provenance, write_netcdf
from sphrc.reduced import run_case

sys.stderr = open(snakemake.log[0], "w")
case = snakemake.params.case
ds = run_case(case)
ds.attrs.update(provenance(case, title=f"sphrc 2DOF model: {case['name']}"),
                specimen=snakemake.wildcards.specimen, drop_height_m=case["drop_height"])
write_netcdf(ds, snakemake.output[0])
