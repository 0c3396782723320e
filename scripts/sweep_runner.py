"""Running `pdamp sweep` from the study scripts (validate_olson2003.py, compare_models.py):
serial or under mpirun, as root where CI and these machines run, timing each sweep."""
import os
import subprocess
import time


def run_sweep(pdamp, case_file, output, settings=(), ranks=1):
    """Run `pdamp sweep case_file -o output --set s ...`; returns (wall seconds, command line)."""
    cmd = [pdamp, "sweep", case_file, "--quiet", "-o", output]
    for s in settings:
        cmd += ["--set", s]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks)] + cmd
    # OpenMPI refuses root without these; oversubscribe lets N exceed the cores.
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    start = time.time()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL)
    return time.time() - start, " ".join(cmd)
