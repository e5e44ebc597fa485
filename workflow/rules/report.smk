# The summary table of every run against the experiment (CSV and Markdown).


rule summarise_study:
    message:
        "Summary of the study against the experiment"
    input:
        study="results/study/histories.nc",
        measurements=EXPERIMENTS["measurements"],
    output:
        csv=report("results/report/summary.csv", caption="../report/summary.rst", category="Summary"),
        md="results/report/summary.md",
    params:
        title=STUDY["name"],
    log:
        "logs/summarise_study.log",
    benchmark:
        "benchmarks/summarise_study.tsv"
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/summarise_study.py"
