"""``relcheck export-c CONTROLLER.json --out DIR``: the C99 export of a saved deployed
controller (docs/deployment.md §4)."""
from __future__ import annotations

import json
from pathlib import Path

from ..model.errors import DesignFileError

MAX_BYTES = 64 * 2 ** 20


def run(args) -> int:
    from ..io.c_export import write_deployed
    from ..io.outdir import prepare_out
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
    from ..io.c_export import footprint
    footprint(D)                 # refuse what C cannot hold before anything is written
    out = prepare_out(args.out, args.force)
    paths = write_deployed(D, out)
    print(f"deployed controller: {D.n_states} states, verdict {D.verdict or 'unknown'}; wrote "
          + ", ".join(str(p) for p in paths))
    return 0
