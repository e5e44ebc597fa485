# The drop-weight runs: specimen particles -> run case -> SPH run (one job per run).


rule generate_specimen:
    message:
        "Particles of specimen {wildcards.specimen} at dx = {wildcards.dx}"
    input:
        specimen=lambda w: SPECIMENS[w.specimen],
        materials=config["materials_file"],
    output:
        particles=PARTICLES,
        png=report(f"{RESULTS}/figures/specimens/{{specimen}}_dx{{dx}}.png", caption="../report/specimen.rst",
                   category="Specimens", subcategory="{specimen}"),
    params:
        spacing=lambda w: SPACINGS[w.dx],
        model=STUDY["model"],
        h_ratio=STUDY["solver"].get("smoothing_length_ratio", schema_default("case", "solver.smoothing_length_ratio")),
    log:
        f"{RESULTS}/logs/generate_specimen/{{specimen}}_dx{{dx}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/generate_specimen/{{specimen}}_dx{{dx}}.tsv"
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/generate_specimen.py"


rule prepare_impact:
    message:
        "Case of run {wildcards.specimen} H = {wildcards.height}, dx = {wildcards.dx}"
    input:
        specimen=lambda w: SPECIMENS[w.specimen],
        materials=config["materials_file"],
        particles=PARTICLES,
    output:
        f"{RESULTS}/cases/{{specimen}}/H{{height}}_dx{{dx}}.yaml",
    params:
        # from the wildcards, not from `input`: Snakemake's params trigger ignores params
        # derived from input, and a study edit (end time, solver) must re-run the case
        case=lambda w: impact_case(w.specimen, w.height, w.dx, PARTICLES.format(specimen=w.specimen, dx=w.dx)),
    log:
        f"{RESULTS}/logs/prepare_impact/{{specimen}}_H{{height}}_dx{{dx}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/prepare_impact/{{specimen}}_H{{height}}_dx{{dx}}.tsv"
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/prepare_impact.py"


rule simulate_impact:
    message:
        "SPH run {wildcards.specimen} H = {wildcards.height}, dx = {wildcards.dx}"
    input:
        case=f"{RESULTS}/cases/{{specimen}}/H{{height}}_dx{{dx}}.yaml",
        particles=PARTICLES,
    output:
        f"{RESULTS}/runs/{{specimen}}/H{{height}}_dx{{dx}}.nc",
    params:
        checkpoint_minutes=config["checkpoint_minutes"],
    log:
        f"{RESULTS}/logs/simulate_impact/{{specimen}}_H{{height}}_dx{{dx}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/simulate_impact/{{specimen}}_H{{height}}_dx{{dx}}.tsv"
    threads: config["threads"]
    resources:
        mem_mb=run_mem_mb,
        runtime=run_runtime,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/simulate.py"
