# Snakemake (8 or later) profile for a SLURM cluster, through snakemake-executor-plugin-slurm.
#   .venv/bin/snakemake --profile profiles/slurm --configfile config/paper.yaml
# What a user edits: slurm_account and slurm_partition below (sacctmgr show assoc user=$USER;
# sinfo -s), and the runtime / memory if their passes are bigger. The values here are the ones
# of the local test cluster (scripts/slurm/start.sh).
executor: slurm
jobs: 100
# Job states from squeue (finished jobs stay listed for MinJobAge, 300 s by default; the
# plugin checks): sacct reports a cancelled job as "CANCELLED by <uid>", which the plugin
# (2.8) does not count as failed, so it waited for a scancel'd job for ever (seen here).
# The cluster still needs accounting for the plugin to start (it asks sacct at start-up).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 2
# Keep the job logs: when the plugin (2.8) tidies its log folder it removes empty folders, and
# a queued job whose log folder is gone fails at launch (WTERMSIG 53, seen here).
slurm-keep-successful-logs: true
# Shared file systems lag; a job killed by the scheduler (time limit, scancel) is retried
# once, then the run stops; rerunning resumes: finished jobs are not redone, and a killed
# job's outputs are incomplete and so removed (rerun-incomplete).
latency-wait: 60
restart-times: 1
rerun-incomplete: true

default-resources:
  slurm_account: "dempipe"        # EDIT: your account
  slurm_partition: "debug"        # EDIT: your partition
  runtime: 60                     # minutes per job
  mem_mb: 1000
  tasks: 1

set-resources:
  # LIGGGHTS on N MPI ranks, started by `srun --mpi=pmix` (dempipe.runner.MPI_LAUNCHERS; the
  # resource is not called `mpi`, which Snakemake treats specially and which kept grouped jobs
  # from being submitted):
  # mpirun cannot find the allocation inside a Snakemake job step, and a bare single-rank
  # LIGGGHTS there stops in MPI_Init. One core per rank (the rules' threads).
  run_pass:
    mpi_launcher: "srun"
    tasks: 2
    mem_mb: 2000
  fill_bin:
    mpi_launcher: "srun"
    mem_mb: 2000
  densify_bin:
    mpi_launcher: "srun"
    mem_mb: 2000
  # YADE runs are single tasks (engines.yade_threads threads).
  run_triaxial:
    tasks: 1
  run_shear_box:
    tasks: 1
  run_liggghts_shear_box:
    mpi_launcher: "srun"
    tasks: 1
  run_liggghts_cell:
    mpi_launcher: "srun"
    tasks: 1
  run_liggghts_triaxial:
    mpi_launcher: "srun"
    tasks: 1

# Each engine job renders its own input first. On SLURM a bed's fill and correction go as
# one job, and a pass with its draft read-back; each figure is a job of its own (merging
# unconnected jobs with group-components makes the plugin ask for one node per part). The
# bookkeeping rules of the calibration loop and the tables are `localrules` (Snakefile):
# seconds of Python on the submitting host rather than a queue wait between engine jobs.
groups:
  fill_bin: bed
  densify_bin: bed
  run_pass: pass
  pass_draft: pass
  sweep_mesh: mesh
  figure_tool_mesh: mesh

# Several nodes (not tried here: one machine): passes scale out as separate jobs, one per
# condition and replicate, so more nodes mean more passes at once. A pass larger than a node
# asks for `tasks` above one node's cores and SLURM spreads the ranks (srun places them). The
# results folder must be on a file system every node sees (NFS, Lustre, BeeGFS): Snakemake,
# the job steps and LIGGGHTS's restart files all read and write it; raise latency-wait if the
# file system is slow to show new files.
