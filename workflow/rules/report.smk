# Figures of the runs against their reference answers.


rule plot_case:
    message:
        "Figures of {wildcards.case}"
    input:
        case=lambda w: config["cases"][w.case],
        runs=case_runs,
    output:
        png=report("results/figures/{case}.png", caption="../report/case.rst", category="Runs"),
        pdf="results/figures/{case}.pdf",
    log:
        "logs/plot_case/{case}.log",
    benchmark:
        "benchmarks/plot_case/{case}.tsv"
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_case.py"
