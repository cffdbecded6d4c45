"""Regenerate the committed certificates under proofs/ (``python -m relcheck.proofs``).

For each shipped design it runs the certify pipeline and writes report.md, report.json,
smt2/, controller.json, sc.json and figures/ into ``proofs/<design>/``.  The test
tests/test_proofs.py regenerates the paper's certificate and checks that its verdicts and
sizes match what is committed, so proofs/ cannot go stale.
"""
from __future__ import annotations

import argparse
import shutil
import sys
from pathlib import Path

DESIGNS = ("mizoguchi-ushio-2016", "quantized-inputs", "dcdc-boost", "dcdc-boost-networked")


def regenerate(name: str, root: Path, jobs: int = 1, progress=None):
    """Certify the shipped design ``name`` with its queries kept and rewrite ``root/name``."""
    from .pipeline.certify import certify
    from .io.loader import load_design
    from .obligations.context import Options
    from .io.report import write_certification
    out = root / name
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    cert = certify(load_design(name), Options(keep_smt2=True), progress=progress, jobs=jobs)
    write_certification(cert, out)
    _compress_large(out)
    return cert


LARGE = 4 * 2 ** 20       # bytes: a larger JSON file is committed gzipped


def _compress_large(out: Path) -> None:
    """Replace each JSON file over :data:`LARGE` bytes by its gzip (``NAME.json.gz``, no
    timestamp, so an unchanged file gives the same bytes): ``dcdc-boost``'s Ŝ_C is 214,445
    states, about 26 MB as text.  ``gzip -dk`` restores the file as certify wrote it."""
    import gzip
    for f in sorted(out.glob("*.json")):
        if f.stat().st_size > LARGE:
            with open(f, "rb") as src, open(f.with_name(f.name + ".gz"), "wb") as raw, \
                    gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as dst:
                shutil.copyfileobj(src, dst)
            f.unlink()


def summary(report: dict) -> dict:
    """What must not go stale: the overall verdict, each obligation's verdict, the sizes."""
    return {"verdict": report["verdict"],
            "obligations": {o["id"]: o["verdict"] for o in report["obligations"]},
            "sizes": report["sizes"]}


def main(argv=None) -> int:
    """``python -m relcheck.proofs [--root DIR] [--only NAME …] [--jobs N]``."""
    p = argparse.ArgumentParser(prog="python -m relcheck.proofs", description=__doc__.splitlines()[0])
    p.add_argument("--root", default="proofs", help="the proofs/ directory (default: ./proofs)")
    p.add_argument("--only", nargs="+", choices=DESIGNS)
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    from .pipeline.progress import Progress
    root = Path(args.root)
    for name in args.only or DESIGNS:
        cert = regenerate(name, root, args.jobs, Progress(stage=name) if False else Progress())
        print(f"{name}: {cert.verdict} ({cert.basis}) -> {root / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
