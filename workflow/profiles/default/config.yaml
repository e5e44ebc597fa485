# Local execution on all cores; one simulation at a time uses config `threads` cores.
cores: all
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
