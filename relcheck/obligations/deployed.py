"""The obligations of the deployed controller D (docs/deployment.md §3): thm4.deployed and
ctrl.nonblocking.deployed.

D is the quotient of the determinised controller M_det (:mod:`relcheck.systems.deployed`):
each deployed state s is a class of M_det states (its members).  A plant state x is related
to s iff it is related (bar-R_C of Thm. 4, eq. def_bf_RCbar(epsilon)) to some member of s.
thm4 then holds for D when

1. thm4 holds on M_det's reachable states (the same product band and replay as
   thm4.closed-loop), and
2. D is a quotient of M_det on M_det's measurements: every member m of s has s's output,
   and for every measurement y that m has a transition on, D's successor of s on y is the
   class of m's successor; the initial state of each first measurement is the class of
   M_det's.

For x related to a member m of s: D applies m's input; thm4 at m says the plant's
measurement y has a transition at m and the successor x' is related to m's successor
within the bound, which is a member of D's successor on y (2).  The initial condition
carries over the same way.  (2) is finite and exact.
"""
from __future__ import annotations

import re

from ..systems.deployed import class_of
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result, Timer

THM4_ID = "thm4.deployed"
NB_ID = "ctrl.nonblocking.deployed"
FEW = 16            # states checked without the worker pool


def quotient_failure(M, D) -> dict | None:
    """None when D is a quotient of M_det (condition 2 of the module docstring); otherwise
    the failing deployed state, member and what differs (exact, finite)."""
    n = len(M.states)
    cls = class_of(D, n)
    seen: set = set()
    for s, ms in enumerate(D.members):
        for m in ms:
            if m in seen:
                return {"deployed_state": s, "member": m, "what": "the member lies in two classes"}
            seen.add(m)
    for m in range(n):
        s = cls[m]
        if s is None:
            return {"deployed_state": None, "member": m, "what": "the reachable M_det state is in no deployed state"}
        u = M.plant_input(m)
        if tuple(D.inputs[D.out[s]]) != u:
            return {"deployed_state": s, "member": m,
                    "what": f"the deployed state applies {_vec(D.inputs[D.out[s]])}, the member {_vec(u)}"}
        for y, t in M.trans[m].items():
            if D.trans[s].get(y) != cls[t]:
                return {"deployed_state": s, "member": m, "measurement": [str(x) for x in y],
                        "what": f"on y = {_vec(y)} the member moves to {t} (deployed state {cls[t]}), "
                                f"the deployed state to {D.trans[s].get(y)}"}
    if set(D.initial_by_y) != set(M.initial_by_y):
        return {"deployed_state": None, "member": None, "what": "the first measurements with an initial state differ"}
    for y, m in M.initial_by_y.items():
        if D.initial_by_y[y] != cls[m]:
            return {"deployed_state": D.initial_by_y[y], "member": m, "measurement": [str(x) for x in y],
                    "what": f"the initial state of y0 = {_vec(y)} is not the class of M_det's ({cls[m]})"}
    return None


def _vec(v) -> str:
    from ..model.numbers import fmt
    return "(" + ", ".join(fmt(x) for x in v) + ")"


class _Unchecked:
    """M_det as thm4 reads it, with no input at the states whose query thm4.closed-loop
    already decided (thm4 skips states without an input: ctrl.nonblocking.deployed covers
    them)."""

    def __init__(self, M, skip):
        self._M = M
        self.choice = {m: (None if m in skip else v) for m, v in M.choice.items()}

    def __getattr__(self, name):
        return getattr(self._M, name)


def thm4_deployed(ctx, K, M, D, k_result, *, executor=None) -> Result:
    """thm4.deployed: bar-R_C(ε) through the classes is a (κ+κ', max{β,β'}, max{λ,λ'})-acASR
    from the deployed controller D to (S, Y, H), over the product band of thm4.closed-loop:

        ∀s ∀m ∈ members(s) ∀ε1 ∈ [κ, ε1*] ∀ε2 ∈ [κ', ε2*] ∀x related to m at (ε1, ε2)
        ∀x' ∈ r(x, u(s)): δ_D(s, H(x')) exists and x' is related at some (ε1', ε2') in the
        band with ε1' + ε2' ≤ κ+κ' + max β (ε1+ε2) + max λ d̄ to a member of it,

    decided as thm4 on M_det (the states where M_det equals the permissive controller K —
    same belief, same input — reuse thm4.closed-loop's decision when it holds) plus the
    exact quotient check (module docstring)."""
    from .thm4 import thm4_closed_loop
    ref = "Thm. 4 (eq. def_bf_RCbar(epsilon)) on the deployed controller"
    with Timer() as tm:
        bad = quotient_failure(M, D)
    if bad is not None:
        return Result(THM4_ID, ref, "", UNKNOWN, tm.seconds, 0, "exact", "quotient check",
                      reason="the deployed machine is not a quotient of the determinised controller, so thm4 on "
                             f"M_det does not carry over: {bad['what']} (deployed state {bad['deployed_state']}, "
                             f"member {bad['member']})", details={"quotient": bad})
    reuse = dict(M.same_as_K) if k_result is not None and k_result.verdict == HOLDS else {}
    view = _Unchecked(M, reuse)
    todo = len(M.states) - len(reuse)
    details = {"deployed_states": D.n_states, "determinised_states": len(M.states), "checked_states": todo,
               "reused_states": len(reuse)}
    if todo == 0 and {y: M.game_of[m] for y, m in M.initial_by_y.items()} == \
            {y: K.game_of[q] for y, q in K.initial_by_y.items()}:
        # M_det is K on its reachable part, initial states included: thm4.closed-loop's verdict is this one's
        return Result(THM4_ID, ref, "", HOLDS, tm.seconds, 0, k_result.engine,
                      f"every query is thm4.closed-loop's (M_det is the permissive controller on all {len(M.states)} "
                      "reachable states, initial states included); exact quotient check", None, "", details)
    with Timer() as t4:
        r = thm4_closed_loop(ctx, view, band=True, executor=executor if todo > FEW else None)
    cex = _wrap(r.counterexample, M, D) if r.counterexample is not None else None
    return Result(THM4_ID, ref, "", r.verdict, tm.seconds + t4.seconds, r.queries, r.engine,
                  (r.route + "; on the determinised controller's reachable states, "
                   f"{len(reuse)} of {len(M.states)} decided by thm4.closed-loop; exact quotient check"),
                  cex, _rename(r.reason), details, smt2=[_rename(t) for t in r.smt2])


