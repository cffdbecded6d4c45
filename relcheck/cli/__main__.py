"""``python -m relcheck.cli``: the command line (:func:`relcheck.cli.main.main`)."""
from .main import main

raise SystemExit(main())
