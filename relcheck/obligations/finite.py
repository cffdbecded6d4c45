"""Exact finite obligations on Ŝ_C and Ŝ: spec.asr and side.restrictive-rc.

Both are decided by enumeration of finite sets (vectorised with numpy); a violation is
re-derived by an independent direct computation before it is reported: the successors of
Ŝ are recomputed from the plant's maps with exact rationals and the design's rounding rule
(not read from the abstraction's arrays), and the controller's transitions are scanned in
plain Python.  A disagreement is an :class:`~relcheck.model.errors.InternalError`, never a
verdict.

R̂_C is read from the :class:`~relcheck.synthesis.automaton.ControllerAutomaton`:
R̂_C = {(x̂_C, x̂, û_C, û) : x̂ = states[x̂_C] ∧ û = base_input(x̂_C, û_C)}, so
R̂_CX = {(x̂_C, states[x̂_C])} (the identity of the paper's eq. RChat_ex when the input
map is the identity).
"""
from __future__ import annotations

import time

import numpy as np

from ..model.errors import InternalError
from ..model.numbers import to_json_number
from ..synthesis.automaton import ControllerAutomaton
from .result import HOLDS, VIOLATED, Counterexample, Result

STATEMENT_ASR = (
    "R̂_C is an ASR from Ŝ_C to Ŝ (Def. 3 with κ = β = λ = 0): "
    "(1) ∀x̂_C0 ∈ X̂_C0 ∃x̂0 ∈ X̂0: (x̂_C0, x̂0) ∈ R̂_CX; "
    "(2) ∀(x̂_C, x̂) ∈ R̂_CX ∀û_C ∈ Û_C(x̂_C) ∃û ∈ Û(x̂): (x̂_C, x̂, û_C, û) ∈ R̂_C ∧ "
    "∀x̂' ∈ r̂(x̂, û) ∃x̂'_C ∈ r̂_C(x̂_C, û_C): (x̂'_C, x̂') ∈ R̂_CX")
STATEMENT_RC = (
    "eq. restrictive_R_Chat: ∀û_C ∈ Û_C ∃û ∈ Û ∀(x̂_C, x̂) ∈ R̂_CX: "
    "û_C ∈ Û_C(x̂_C) ⇒ (x̂_C, x̂, û_C, û) ∈ R̂_C")


# ------------------------------------------------------------------- direct recomputation
def _describe(grid, sid: int) -> dict:
    if hasattr(grid, "state_of"):
        mode, k = grid.state_of(sid)
        return {"mode": mode, "point": [to_json_number(x) for x in grid.lattice.point(k)], "id": int(sid)}
    return {"id": int(sid)}


def _input_label(grid, u: int):
    if hasattr(grid, "inputs"):
        return [to_json_number(x) for x in grid.inputs[u]]
    return int(u)


def _direct_post(grid, sid: int, u: int) -> set[int]:
    """r̂(x̂, û) recomputed from the plant: every mode edge's exact successor, rounded with
    the abstraction's tie rule; a successor outside the domain disables û (block) or is
    removed (drop).  For a bare FiniteSystem: a plain scan of its transition list."""
    if not hasattr(grid, "plant"):
        s = grid
        return {int(d) for a, b, d in zip(s.src.tolist(), s.inp.tolist(), s.dst.tolist())
                if a == sid and b == u}
    mode, k = grid.state_of(sid)
    x = grid.lattice.point(k)
    uval = grid.inputs[u]
    out, blocked = set(), False
    for e in grid.plant.edges_from(mode, uval):
        kp = grid.lattice.round_point(grid.plant.maps[e.map].apply(x, uval))
        if grid.lattice.contains_k(kp):
            out.add(grid.state_id(e.target, kp))
        else:
            blocked = True
    if blocked and grid.spec.out_of_domain == "block":
        return set()
    return out


def _direct_initial(grid) -> set[int]:
    if not hasattr(grid, "plant"):
        return {int(x) for x in grid.initial}
    return {grid.state_id(m, grid.lattice.round_point(p)) for m, p in grid.spec.initial}


def _system(grid):
    return grid.system if hasattr(grid, "system") else grid


