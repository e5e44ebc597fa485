# Reduced-resolution study for CI: `snakemake --profile workflow/profiles/ci`.
configfile: config/ci.yaml
cores: 2
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
