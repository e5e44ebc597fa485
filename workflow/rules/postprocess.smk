# Per-run measurements on the common time grid, and the study's aggregated netCDF.


rule postprocess_run:
    message:
        "Measurements of run {wildcards.specimen} H = {wildcards.height}, dx = {wildcards.dx}"
    input:
        f"{RESULTS}/runs/{{specimen}}/H{{height}}_dx{{dx}}.nc",
    output:
        f"{RESULTS}/postprocessed/{{specimen}}/H{{height}}_dx{{dx}}.nc",
    params:
        end=STUDY["end_time"],
        interval=STUDY["output_interval"],
        residual_window=STUDY["residual_window"],
        measurement=STUDY["measurement"],
    log:
        f"{RESULTS}/logs/postprocess_run/{{specimen}}_H{{height}}_dx{{dx}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/postprocess_run/{{specimen}}_H{{height}}_dx{{dx}}.tsv"
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/postprocess_run.py"


rule aggregate_study:
    message:
        "Study histories of {} runs".format(len(RUNS))
    input:
        run_files(f"{RESULTS}/postprocessed/{{specimen}}/H{{height}}_dx{{dx}}.nc"),
    output:
        f"{RESULTS}/study/histories.nc",
    params:
        study=STUDY,
    log:
        f"{RESULTS}/logs/aggregate_study.log",
    benchmark:
        f"{RESULTS}/benchmarks/aggregate_study.tsv"
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/aggregate_study.py"
