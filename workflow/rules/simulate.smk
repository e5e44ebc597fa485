# Case preparation and the SPH runs.


rule prepare_case:
    message:
        "Case {wildcards.case} at dx = {wildcards.dx}"
    input:
        case=lambda w: config["cases"][w.case],
    output:
        "results/cases/{case}/dx{dx}.yaml",
    params:
        spacing=lambda w: SPACING[w.dx],
    log:
        "logs/prepare_case/{case}_dx{dx}.log",
    benchmark:
        "benchmarks/prepare_case/{case}_dx{dx}.tsv"
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/prepare_case.py"


rule simulate:
    message:
        "SPH run {wildcards.case} at dx = {wildcards.dx}"
    input:
        "results/cases/{case}/dx{dx}.yaml",
    output:
        "results/runs/{case}/dx{dx}.nc",
    log:
        "logs/simulate/{case}_dx{dx}.log",
    benchmark:
        "benchmarks/simulate/{case}_dx{dx}.tsv"
    threads: config["threads"]
    resources:
        mem_mb=config["mem_mb"],
        runtime=config["runtime"],
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/simulate.py"
