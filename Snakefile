# sphrc study workflow: specimen particles -> SPH drop-weight runs -> per-run measurements ->
# aggregated netCDF -> figures and summary against the experiment; verification cases and
# material-point responses beside it. Run with `snakemake --profile workflow/profiles/default`
# (see README); the CI study with `--profile workflow/profiles/ci`.


configfile: "config/config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/impacts.smk"
include: "workflow/rules/postprocess.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/reduced.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/verification.smk"
include: "workflow/rules/materials.smk"


rule all:
    input:
        study_figures(),
        f"{RESULTS}/report/summary.csv",
        f"{RESULTS}/report/summary.md",
        f"{RESULTS}/report/comparison.md",
        expand(f"{RESULTS}/figures/verification/{{case}}.png", case=list(VERIFICATION_CASES)),
        f"{RESULTS}/figures/materials.png",
    default_target: True
