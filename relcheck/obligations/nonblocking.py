"""ctrl.nonblocking (Sec. 4, the key idea): every reachable controller state has a
candidate and an input enabled for all its candidates (docs/semantics.md §4.3, §5.3), and
the witness of a lost belief game (the construction found no non-blocking controller)."""
from __future__ import annotations

from ..model.numbers import fmt, to_json_number
from .result import HOLDS, VIOLATED, Counterexample, Result, Timer


def enabled_per_candidate(K, cands) -> dict:
    """Û_C(x̂_C) of each candidate (Ŝ_C index → input indices, as strings)."""
    return {str(i): [str(v) for v in sorted(map(int, K._enabled[i].nonzero()[0]))] for i in sorted(cands)}


def blocks(K, cands) -> str | None:
    """The literal statement at one state: None when some input is enabled for every
    candidate (∃û_C ∀x̂_C ∈ bold-x̂_C: r̂_C(x̂_C, û_C) ≠ ∅), else why not."""
    if not cands:
        return "it has no candidate"
    common = None
    for i in cands:
        en = set(map(int, K._enabled[i].nonzero()[0]))
        common = en if common is None else common & en
    return None if common else f"no input is enabled for all its {len(cands)} candidates"


def ctrl_nonblocking(ctx, K) -> Result:
    """Sec. 4: every reachable controller state has an input enabled for all its
    candidates (∃û_C ∀x̂_C ∈ bold-x̂_C: r̂_C(x̂_C, û_C) ≠ ∅), and a non-empty candidate set.
    Checked literally on the reachable controller; whether the belief game found an input
    for every state is the construction's matter (:func:`belief_game_witness`)."""
    with Timer() as tm:
        bad = [(q, w) for q in range(len(K.states)) for w in [blocks(K, K.states[q][0])] if w is not None]
    cex = None
    if bad:
        q, why = bad[0]
        cands = K.states[q][0]
        cex = Counterexample({"state": q, "candidates": K.candidates_of(q),
                              "enabled_inputs_per_candidate": enabled_per_candidate(K, cands),
                              "trace": K.trace(q), "blocking_states": [b for b, _ in bad]},
                             f"controller state {q} blocks: {why} ({len(bad)} blocking state(s))", replayed=True)
    return Result("ctrl.nonblocking", "Sec. 4 (the key idea)", "", VIOLATED if cex else HOLDS, tm.seconds, 0,
                  "exact", "finite, over the reachable controller", cex)


def belief_game_witness(K, limit: int = 200) -> dict | None:
    """None when the belief game is won; otherwise why no controller of this construction
    is non-blocking (docs/semantics.md §4.3): for each initial belief that loses, a path
    (the inputs tried and the measurements) down to a blocking belief, with its candidates
    and their enabled inputs, and the refutation: for every losing belief on the way and
    every input it has, a measurement leading to a belief that lost earlier."""
    if getattr(K, "game_won", True):
        return None
    game = K.game
    k_of = {g: k for k, g in enumerate(K.game_of)}
    inputs = K.sc.inputs
    lab = lambda v: [to_json_number(x) for x in inputs[v]]
    ys = lambda y: [to_json_number(x) for x in y]
    lost = [(y0, g) for y0, g in sorted(game.init_by_y.items()) if g in game.losing]

    def belief(g):
        cands, b = game.keys[g]
        return {"belief": g, "controller_state": k_of.get(g),
                "candidates": [{"mode": d["mode"], "point": d["point"]}
                               for d in (K.cgrid.describe_state(K.sc.states[i]) for i in sorted(cands))],
                "enabled_inputs_per_candidate": {str(i): [lab(v) for v in sorted(map(int, K._enabled[i].nonzero()[0]))]
                                                 for i in sorted(cands)}}
    out = {"lost_at": [], "refutation": []}
    for y0, g in lost:
        path = game.losing_path(g)
        end = path[-1][0]
        steps = [{"belief": a, "controller_state": k_of.get(a), "input": lab(v), "measurement": ys(y),
                  "to": game.losing_pair[(a, v)][1]} for a, v, y in path[:-1]]
        why = blocks(K, game.keys[end][0]) or "no input of its common ones has a matched plant input"
        out["lost_at"].append({"initial_measurement": ys(y0), "belief": g, "path": steps,
                               "blocking": {**belief(end), "why": why}})
    seen = set()
    for _, g in lost:
        for b, per in game.refutation(g, limit):
            if b in seen or len(out["refutation"]) >= limit:
                continue
            seen.add(b)
            out["refutation"].append({"belief": b, "controller_state": k_of.get(b),
                                      "inputs": [{"input": lab(v), "measurement": ys(y), "to": t}
                                                 for v, (y, t) in sorted(per.items())]})
    first = out["lost_at"][0]
    y0, g0 = lost[0]
    p = game.losing_path(g0)[:-1]
    vec = lambda v: "(" + ", ".join(fmt(x) for x in v) + ")"
    route = ", ".join(f"input {vec(inputs[v])} then y = {vec(y)}" for _, v, y in p)
    end = first["blocking"]
    where = (f"controller state {end['controller_state']}" if end["controller_state"] is not None
             else f"belief {end['belief']}")
    out["summary"] = (f"no output-feedback controller in this construction: the belief game is lost at the initial "
                      f"belief of y0 = {vec(y0)}"
                      + (f" and {len(lost) - 1} other initial belief(s)" if len(lost) > 1 else "")
                      + ": every choice of inputs reaches a blocking belief; "
                      + (f"e.g. {route} reaches {where}, where {end['why']}" if p else
                         f"the initial belief itself blocks: {end['why']}"))
    return out
