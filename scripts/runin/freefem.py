"""Running FreeFEM: environment, command line, log and wall time, and the project's plugin.

Parameters reach the solver as command-line options (the records of runin.solver_io, which
mirror the scripts' getARGV options) and, for tables, as files whose paths are options
(written by runin.solver_io); nothing is pasted into FreeFEM source.
The solver loads one plugin of this project, freefem/plugins/RuninSolver.cpp (MUMPS
factorisations that keep their analysis, the plastic part of the consistent tangent); it is
compiled with FreeFEM's ff-c++ the first time a run needs it, and again whenever its source
changes.
"""
from __future__ import annotations

import fcntl
import hashlib
import os
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from .provenance import direct_solver
from .solver_io import ContactOptions, EhlOptions, MeshCheckOptions, to_argv

ROOT = Path(__file__).resolve().parents[2]
FREEFEM_DIR = ROOT / "freefem"
FREEFEM_LOADPATH = "/usr/lib/freefem++"
FREEFEM_INCLUDEPATH = "/usr/include/freefem++/idp"


#: FreeFEM wall time [s] and runs of this process so far (jobs that solve many times).
_spent = {"seconds": 0.0, "runs": 0}


def spent() -> dict:
    """{'seconds', 'runs'} of every FreeFEM run of this process so far."""
    return dict(_spent)


class FreeFemError(RuntimeError):
    """A FreeFEM run that failed; the message names its log file."""


def executable() -> str:
    path = shutil.which("FreeFem++")
    if path is None:
        raise FreeFemError("FreeFem++ is not on the PATH (install Debian's freefem++, see README)")
    return path


PLUGIN_SOURCE = FREEFEM_DIR / "plugins" / "RuninSolver.cpp"
PLUGIN_BUILD = FREEFEM_DIR / "plugins" / "build"


def _mumps_library() -> str:
    """Path of the sequential double-precision MUMPS library that FreeFEM's own MUMPS_seq
    plugin links (the plugin must use the same one)."""
    plugin = Path(FREEFEM_LOADPATH) / "MUMPS_seq.so"
    try:
        listing = subprocess.run(["ldd", str(plugin)], capture_output=True, text=True,
                                 stdin=subprocess.DEVNULL, timeout=60).stdout
    except (OSError, subprocess.SubprocessError) as error:
        raise FreeFemError(f"cannot list the libraries of {plugin}: {error}") from error
    found = re.search(r"libdmumps_seq\S*\s+=>\s+(\S+)", listing)
    if found is None:
        raise FreeFemError(f"{plugin} links no libdmumps_seq (install Debian's freefem++, see README)")
    return found.group(1)


def plugin_dir() -> Path:
    """The folder of the compiled plugin (PLUGIN_SOURCE), built first if it is missing or older
    than its source. Concurrent jobs wait for one build (a file lock); the library appears
    complete or not at all."""
    digest = hashlib.sha256(PLUGIN_SOURCE.read_bytes()).hexdigest()
    target, stamp = PLUGIN_BUILD / f"{PLUGIN_SOURCE.stem}.so", PLUGIN_BUILD / f"{PLUGIN_SOURCE.stem}.sha256"

    def current() -> bool:
        return target.exists() and stamp.exists() and stamp.read_text().strip() == digest

    if current():
        return PLUGIN_BUILD
    PLUGIN_BUILD.mkdir(parents=True, exist_ok=True)
    with open(PLUGIN_BUILD / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if current():
            return PLUGIN_BUILD
        compiler = shutil.which("ff-c++")
        if compiler is None:
            raise FreeFemError("ff-c++ is not on the PATH (install Debian's libfreefem++-dev, see README)")
        with tempfile.TemporaryDirectory(dir=PLUGIN_BUILD) as work:
            shutil.copy(PLUGIN_SOURCE, work)
            build = subprocess.run([compiler, PLUGIN_SOURCE.name, _mumps_library()], cwd=work,
                                   capture_output=True, text=True, stdin=subprocess.DEVNULL)
            built = Path(work) / target.name
            if build.returncode != 0 or not built.exists():
                log = PLUGIN_BUILD / "build.log"
                log.write_text(build.stdout + build.stderr)
                raise FreeFemError(f"building {PLUGIN_SOURCE.name} failed (it needs g++ and Debian's "
                                   f"libmumps-headers-dev: scripts/setup_env.sh installs them); log: {log}")
            os.replace(built, target)
        stamp.write_text(digest + "\n")
    return PLUGIN_BUILD


def environment(threads: int = 1) -> dict:
    """FreeFEM's plugin and include paths (Debian's /etc/freefem++.pref points nowhere), with
    the project's plugin folder, and single-threaded BLAS unless asked otherwise, so that
    results do not depend on threads."""
    env = dict(os.environ)
    env["FF_LOADPATH"] = f"{env.get('FF_LOADPATH', FREEFEM_LOADPATH)};{plugin_dir()}"
    env.setdefault("FF_INCLUDEPATH", FREEFEM_INCLUDEPATH)
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        env[var] = str(threads)
    return env


def run(script: str, options: ContactOptions | EhlOptions | MeshCheckOptions, log: Path, threads: int = 1) -> float:
    """Run freefem/<script> with the command line of the options record `options`
    (solver_io.to_argv; a contact or compliance record left at params.idp's direct solver
    runs on this process's, direct_solver()); return the wall time in s.

    Raises FreeFemError naming the log on a non-zero exit status.
    """
    if isinstance(options, ContactOptions) and options.directSolver == ContactOptions.directSolver:
        options = replace(options, directSolver=direct_solver())
    command = [executable(), "-nw", "-v", "0", str(FREEFEM_DIR / script)] + to_argv(options)
    log.parent.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    with open(log, "w") as out:
        out.write(" ".join(command) + "\n")
        out.flush()
        status = subprocess.run(command, stdout=out, stderr=subprocess.STDOUT, cwd=FREEFEM_DIR,
                                env=environment(threads), stdin=subprocess.DEVNULL).returncode
    elapsed = time.perf_counter() - start
    _spent["seconds"] += elapsed
    _spent["runs"] += 1
    text = log.read_text(errors="replace")
    # MUMPS_seq stops a singular factorisation through MPI_ABORT, which exits with status 0.
    if status != 0 or "MPI_ABORT" in text:
        tail = text.strip().splitlines()[-3:]
        raise FreeFemError(f"FreeFEM {script} failed with status {status}; log: {log}\n  " + "\n  ".join(tail))
    return elapsed



