"""Versions and job timing recorded with the results."""
from __future__ import annotations

import importlib.metadata
import platform
import time

from .freefem import direct_solver
from .freefem import version as freefem_version

PACKAGES = ("numpy", "pandas", "scipy", "gmsh", "meshio", "pint", "snakemake", "matplotlib", "pyvista", "jsonschema",
            "SurfaceTopography")


def versions() -> dict:
    out = {"python": platform.python_version(), "freefem": freefem_version(), "direct_solver": direct_solver()}
    for package in PACKAGES:
        try:
            out[package] = importlib.metadata.version(package)
        except importlib.metadata.PackageNotFoundError:
            out[package] = None
    return out


def process_age() -> float:
    """Seconds since this process started (Python start-up and imports included)."""
    import psutil

    return time.time() - psutil.Process().create_time()
