"""What thm2.observer and thm4.closed-loop share (docs/semantics.md §5.2, §5.4).

Both ask, per (reachable state, mode, plant input), whether some plant state related to
the state's candidates has, along some plant edge, a successor x' whose measurement the
system has no successor for, or whose successor's candidates are all too far.  The
queries are SMT-LIB2 text in linear real arithmetic:

* the common part (ξ, the levels ε, the candidates' balls, the band's bounding box) is a
  :class:`~relcheck.smt.text.Script` asserted once in a solver scope;
* each edge's failure (:func:`measured_failure`) is a script of its own, with its own
  disturbance variables and their bounds inside its disjunct, so that several edges can
  be asked in one query (:func:`solve_edges`);
* a model is replayed exactly, edge by edge, outside the solver.
"""
from __future__ import annotations

from fractions import Fraction

from ..encode.output import level_terms, measures
from ..encode.plant import successor
from ..model.errors import InternalError
from ..model.numbers import fmt
from ..smt import query as smt
from ..smt.text import Script, Term, and_, comment, not_, or_
from .result import HOLDS, UNKNOWN, VIOLATED, Result


def pt(v) -> str:
    return "(" + ", ".join(fmt(Fraction(x)) for x in v) + ")"


def merged(oid, ref, parts, seconds, route) -> Result:
    """One verdict from the chunks' (queries, unknown reasons, counterexample, scripts):
    the first counterexample in state order, else unknown if any query was, else holds."""
    unknown = [u for p in parts for u in p[1]]
    cex = next((p[2] for p in parts if p[2] is not None), None)
    verdict = VIOLATED if cex else (UNKNOWN if unknown else HOLDS)
    return Result(oid, ref, "", verdict, seconds, sum(p[0] for p in parts), "symbolic", route, cex,
                  "; ".join(unknown[:3]), smt2=[t for p in parts for t in p[3]])


class EdgeTerms:
    """The plant successor's terms along each (mode, edge, input) and their measurement
    formulas, built once: they do not depend on the state (the query's ξ is always
    ``xi0..``, the disturbance of edge ``ei`` always ``w{ei}_p``)."""

    def __init__(self, plant):
        self.plant = plant
        self._succ: dict = {}
        self._meas: dict = {}

    @staticmethod
    def key(u) -> tuple:
        """The input's part of a cache key: the constant input, or "box" for the symbolic
        plant input of a box input set (always the same variables)."""
        return tuple(u) if all(not isinstance(x, Term) for x in u) else ("box",)

    def successor(self, mode, ei, e, u, xi):
        """``(PlantSucc, output level terms, declarations)`` of edge ``ei`` under ``u``."""
        key = (mode, ei, self.key(u))
        got = self._succ.get(key)
        if got is None:
            S = Script()
            s = successor(S, self.plant.maps[e.map], xi, list(u), f"w{ei}")
            out = self.plant.outputs[e.target]
            ts = level_terms(out, s.terms) if out.kind == "quantized" else []
            got = self._succ[key] = (s, ts, S.decls)
        return got

    def measures(self, mode, ei, u, out, ts, y) -> str:
        key = (mode, ei, self.key(u), y)
        f = self._meas.get(key)
        if f is None:
            f = self._meas[key] = measures(out, ts, y)
        return f


def measured_failure(cases, known) -> str:
    """One edge's failure: one of ``cases`` (a measurement and its bad condition), or a
    measurement that none of ``known`` is."""
    return or_(*cases, and_(*[not_(k) for k in known]))


def solve_edges(timeout_ms, keep, q, T0: Script, items, build, replay, name, scripts, unknown):
    """Decide the failure along any of ``items`` (plant edges) in one query on top of T0
    (already asserted in ``q``'s current scope).  ``build(T, item)`` writes an item's
    failure into T with variables of its own apart from T0's, so ∃ distributes over the
    disjunction and the query is satisfiable iff some item's is (§5.2).  *unsat* decides
    every item.  A model is replayed item by item (``replay(item)`` → counterexample or
    None); one of them must replay.  *unknown* is retried item by item, so that the
    undecided ones are named.  Returns (queries, counterexample)."""
    T = Script()
    T.add(or_(*[build(T, it) for it in items]))
    q.name = name(items)
    q.push()
    q.add_script(T)
    r = q.check()
    if keep:
        scripts.append(script_text(q.name, T0, T, r))
    cex = None
    if r == smt.SAT:
        cex = next((c for c in map(replay, items) if c is not None), None)
        if cex is None:
            raise InternalError(f"{q.name}: the solver's model does not replay")
    reason = q.reason
    q.pop()
    if r != smt.UNKNOWN:
        return 1, cex
    if len(items) == 1:
        unknown.append(f"{q.name}: {reason}")
        return 1, None
    total = 1
    for it in items:
        n, cex = solve_edges(timeout_ms, keep, q, T0, [it], build, replay, name, scripts, unknown)
        total += n
        if cex:
            break
    return total, cex


def script_text(name, T0: Script, T: Script, status: str) -> str:
    """One query as a stand-alone SMT-LIB2 script (the text that was decided), with the
    solver's answer as ``:status``."""
    S = Script({**T0.decls, **T.decls}, T0.asserts + T.asserts)
    status = status if status in (smt.SAT, smt.UNSAT) else "unknown"
    return "\n".join([comment(f"relcheck query {name}"), comment("expected status: unsat"),
                      f"(set-info :status {status})"]) + "\n" + S.text()


def session(name, timeout_ms) -> smt.Query:
    """The solver of one chunk of closed-loop queries: reals only (QF_LRA)."""
    return smt.Query(name, timeout_ms=timeout_ms, logic="QF_LRA")

