# sphrc study workflow: case preparation -> SPH runs -> figures; material-point responses.
# Run with `snakemake --profile workflow/profiles/default` (see README).


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/materials.smk"


rule all:
    input:
        expand("results/figures/{case}.png", case=list(config["cases"])),
        "results/figures/materials.png",
    default_target: True