def _rename(text: str) -> str:
    """thm4's query names as this obligation's (the written smt2 files name their obligation)."""
    return text.replace("thm4.closed-loop", THM4_ID) if text else text


def _wrap(ce, M, D) -> Counterexample:
    """thm4's counterexample on M_det, named by the deployed state and its member."""
    data = dict(ce.data)
    cls = class_of(D, len(M.states))
    summary = ce.summary
    if "state" in data:
        m = data.pop("state")
        s = cls[m]
        data = {"deployed_state": s, "member": m, **data,
                "deployed_trace": [{"from": cls[st["from"]], "input": st["input"], "measurement": st["measurement"],
                                    "to": cls[st["to"]]} for st in data.get("trace", [])]}
        summary = re.sub(r"^controller state \d+ \(reached by", f"deployed state {s} (member {m} of the determinised "
                         "controller, reached by", summary)
    return Counterexample(data, summary, replayed=ce.replayed)


def ctrl_nonblocking_deployed(ctx, M, D) -> Result:
    """ctrl.nonblocking.deployed (Sec. 4, the key idea, for D): every deployed state reachable
    from an initial state applies an input, and for every member belief that input is
    enabled for all its candidates (∀s reachable ∀m ∈ members(s): bold-x̂_C(m) ≠ ∅ ∧
    ∀x̂_C ∈ bold-x̂_C(m): r̂_C(x̂_C, û_C(m)) ≠ ∅, with u(û_C(m)) = u(s)).  Finite."""
    from ..model.numbers import to_json_number
    with Timer() as tm:
        reach, todo = set(D.initial_by_y.values()), list(D.initial_by_y.values())
        while todo:
            s = todo.pop()
            for t in D.trans[s].values():
                if t not in reach:
                    reach.add(t)
                    todo.append(t)
        bad = None
        for s in sorted(reach):
            for m in D.members[s] if D.members else ():
                why = _member_blocks(M, m)
                if why is not None:
                    bad = (s, m, why)
                    break
            if bad:
                break
            if D.out[s] is None:
                bad = (s, None, "it applies no input")
                break
    cex = None
    if bad is not None:
        s, m, why = bad
        data = {"deployed_state": s, "member": m}
        if m is not None:
            cands = M.states[m][0]
            v = M.choice.get(m)
            data.update(candidates=M.candidates_of(m), trace=M.trace(m),
                        input=None if v is None else [to_json_number(x) for x in M.sc.inputs[v]],
                        enabled_inputs_per_candidate={str(i): [str(x) for x in sorted(map(int, M._enabled[i].nonzero()[0]))]
                                                      for i in sorted(cands)})
        cex = Counterexample(data, f"deployed state {s} blocks" + (f" (member {m}): " if m is not None else ": ") + why,
                             replayed=True)
    return Result(NB_ID, "Sec. 4 (the key idea), on the deployed controller", "", VIOLATED if cex else HOLDS,
                  tm.seconds, 0, "finite", "finite, over the deployed controller's reachable states and their members",
                  cex, details={"deployed_states": D.n_states, "reachable": len(reach)})


def _member_blocks(M, m) -> str | None:
    """Why member m of a deployed state blocks, or None."""
    cands = M.states[m][0]
    v = M.choice.get(m)
    if not cands:
        return "it has no candidate"
    if v is None:
        return "it has no input"
    off = [i for i in sorted(cands) if not M._enabled[i, v]]
    if off:
        return (f"its input {_vec(M.sc.inputs[v])} is not enabled for {len(off)} of its {len(cands)} candidates "
                f"(Ŝ_C states {off[:6]})")
    if (M.game_of[m], v) not in M._u and M.matched_inputs(v, cands) is None:
        return f"its input {_vec(M.sc.inputs[v])} has no matched plant input"
    return None
