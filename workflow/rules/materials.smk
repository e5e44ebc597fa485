# Material-point responses of the configured materials.


rule plot_materials:
    message:
        "Material-point responses of {input}"
    input:
        config["materials_file"],
    output:
        png=report("results/figures/materials.png", caption="../report/materials.rst", category="Materials"),
        pdf="results/figures/materials.pdf",
    log:
        "logs/plot_materials.log",
    benchmark:
        "benchmarks/plot_materials/plot_materials.tsv"
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/sphrc.yaml"
    script:
        "../scripts/plot_materials.py"
