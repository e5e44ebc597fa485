# The summary table of every run against the experiment (CSV and Markdown).


rule summarise_study:
    message:
        "Summary of the study against the experiment"
    input:
        study=f"{RESULTS}/study/histories.nc",
        reduced=f"{RESULTS}/study/reduced.nc",
        measurements=EXPERIMENTS["measurements"],
    output:
        csv=report(f"{RESULTS}/report/summary.csv", caption="../report/summary.rst", category="Summary"),
        md=f"{RESULTS}/report/summary.md",
    params:
        title=STUDY["name"],
    log:
        f"{RESULTS}/logs/summarise_study.log",
    benchmark:
        f"{RESULTS}/benchmarks/summarise_study.tsv"
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/summarise_study.py"


rule compare_with_tests:
    message:
        "Comparison of the study with the measured tests and published models"
    input:
        study=f"{RESULTS}/study/histories.nc",
        reduced=f"{RESULTS}/study/reduced.nc",
        measurements=EXPERIMENTS["measurements"],
        published=published_models(),
    output:
        csv=f"{RESULTS}/report/comparison.csv",
        md=f"{RESULTS}/report/comparison.md",
        png=report(f"{RESULTS}/figures/study/comparison.png", caption="../report/comparison.rst", category="Summary"),
        pdf=f"{RESULTS}/figures/study/comparison.pdf",
    params:
        title=STUDY["name"],
    log:
        f"{RESULTS}/logs/compare_with_tests.log",
    benchmark:
        f"{RESULTS}/benchmarks/compare_with_tests.tsv"
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/compare_with_tests.py"
