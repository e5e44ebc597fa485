# Material-point responses of the configured materials.


rule plot_materials:
    message:
        "Material-point responses of {input}"
    input:
        config["materials_file"],
    output:
        png=report(f"{RESULTS}/figures/materials.png", caption="../report/materials.rst", category="Materials"),
        pdf=f"{RESULTS}/figures/materials.pdf",
    log:
        f"{RESULTS}/logs/plot_materials.log",
    benchmark:
        f"{RESULTS}/benchmarks/plot_materials/plot_materials.tsv"
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_materials.py"
