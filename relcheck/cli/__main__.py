"""``python -m relcheck.cli``: the command line (:func:`relcheck.cli.main.main`)."""
import os
import signal


def _interrupted_early(signum, frame):      # Ctrl-C before main() took over: no traceback
    os.write(2, b"relcheck: interrupted\n")
    os._exit(130)


if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:    # a background job keeps ignoring it
    signal.signal(signal.SIGINT, _interrupted_early)
from .main import main  # noqa: E402  (after the handler, on purpose)

raise SystemExit(main())
