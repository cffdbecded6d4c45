"""What the benchmarks ran on: CPU, cores, memory, load, versions, the relcheck tree."""
from __future__ import annotations

import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _cpuinfo() -> dict:
    out = {}
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return out
    models = [l.split(":", 1)[1].strip() for l in text.splitlines() if l.startswith("model name")]
    out["cpu_model"] = models[0] if models else platform.processor()
    out["logical_cpus_in_cpuinfo"] = len(models)
    for key in ("cpu cores", "siblings", "cpu MHz", "cache size"):
        vals = [l.split(":", 1)[1].strip() for l in text.splitlines() if l.startswith(key)]
        if vals:
            out[key.replace(" ", "_")] = vals[0]
    return out


def _meminfo_gib() -> float | None:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return round(int(line.split()[1]) / 2 ** 20, 1)
    except OSError:
        pass
    return None


def load() -> list[float]:
    try:
        return [float(x) for x in Path("/proc/loadavg").read_text().split()[:3]]
    except OSError:
        return []


def _version(mod: str) -> str | None:
    try:
        m = __import__(mod)
    except Exception:
        return None
    if mod == "z3":
        return m.get_version_string()
    return getattr(m, "__version__", None)


def _git(*args, strip=True) -> str:
    try:
        out = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=20).stdout
        return out.strip() if strip else out
    except Exception:
        return ""


def machine() -> dict:
    info = _cpuinfo()
    info.update({
        "cores_os": os.cpu_count(),
        "cores_usable": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count(),
        "memory_gib": _meminfo_gib(),
        "platform": platform.platform(),
        "python": sys.version.split()[0],
        "python_executable": sys.executable,
        "z3": _version("z3"), "numpy": _version("numpy"), "scipy": _version("scipy"),
        "matplotlib": _version("matplotlib"), "relcheck": _version("relcheck"),
    })
    return info


def tree() -> dict:
    status = _git("status", "--porcelain", "--", "relcheck", strip=False)   # "XY path": the columns matter
    return {"commit": _git("rev-parse", "HEAD"), "branch": _git("rev-parse", "--abbrev-ref", "HEAD"),
            "relcheck_changes_not_committed": [l[3:] for l in status.splitlines() if l.strip()]}
