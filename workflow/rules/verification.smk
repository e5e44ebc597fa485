# Verification cases against analytic answers (config key `verification`): case preparation at
# each spacing, the SPH runs and their figures.


rule prepare_case:
    message:
        "Verification case {wildcards.case} at dx = {wildcards.dx}"
    input:
        case=lambda w: VERIFICATION_CASES[w.case],
    output:
        f"{RESULTS}/verification/cases/{{case}}/dx{{dx}}.yaml",
    params:
        spacing=lambda w: VERIFICATION_SPACING[w.dx],
    log:
        f"{RESULTS}/logs/prepare_case/{{case}}_dx{{dx}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/prepare_case/{{case}}_dx{{dx}}.tsv"
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/prepare_case.py"


rule simulate_case:
    message:
        "SPH run of verification case {wildcards.case} at dx = {wildcards.dx}"
    input:
        f"{RESULTS}/verification/cases/{{case}}/dx{{dx}}.yaml",
    output:
        f"{RESULTS}/verification/runs/{{case}}/dx{{dx}}.nc",
    log:
        f"{RESULTS}/logs/simulate_case/{{case}}_dx{{dx}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate_case/{{case}}_dx{{dx}}.tsv"
    threads: config["threads"]
    resources:
        mem_mb=2000,
        runtime=30,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/simulate.py"


rule plot_case:
    message:
        "Figures of verification case {wildcards.case}"
    input:
        case=lambda w: VERIFICATION_CASES[w.case],
        runs=verification_runs,
    output:
        png=report(f"{RESULTS}/figures/verification/{{case}}.png", caption="../report/case.rst", category="Verification"),
        pdf=f"{RESULTS}/figures/verification/{{case}}.pdf",
    log:
        f"{RESULTS}/logs/plot_case/{{case}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/plot_case/{{case}}.tsv"
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_case.py"
