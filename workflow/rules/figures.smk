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
        figure="displacement_histories|force_histories|peaks|energy_budget|convergence",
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
