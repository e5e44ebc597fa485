# Figures of the study, compared with the experiment where measured values exist.


rule plot_study:
    message:
        "Study figure {wildcards.figure}"
    input:
        study=f"{RESULTS}/study/histories.nc",
        reduced=f"{RESULTS}/study/reduced.nc",
        measurements=EXPERIMENTS["measurements"],
        histories=EXPERIMENTS["histories"],
    output:
        png=report(f"{RESULTS}/figures/study/{{figure}}.png", caption="../report/study.rst", category="Study"),
        pdf=f"{RESULTS}/figures/study/{{figure}}.pdf",
    wildcard_constraints:
        figure="displacement_histories|force_histories|moment_histories|peaks|energy_budget|convergence",
    log:
        f"{RESULTS}/logs/plot_study/{{figure}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/plot_study/{{figure}}.tsv"
    resources:
        mem_mb=1500,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_study.py"


rule plot_damage:
    message:
        "Damage side views of {wildcards.specimen}"
    input:
        lambda w: [f"{RESULTS}/runs/{w.specimen}/H{h}_dx{label(min(SPACINGS.values()), 'mm')}.nc" for h in HEIGHTS],
    output:
        png=report(f"{RESULTS}/figures/study/damage_{{specimen}}.png", caption="../report/damage.rst",
                   category="Study", subcategory="Damage"),
        pdf=f"{RESULTS}/figures/study/damage_{{specimen}}.pdf",
    log:
        f"{RESULTS}/logs/plot_damage/{{specimen}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/plot_damage/{{specimen}}.tsv"
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_damage.py"


rule plot_sensitivity:
    message:
        "Sensitivity figure against {}".format(config.get("sensitivity_base"))
    input:
        f"{RESULTS}/study/histories.nc",
    output:
        png=report(f"{RESULTS}/figures/study/sensitivity.png", caption="../report/sensitivity.rst", category="Study"),
        pdf=f"{RESULTS}/figures/study/sensitivity.pdf",
    params:
        base=config.get("sensitivity_base"),
    log:
        f"{RESULTS}/logs/plot_sensitivity.log",
    benchmark:
        f"{RESULTS}/benchmarks/plot_sensitivity.tsv"
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_sensitivity.py"
