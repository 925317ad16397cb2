# The workflow's own Snakemake settings, read by every run from this folder (Snakemake looks
# for profiles/default beside the Snakefile; `--workflow-profile none` turns it off).
#
# Run jobs in threads of Snakemake's main process, as Snakemake does on a cluster anyway:
# a `run:` job spawned as a process of its own reads the whole workflow again first, about
# 2.5 s a job (the quick DAG, measured: 186 s of wall time with spawned jobs, 121 s in
# threads, the same results). dempipe.joblog keeps the jobs' logs apart by thread.
force-use-threads: true
