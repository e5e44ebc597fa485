# Cluster execution through snakemake-executor-plugin-slurm (pip install -e ".[slurm]").
# Each rule's resources (mem_mb, runtime in minutes) and threads become the job's request;
# set the account and partition for your site below or with --default-resources.
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
default-resources:
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
