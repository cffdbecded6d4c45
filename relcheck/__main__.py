"""``python -m relcheck``: the command line (:func:`relcheck.cli.main.main`)."""
from .cli.main import main

raise SystemExit(main())
