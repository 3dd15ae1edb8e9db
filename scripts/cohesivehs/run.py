"""Running OpenFOAM applications on a case, each with its log.<name>."""
import os
import subprocess
import threading


def check_exit(app, returncode, directory, log):
    """Raise with the log's tail when an application failed."""
    if returncode != 0:
        with open(log) as fh:
            tail = "".join(fh.readlines()[-30:])
        raise RuntimeError("%s failed (exit %d) in %s:\n%s"
                           % (app, returncode, directory, tail))


def run_application(directory, command, name=None, timeout=600):
    """Run ``command`` (an application and its options; -case ``directory``
    is added) with its output in ``directory``/log.<name> (name: the
    application's); killed after ``timeout`` s. Returns its peak resident
    memory [MB] (os.wait4's own rusage of the child); RuntimeError with the
    log's tail when it fails. Needs the OpenFOAM environment (source
    scripts/env.sh)."""
    name = name or command[0]
    log = os.path.join(directory, "log." + name)
    with open(log, "w") as fh:
        proc = subprocess.Popen(command + ["-case", directory], stdout=fh,
                                stderr=subprocess.STDOUT)
        timer = threading.Timer(timeout, proc.kill)
        timer.start()
        _, status, usage = os.wait4(proc.pid, 0)
        timer.cancel()
        proc.returncode = os.waitstatus_to_exitcode(status)
    check_exit(name, proc.returncode, directory, log)
    return usage.ru_maxrss / 1024.0


def mpirun(ranks):
    """The mpirun command line for ``ranks`` processes (oversubscribing a
    machine of fewer cores is allowed)."""
    return ["mpirun", "--oversubscribe", "-np", str(ranks)]