# ------------------------------------------------------------------------------ spec.asr
def check_spec_asr(sc: ControllerAutomaton, grid) -> Result:
    """spec.asr: R̂_C is an ASR from Ŝ_C to Ŝ (Thm. 1 hypothesis; Def. 3 with (0, 0, 0)).

    ``grid`` is the :class:`~relcheck.systems.abstraction.GridSystem` of Ŝ (a bare FiniteSystem is
    accepted too; its replay is then a plain scan of its transitions)."""
    t0 = time.perf_counter()
    S = _system(grid)
    U, N = S.n_inputs, S.n_states
    states = np.asarray(sc.states, dtype=np.int64)
    details = {"controller_states": sc.n_states, "controller_transitions": sc.n_transitions,
               "controller_inputs": sc.n_inputs}

    def result(verdict, cex=None, reason=""):
        return Result("spec.asr", "Thm. 1 hyp.; Def. 3 with (0,0,0)", STATEMENT_ASR, verdict,
                      seconds=time.perf_counter() - t0, queries=0, engine="finite",
                      route="exact enumeration", counterexample=cex, reason=reason, details=details)

    # condition 1: x̂_C0 is related only to x̂ = states[x̂_C0]; it must be initial in Ŝ
    init_S = np.zeros(N, dtype=bool)
    init_S[np.asarray(S.initial, dtype=np.int64)] = True
    for c in sc.initial:
        if not init_S[states[c]]:
            sid = int(states[c])
            if sid in _direct_initial(grid):
                raise InternalError(f"spec.asr: initial state {sid} did not replay")
            return result(VIOLATED, Counterexample(
                {"condition": 1, "controller_state": c, "state": _describe(grid, sid)},
                f"the initial controller state {_fmt(grid, sid)} is related only to itself, "
                "which is not an initial state of Ŝ", replayed=True))
    # condition 2, vectorised: for every enabled (i, v), r̂(x̂, û) ⊆ states[r̂_C(i, v)]
    t = sc.transitions
    if len(t) == 0:
        details.update(pairs_checked=0)
        return result(HOLDS)
    pkey = t[:, 0] * sc.n_inputs + t[:, 1]
    pairs, first = np.unique(pkey, return_index=True)
    ci, cv = t[first, 0], t[first, 1]
    cu = sc.base_inputs(ci, cv)
    xs = states[ci]
    k = xs * U + cu
    lens = S.offsets[k + 1] - S.offsets[k]
    details.update(pairs_checked=int(len(pairs)))
    dead = np.flatnonzero(lens == 0)
    if dead.size:
        j = int(dead[0])
        return _asr_violation_dead(result, grid, sc, int(ci[j]), int(cv[j]), int(cu[j]))
    # required keys: (pair j, x̂') for x̂' ∈ r̂(x̂, û); provided: (pair j, states[x̂'_C])
    ends = np.cumsum(lens)
    req_t = np.repeat(S.offsets[k] - (ends - lens), lens) + np.arange(int(ends[-1]))
    req = np.repeat(np.arange(len(pairs)), lens) * N + S.dst[req_t]
    prov = np.searchsorted(pairs, pkey) * N + states[t[:, 2]]
    missing = req[~np.isin(req, prov)]
    if missing.size:
        details["missing_successors"] = int(missing.size)
        j, x2 = divmod(int(missing.min()), N)
        return _asr_violation_missing(result, grid, sc, int(ci[j]), int(cv[j]), int(cu[j]), x2)
    return result(HOLDS)


def _fmt(grid, sid: int) -> str:
    d = _describe(grid, sid)
    if "mode" in d:
        return f"(mode {d['mode']}, ({', '.join(d['point'])}))"
    return f"state {sid}"


def _controller_successors(sc: ControllerAutomaton, i: int, v: int) -> list[int]:
    """r̂_C(i, v) by a plain scan of the transition list (the replay's own reading)."""
    return [int(c) for a, b, c in sc.transitions.tolist() if a == i and b == v]


def _asr_violation_dead(result, grid, sc, i, v, u):
    sid = sc.states[i]
    # replay: û is really related to (i, v), the controller really enables v at i, and the
    # direct recomputation of r̂(x̂, û) is empty
    if sc.base_input(i, v) != u or not _controller_successors(sc, i, v) or _direct_post(grid, sid, u):
        raise InternalError(f"spec.asr: the disabled input at state {sid} did not replay")
    return result(VIOLATED, Counterexample(
        {"condition": 2, "controller_state": i, "state": _describe(grid, sid),
         "controller_input": _input_label_c(sc, v), "abstract_input": _input_label(grid, u),
         "missing_successor": None, "reason": "û ∉ Û(x̂)"},
        f"at {_fmt(grid, sid)} Ŝ_C enables û_C = {_input_label_c(sc, v)} but the related "
        f"input û = {_input_label(grid, u)} is not enabled in Ŝ (r̂(x̂, û) = ∅)", replayed=True))


