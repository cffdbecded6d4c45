"""Output directories: ``--out`` is created by relcheck and refused when foreign."""
from __future__ import annotations

from pathlib import Path

from ..model.errors import UsageError


def prepare_out(path, force: bool) -> Path:
    """Create DIR; refuse a non-empty directory relcheck did not create unless --force."""
    d = Path(path)
    if d.exists() and not d.is_dir():
        raise UsageError(f"--out {path}: exists and is not a directory")
    if d.exists() and any(d.iterdir()) and not (d / ".relcheck").exists() and not force:
        raise UsageError(f"--out {path}: directory is not empty and was not created by relcheck; "
                         "use --force to write into it")
    d.mkdir(parents=True, exist_ok=True)
    (d / ".relcheck").write_text("written by relcheck\n", encoding="utf-8")
    return d
