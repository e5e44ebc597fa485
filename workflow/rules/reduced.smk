# The 2DOF model beside the SPH runs: one run per specimen and drop height, the study's 2DOF
# netCDF, and a design chart per specimen.


rule reduced_impact:
    message:
        "2DOF run {wildcards.specimen} H = {wildcards.height}"
    input:
        specimen=lambda w: SPECIMENS[w.specimen],
        materials=config["materials_file"],
    output:
        f"{RESULTS}/reduced/{{specimen}}/H{{height}}.nc",
    params:
        case=lambda w: {**impact_case(w.specimen, w.height, next(iter(SPACINGS))), "reduced": STUDY["reduced"]},
    log:
        f"{RESULTS}/logs/reduced_impact/{{specimen}}_H{{height}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/reduced_impact/{{specimen}}_H{{height}}.tsv"
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/reduced_impact.py"


rule aggregate_reduced:
    message:
        "Study 2DOF results of {} runs".format(len(SPECIMENS) * len(HEIGHTS))
    input:
        expand(f"{RESULTS}/reduced/{{specimen}}/H{{height}}.nc", specimen=list(SPECIMENS), height=list(HEIGHTS)),
    output:
        f"{RESULTS}/study/reduced.nc",
    log:
        f"{RESULTS}/logs/aggregate_reduced.log",
    benchmark:
        f"{RESULTS}/benchmarks/aggregate_reduced.tsv"
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/aggregate_reduced.py"


rule design_chart:
    message:
        "2DOF design chart of {wildcards.specimen}"
    input:
        specimen=lambda w: SPECIMENS[w.specimen],
        materials=config["materials_file"],
        study=f"{RESULTS}/study/histories.nc",
        measurements=EXPERIMENTS["measurements"],
    output:
        sweep=f"{RESULTS}/design/{{specimen}}.nc",
        png=report(f"{RESULTS}/figures/design/{{specimen}}.png", caption="../report/design.rst",
                   category="Design charts"),
        pdf=f"{RESULTS}/figures/design/{{specimen}}.pdf",
    params:
        chart=config["design_chart"],
        options=STUDY["reduced"],
    log:
        f"{RESULTS}/logs/design_chart/{{specimen}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/design_chart/{{specimen}}.tsv"
    threads: config["threads"]
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/design_chart.py"
