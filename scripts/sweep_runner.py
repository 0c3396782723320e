"""Running `pdamp sweep` from the study scripts (validate_olson2003.py, compare_models.py):
serial or under mpirun, as root where CI and these machines run, timing each sweep."""
import os
import subprocess
import time


# OpenMPI refuses root without these; oversubscribe lets N exceed the cores.
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")


def mpi_command(cmd, ranks):
    """cmd under mpirun -np ranks (as it is for one rank); run it with env=MPI_ENV."""
    return ["mpirun", "-np", str(ranks)] + cmd if ranks > 1 else cmd


def run_sweep(pdamp, case_file, output, settings=(), ranks=1, options=()):
    """Run `pdamp sweep case_file -o output [options] --set s ...`; returns (wall seconds, command line)."""
    cmd = [pdamp, "sweep", case_file, "--quiet", "-o", output] + list(options)
    for s in settings:
        cmd += ["--set", s]
    cmd = mpi_command(cmd, ranks)
    start = time.time()
    subprocess.run(cmd, check=True, env=MPI_ENV, stdout=subprocess.DEVNULL)
    return time.time() - start, " ".join(cmd)
