# The 1.2 m resolution ladder of config/convergence.yaml with the rotating crack frame
# (resources/materials_rotating.yaml), one thread per run. Give it on top of the convergence
# config: `make convergence-rotating`, i.e. `snakemake --profile workflow/profiles/default
# --configfile config/config.yaml config/convergence.yaml config/convergence_rotating.yaml
# --config threads=1`. The 12.5 and 10 mm rungs take about 20 and 70 minutes of one core.
study:
  name: "Resolution ladder with rotating cracks, 1.2 m (S1616, S1322)"
materials_file: resources/materials_rotating.yaml
results_dir: results/convergence_rotating
