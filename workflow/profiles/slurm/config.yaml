# Cluster execution through snakemake-executor-plugin-slurm (pip install -e ".[slurm]"):
#   snakemake --profile workflow/profiles/slurm --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
# Each rule's threads, mem_mb and runtime (minutes) become the job's --cpus-per-task, --mem and
# --time. A simulation that reaches its time limit gets SIGTERM, writes a checkpoint and exits;
# the retry below resubmits it and it resumes from that checkpoint. workflow/profiles/slurm-local
# is this profile for the local test cluster (workflow/slurm/local-cluster.sh): it differs only in
# the account and partition (tests/test_slurm.py checks that).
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
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
