"""Where independent work runs: the executor interface (serial, a fork pool) and the Dask
executor (docs/distributed.md).  Below every layer that submits work (smt, obligations,
io's figure worker, pipeline); it imports model/ only."""
