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

Locally (the serial and fork executors) a chunk of states is decided in one solver session
(:func:`solve_edges`, T0 in a scope).  On an executor whose tasks leave this process
(Dask), every query is a self-contained script, T0 and the edges' failures, sent as a
shard (:class:`Site`, :func:`solve_sites`); the client replays each model exactly as it
replays a local one, and keeps the state order for the first counterexample.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from fractions import Fraction
from itertools import islice
from typing import Callable

from ..encode.output import level_terms, measures
from ..encode.plant import successor
from ..model.errors import InternalError
from ..model.numbers import fmt
from ..smt import query as smt
from ..smt.task import SmtScopes, SmtTask, auto_batch, solve_tasks, submit_tasks, var_name
from ..smt.text import Script, Term, and_, comment, not_, or_
from .result import HOLDS, UNKNOWN, VIOLATED, Result
from .strategy import Relaxed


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
    ``xi0..``, the disturbance of edge ``ei`` always ``w{ei}_p``).  For enclosed maps the
    enclosure term's bound uses ``xi_abs``, linear upper bounds of |ξ_j| (a superset of
    the exact term: a model the exact plant does not produce is undecided, never a
    counterexample; :func:`relaxed_replay`)."""

    def __init__(self, plant, xi_abs=None):
        self.plant = plant
        self.xi_abs = xi_abs      # linear bounds of |ξ_j| for enclosed maps (encode.plant.successor)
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
            s = successor(S, self.plant.maps[e.map], xi, list(u), f"w{ei}", self.xi_abs)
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
    relaxed = None
    if r == smt.SAT:
        cex, relaxed = first_replay(replay, items)
        if cex is None and relaxed is None:
            raise InternalError(f"{q.name}: the solver's model does not replay")
    reason = q.reason
    if relaxed is not None and cex is None:
        q.pop()
        unknown.append(f"{q.name}: {relaxed}")
        return 1, None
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
    return smt.Query(name, timeout_ms=timeout_ms, logic=LOGIC)



def names(*groups) -> tuple[str, ...]:
    """The names of the variable terms in ``groups`` (lists of terms; None or empty skipped)."""
    return tuple(var_name(t) for g in groups if g for t in g)


# ------------------------------------------------------------------ as shards
@dataclass
class Site:
    """One (state, mode, input) of a closed-loop obligation as shards: T0 and the items
    (plant edges) whose failures are asked on top of it.  ``build(T, item)`` writes an
    item's failure into T (as for :func:`solve_edges`); ``replay(model, item)`` rebuilds
    a counterexample exactly from a model (a :class:`relcheck.smt.task.Model`) or returns
    None; ``read(items)`` names the variables the replays of ``items`` read; ``name(items)``
    the query's name.  ``merge``: the items in one query (each alone on unknown, as
    :func:`solve_edges`), else one query per item."""

    T0: Script
    items: list
    build: Callable
    replay: Callable
    read: Callable
    name: Callable
    merge: bool = False


class _Query:
    """One query of a site: its items and their failure script T (on top of T0)."""

    __slots__ = ("site", "items", "T", "name")

    def __init__(self, site: Site, items):
        self.site, self.items = site, items
        T = Script()
        T.add(or_(*[site.build(T, it) for it in items]))
        self.T, self.name = T, site.name(items)

    def scope(self) -> tuple:
        """The query as a scope of its site's :class:`relcheck.smt.task.SmtScopes`."""
        return self.name, tuple(self.T.decls.items()), tuple(self.T.asserts)

    def alone(self, timeout_ms) -> SmtTask:
        """The query as a stand-alone task that reads the replay's variables."""
        T0, T = self.site.T0, self.T
        S = Script({**T0.decls, **T.decls}, T0.asserts + T.asserts)
        return SmtTask(self.name, S.text(), self.site.read(self.items), timeout_ms, LOGIC)


LOGIC = "QF_LRA"     # as :func:`session`
FIRST_WAVE = 32      # sites in the first wave; each further wave is WAVE_GROWTH times larger, up to
WAVE_GROWTH = 2      # LAST_WAVE (the same on every executor: the same queries are sent and decided)
LAST_WAVE = 1024


def solve_sites(executor, sites, timeout_ms, keep) -> tuple:
    """Decide the ``sites`` (an iterable in state order) as shards on ``executor``: one
    :class:`relcheck.smt.task.SmtScopes` per site, T0 and its queries, decided in one
    solver as :func:`solve_edges` decides them locally.  The part ``(queries, unknown,
    counterexample, scripts)`` is that of :func:`solve_edges` over the sites in order: the
    first counterexample in state order and the unknown reasons before it (a failed task
    is unknown with its reason); every query sent is counted and, with ``keep``, written.
    The sites go in waves of growing size, so that a counterexample near the start stops
    the run early, as a local chunk stops; from the second wave on, the next wave is built
    and sent while the workers decide the current one."""
    it = iter(sites)
    queries, unknown, scripts = 0, [], []
    pending: deque = deque()             # waves sent, in order
    size = FIRST_WAVE

    def fill(depth):
        nonlocal size
        while len(pending) < depth:
            wave = list(islice(it, size))
            if not wave:
                return
            pending.append(_send(executor, wave, timeout_ms))
            size = min(size * WAVE_GROWTH, LAST_WAVE)
    try:
        depth = 1                        # the first wave alone: a counterexample there costs no second
        while True:
            fill(depth)                  # from the second on, the next wave is built while one is decided
            if not pending:
                return queries, unknown, None, scripts
            n, cex = _wave(executor, pending.popleft(), timeout_ms, keep, unknown, scripts)
            queries += n
            if cex is not None:
                return queries, unknown, cex, scripts
            depth = 2
    finally:
        for sent in pending:             # a counterexample, an error: the waves in flight are not needed
            sent[1].cancel()