def _asr_violation_missing(result, grid, sc, i, v, u, x2):
    sid = sc.states[i]
    succ_c = [sc.states[c] for c in _controller_successors(sc, i, v)]
    if sc.base_input(i, v) != u or x2 not in _direct_post(grid, sid, u) or x2 in succ_c or not succ_c:
        raise InternalError(f"spec.asr: the missing successor {x2} of state {sid} did not replay")
    return result(VIOLATED, Counterexample(
        {"condition": 2, "controller_state": i, "state": _describe(grid, sid),
         "controller_input": _input_label_c(sc, v), "abstract_input": _input_label(grid, u),
         "missing_successor": _describe(grid, x2),
         "controller_successors": [_describe(grid, s) for s in sorted(succ_c)]},
        f"at {_fmt(grid, sid)} with û_C = {_input_label_c(sc, v)} (û = {_input_label(grid, u)}) "
        f"Ŝ can move to {_fmt(grid, x2)} but r̂_C has no related successor", replayed=True))


def _input_label_c(sc: ControllerAutomaton, v: int):
    lab = sc.inputs[v]
    if isinstance(lab, tuple):
        return [to_json_number(x) for x in lab]
    return lab


# -------------------------------------------------------------------- side.restrictive-rc
def check_restrictive_rc(sc: ControllerAutomaton, grid) -> Result:
    """side.restrictive-rc (eq. restrictive_R_Chat): one abstract input û per controller
    input û_C serves every related pair whose controller state enables û_C."""
    t0 = time.perf_counter()
    S = _system(grid)
    details = {"controller_inputs": sc.n_inputs, "abstract_inputs": S.n_inputs}

    def result(verdict, cex=None, reason=""):
        return Result("side.restrictive-rc", "eq. restrictive_R_Chat", STATEMENT_RC, verdict,
                      seconds=time.perf_counter() - t0, queries=0, engine="finite",
                      route="exact enumeration", counterexample=cex, reason=reason, details=details)

    t = sc.transitions
    if S.n_inputs == 0 and sc.n_inputs:
        return result(VIOLATED, Counterexample({"controller_input": _input_label_c(sc, 0)},
                                               "Û is empty: no û exists", replayed=True))
    if len(t) == 0:
        return result(HOLDS, reason="no controller state enables an input")
    pkey = t[:, 0] * sc.n_inputs + t[:, 1]
    _, first = np.unique(pkey, return_index=True)
    ci, cv = t[first, 0], t[first, 1]
    cu = sc.base_inputs(ci, cv)
    # R̂_CX relates x̂_C to states[x̂_C] only, and (x̂_C, states[x̂_C], û_C, û) ∈ R̂_C iff
    # û = base(x̂_C, û_C): the condition holds iff base(·, û_C) is constant on the states
    # enabling û_C.
    for v in range(sc.n_inputs):
        sel = cv == v
        us = np.unique(cu[sel])
        if us.size > 1:
            i1 = int(ci[sel][cu[sel] == us[0]].min())
            i2 = int(ci[sel][cu[sel] == us[1]].min())
            u1, u2 = sc.base_input(i1, v), sc.base_input(i2, v)
            if (u1 == u2 or not _controller_successors(sc, i1, v)
                    or not _controller_successors(sc, i2, v)):
                raise InternalError("side.restrictive-rc: the counterexample did not replay")
            s1, s2 = sc.states[i1], sc.states[i2]
            return result(VIOLATED, Counterexample(
                {"controller_input": _input_label_c(sc, v),
                 "states": [_describe(grid, s1), _describe(grid, s2)],
                 "abstract_inputs": [_input_label(grid, u1), _input_label(grid, u2)]},
                f"û_C = {_input_label_c(sc, v)} is enabled at {_fmt(grid, s1)} and {_fmt(grid, s2)} "
                f"but R̂_C relates it to û = {_input_label(grid, u1)} at the first and "
                f"û = {_input_label(grid, u2)} at the second: no single û serves both",
                replayed=True))
    return result(HOLDS)
