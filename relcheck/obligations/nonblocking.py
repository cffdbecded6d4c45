"""ctrl.nonblocking (Sec. 4, the key idea): every reachable controller state has a
candidate and an input enabled for all its candidates (docs/semantics.md §4.3, §5.3)."""
from __future__ import annotations

from .result import HOLDS, VIOLATED, Counterexample, Result, Timer


def ctrl_nonblocking(ctx, K) -> Result:
    """Sec. 4: every reachable controller state has an input enabled for all its
    candidates (∃û_C ∀x̂_C ∈ bold-x̂_C: r̂_C(x̂_C, û_C) ≠ ∅), and a non-empty candidate set."""
    with Timer() as tm:
        bad = [q for q in range(len(K.states)) if K.choice.get(q) is None]
    cex = None
    if bad:
        q = bad[0]
        cands = K.states[q][0]
        per = {str(i): [str(v) for v in sorted(map(int, K._enabled[i].nonzero()[0]))] for i in sorted(cands)}
        cex = Counterexample({"state": q, "candidates": K.candidates_of(q), "enabled_inputs_per_candidate": per,
                              "trace": K.trace(q), "blocking_states": bad},
                             f"controller state {q} blocks: " + ("it has no candidate" if not cands else
                             f"no input is enabled for all its {len(cands)} candidates") +
                             f" ({len(bad)} blocking state(s))", replayed=True)
    return Result("ctrl.nonblocking", "Sec. 4 (the key idea)", "", VIOLATED if cex else HOLDS, tm.seconds, 0,
                  "exact", "finite, over the reachable controller", cex)
