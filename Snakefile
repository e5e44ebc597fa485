# sphrc study workflow: case preparation -> SPH runs -> figures.
# Run with `snakemake --profile workflow/profiles/default` (see README).


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        expand("results/figures/{case}.png", case=list(config["cases"])),
    default_target: True
