"""``relcheck export-c CONTROLLER.json --out DIR``: the C99 export of a saved deployed
controller (docs/deployment.md §4)."""
from __future__ import annotations

import json
from pathlib import Path

from ..model.errors import DesignFileError

MAX_BYTES = 64 * 2 ** 20


def run(args) -> int:
    """``relcheck export-c``: validate a saved deployed controller
    (:meth:`relcheck.systems.deployed.DeployedController.from_json`) and write its C99 files."""
    from ..io.c_export import footprint, write_deployed
    from ..io.outdir import OutputDir
    from ..systems.deployed import DeployedController
    src = Path(args.controller)
    if not src.is_file():
        raise DesignFileError("", f"{args.controller}: not a file", hint="give DIR/deployed/controller.json of "
                              "`relcheck certify --out DIR`")
    if src.stat().st_size > MAX_BYTES:
        raise DesignFileError("", f"{args.controller}: too large for a deployed controller", expected=f"at most {MAX_BYTES} bytes")
    try:
        data = json.loads(src.read_bytes().decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise DesignFileError("", f"{args.controller}: not JSON ({e})") from None
    except RecursionError:
        raise DesignFileError("", f"{args.controller}: nested too deeply to be a deployed controller") from None
    D = DeployedController.from_json(data, "controller")
    footprint(D)                 # refuse what C cannot hold before anything is written
    # --out is locked, staged and replaced as a whole (relcheck.io.outdir, docs/output.md)
    with OutputDir(args.out, force=args.force, command="export-c", protect=[args.controller]) as od:
        names = [str(Path(args.out) / Path(p).relative_to(od.staging)) for p in write_deployed(D, od.staging)]
        od.commit()
    print(f"deployed controller: {D.n_states} states, verdict {D.verdict or 'unknown'}; wrote " + ", ".join(names))
    return 0