def _send(executor, sites, timeout_ms):
    """A wave's queries (per site) and their tasks, sent; None for no sites."""
    if not sites:
        return None
    groups = [[_Query(site, its) for its in ([site.items] if site.merge else [[it] for it in site.items])]
              for site in sites]
    return groups, _submit(executor, groups, timeout_ms)


def _wave(executor, sent, timeout_ms, keep, unknown, scripts) -> tuple:
    """One wave's answers, looked at in order up to the first counterexample: a merged
    query that was unknown is asked again edge by edge (a second round for those before
    the next satisfiable query), a satisfiable one is asked again for its model and
    replayed.  Returns (queries sent, the first counterexample or None)."""
    groups, pending = sent
    order = [(q, a) for qs, ans in zip(groups, pending.answers()) for q, a in zip(qs, ans)]
    again: dict = {}                  # position -> [(query, answer)] of the second round
    cex, pos, sent_n = None, 0, len(order)
    while cex is None and pos < len(order):
        stop = next((k for k in range(pos, len(order)) if order[k][1].status == smt.SAT), len(order))
        retry = [k for k in range(pos, stop) if order[k][1].status == smt.UNKNOWN and len(order[k][0].items) > 1]
        qs = [[_Query(order[k][0].site, [it]) for it in order[k][0].items] for k in retry]
        for k, group, ans in zip(retry, qs, _submit(executor, qs, timeout_ms).answers() if qs else []):
            again[k] = list(zip(group, ans))
        sent_n += sum(map(len, qs))
        for k in range(pos, min(stop + 1, len(order))):
            cex = _first(executor, again.get(k) or [order[k]], timeout_ms, unknown)
            if cex is not None:
                break
        pos = stop + 1
    if keep:
        for k, (q, a) in enumerate(order):
            scripts += [_kept(r, ra) for r, ra in [(q, a)] + again.get(k, [])]
    return sent_n, cex


def _first(executor, answered, timeout_ms, unknown):
    """The counterexample of the first satisfiable query among ``answered`` (query,
    answer) pairs, or None; the unknown ones before it give their reasons."""
    for r, ra in answered:
        if ra.status == smt.SAT:
            cex, why = _replayed(executor, r, timeout_ms)
            if cex is not None:
                return cex
            unknown.append(f"{r.name}: {why}")
        elif ra.status == smt.UNKNOWN:
            unknown.append(f"{r.name}: {ra.why(timeout_ms)}")
    return None


def _submit(executor, groups, timeout_ms):
    """One task per group of queries of one site, sent."""
    tasks = [SmtScopes(qs[0].name, tuple(qs[0].site.T0.decls.items()), tuple(qs[0].site.T0.asserts),
                       tuple(q.scope() for q in qs), timeout_ms, LOGIC) for qs in groups]
    return submit_tasks(executor, tasks, batch=auto_batch(len(tasks), executor.jobs))


def _replayed(executor, q: _Query, timeout_ms) -> tuple:
    """The counterexample of a satisfiable query: its model asked for (a stand-alone task,
    decided in a fresh context) and replayed item by item, ``(counterexample, "")``;
    ``(None, why)`` when that solve gives no model (a timeout, a failed task): unknown,
    and the next query is looked at."""
    a = solve_tasks(executor, [q.alone(timeout_ms)])[0]
    if a.status != smt.SAT:
        return None, f"satisfiable, but asked again for its model: {a.status} ({a.why(timeout_ms)})"
    m = a.model()
    cex, relaxed = first_replay(lambda it: q.site.replay(m, it), q.items)
    if cex is None and relaxed is None:
        raise InternalError(f"{q.name}: the solver's model does not replay")
    return cex, relaxed or ""


def first_replay(replay, items) -> tuple:
    """``(counterexample, None)`` for the first item whose replay gives one; else ``(None,
    why)`` when some item's model is one only within the enclosure's linear relaxation
    (:class:`relcheck.obligations.strategy.Relaxed`: undecided), else ``(None, None)``."""
    relaxed = None
    for it in items:
        try:
            cex = replay(it)
        except Relaxed as exc:
            relaxed = relaxed or str(exc)
            continue
        if cex is not None:
            return cex, None
    return None, relaxed


def _kept(q: _Query, a) -> str:
    return script_text(q.name, q.site.T0, q.T, a.status)


def relaxed_replay(amap, xi, u, w, d, replay):
    """``replay(d')`` with the model's enclosure term ``d`` clamped to its exact bound
    (:meth:`relcheck.model.design.AffineMap.clamp`); when clamping was needed and the
    clamped point is no counterexample, the model is one of the relaxation only
    (:class:`Relaxed`)."""
    dc = amap.clamp(xi, u, w, d)
    cex = replay(dc)
    if cex is None and dc is not None and tuple(dc) != tuple(d):
        raise Relaxed("the model violates the condition only within the enclosure's linear relaxation "
                      "(docs/semantics.md §1.13), not for the exact sampled plant")
    return cex
