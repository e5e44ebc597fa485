# workflow/profiles/slurm for the single-node test cluster of workflow/slurm/local-cluster.sh
# (account and partition as that script creates them); everything else is the same.
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
retries: 2
keep-going: true
show-failed-logs: true
printshellcmds: true
# keep every job's SLURM log, not only failed ones (the plugin removes those older than 10 days)
slurm-keep-successful-logs: true
default-resources:
  slurm_account: "sphrc"
  slurm_partition: "local"
# a one-node cluster answers at once: first status check after 5 s instead of the plugin's 40 s
slurm-init-seconds-before-status-checks: 5
