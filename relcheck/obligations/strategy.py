"""How an obligation's queries are asked: the search strategy (docs/semantics.md §2.5–2.6).

An obligation says *what* to ask, as :class:`Family` objects: one family per (mode, input)
of a step condition, with a common part (the cell, ξ, ε, the abstract and plant
successors) asserted once in a solver scope, and :class:`Piece` objects on top — the
disjuncts of the negated condition (one piece for a decision; the decomposed disjuncts
for the tightest-κ optimisation).  A piece adds its failure formula in a scope of its own
and turns a model into a counterexample in the design's terms (its *inverse*, as CVXPY
pairs each reduction with one).  The strategy decides *how*:

* :func:`decide`: pass 1 asks every piece with a short budget, so that a counterexample
  in a later piece is not held up by a hard (number-theoretic) piece; on a large lattice
  pass 0 then looks for a counterexample of a deferred piece in a small window of cells at
  the lattice's corner (a model there is a genuine counterexample, an unsat window proves
  nothing and is forgotten); pass 2 asks the deferred pieces with the full timeout.
  Sound either way: *violated* rests on one replayed model, *holds* on every piece being
  unsat, anything else is *unknown*.
* on an executor whose tasks leave this process (Dask), :func:`decide` sends every piece
  as a self-contained script (:func:`decide_shards`): pass 1 and pass 2 as
  rounds of tasks, without the window pass, with the same verdict rule;
* :func:`suprema`: every piece in an optimiser, collecting the supremum of the violating κ
  (the tightest-κ search).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from ..model.errors import InternalError
from ..runtime.executor import ships_tasks
from ..smt import query as smt
from ..smt.task import SmtTask, auto_batch, declared, solve_tasks
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result

FIRST_PASS_MS = 50
WINDOW_MS = 250
WINDOW_CELLS = 10 ** 4      # lattices larger than this get the window pass
WINDOW = 64                 # cells per axis of a window


@dataclass
class Piece:
    """One disjunct of a family's negated condition."""

    label: str
    failure: Callable[[smt.Query], str]                           # its formula (own scope)
    replay: Callable[[smt.Query], Counterexample | None]          # model -> counterexample


@dataclass
class Family:
    """The queries of one (mode, input): ``open(q)`` asserts the common part and returns
    the pieces; ``cell`` are the cell's integer variables (for the window pass)."""

    label: str
    comment: str
    open: Callable[[smt.Query], list[Piece]]
    cell: list = field(default_factory=list)
    relaxed: bool = False      # the queries over-approximate the plant (an enclosure's linear bound)


class Run:
    """Bookkeeping of one obligation: queries, SMT-LIB2 texts, unknown reasons.  Decision
    queries reuse one solver, each family in a scope of its own (creating and dropping a
    solver costs about as much as a small check); the optimiser gets a fresh one."""

    def __init__(self, oid: str, timeout_ms: int, keep_smt2: bool = False):
        self.oid, self.timeout_ms, self.keep_smt2 = oid, timeout_ms, keep_smt2
        self.queries = 0
        self.smt2: list[str] = []
        self.unknown: list[str] = []
        self._last: smt.Query | None = None

    def query(self, label: str, expect=smt.UNSAT, *, optimize: bool = False, fresh: bool = False) -> smt.Query:
        """A query for one family (``fresh``: its own solver, e.g. a different logic)."""
        self.queries += 1
        name = f"{self.oid}:{label}"
        last = self._last
        if last is not None and not optimize and not last.optimize and not fresh:
            last.pop()                       # the previous family's scope
            last.name, last.expect, last.comments = name, expect, []
            last.set_timeout(self.timeout_ms)
            last.push()
            return last
        q = smt.Query(name, timeout_ms=self.timeout_ms, expect=expect, optimize=optimize,
                      share=last if last is not None else None)
        if not optimize and not fresh:
            q.push()
            self._last = q
        return q

    def solve(self, q: smt.Query) -> str:
        r = q.check()
        if self.keep_smt2:
            self.smt2.append(q.to_smt2())
        if r == smt.UNKNOWN:
            self.unknown.append(f"{q.name}: {q.reason}")
        return r

    def result(self, oid, reference, cex, seconds, engine="symbolic", route="", details=None) -> Result:
        verdict = VIOLATED if cex else (UNKNOWN if self.unknown else HOLDS)
        return Result(oid, reference, "", verdict, seconds, self.queries, engine, route, cex,
                      "; ".join(self.unknown[:3]), details=details or {}, smt2=self.smt2)


class Relaxed(Exception):
    """A model of a relaxed query (Family.relaxed) that the exact plant does not produce."""


def _replayed(q, piece: Piece, oid: str, relaxed: bool = False) -> Counterexample:
    cex = piece.replay(q)
    if cex is None:
        if relaxed:          # the model uses the slack of the enclosure's linear bound: undecided
            raise Relaxed(f"{q.name}: the model violates the condition only within the enclosure's linear "
                          "relaxation (docs/semantics.md §1.13), not for the exact sampled plant")
        raise InternalError(f"{oid}: the solver's model for {q.name} does not replay exactly")
    return cex


def _windows(lattice) -> list[tuple]:
    """One window of WINDOW cells per axis at the lattice's lower corner (the rest of the
    lattice, its upper boundary included, is covered by the full passes)."""
    lo = [(a, min(b, a + WINDOW - 1)) for a, b in zip(lattice.k_lo, lattice.k_hi)]
    return [tuple(zip(*lo))]


def decide(run: Run, families: list[Family], lattice=None, *, short_first: bool = True,
           executor=None) -> Counterexample | None:
    """The first replayed counterexample of the families' pieces, or None (then the verdict
    is holds unless ``run.unknown`` names an undecided piece).  ``lattice``: the cells'
    lattice, for the window pass; ``short_first=False``: one pass with the full timeout.
    ``executor`` whose tasks leave this process (Dask): the pieces as shards
    (:func:`decide_shards`, no window pass)."""
    if executor is not None and ships_tasks(executor):
        return decide_shards(run, families, executor, short_first=short_first)
    short = min(run.timeout_ms, FIRST_PASS_MS)
    passes = (1, 2) if short_first and short < run.timeout_ms else (2,)
    windows = _windows(lattice) if lattice is not None and lattice.size > WINDOW_CELLS else []
    if windows and 1 in passes:
        passes = (1, 0, 2)
    deferred: set = set()
    for pass_no in passes:
        for fam in families:
            if pass_no != 1 and 1 in passes and not any(k[0] == fam.label for k in deferred):
                continue
            q = run.query(fam.label)
            run.queries -= 1                  # counted per piece below
            for piece in fam.open(q):
                if pass_no != 1 and 1 in passes and (fam.label, piece.label) not in deferred:
                    continue
                run.queries += 1
                q.set_timeout(short if pass_no == 1 else min(run.timeout_ms, WINDOW_MS) if pass_no == 0
                              else run.timeout_ms)
                q.name = f"{run.oid}:{fam.label}:{piece.label}"
                q.comments = [f"{fam.comment}, piece {piece.label}"]
                q.push()
                q.add(piece.failure(q))
                if pass_no == 0:
                    cex = _window_pass(q, fam, piece, windows, run.oid)
                    q.pop()
                    if cex:
                        return cex
                    continue
                r = run.solve(q)
                if pass_no == 1 and r == smt.UNKNOWN:
                    run.unknown.pop()         # decided in a later pass
                    if run.keep_smt2:
                        run.smt2.pop()
                    deferred.add((fam.label, piece.label))
                    q.pop()
                    continue
                try:
                    cex = _replayed(q, piece, run.oid, fam.relaxed) if r == smt.SAT else None
                except Relaxed as exc:
                    run.unknown.append(str(exc))
                    cex = None
                q.pop()
                if cex:
                    return cex
        if pass_no == 1 and not deferred:
            break
    return None


def _window_pass(q, fam: Family, piece: Piece, windows, oid) -> Counterexample | None:
    for lo, hi in windows:
        q.push()
        q.add(*[f for k, a, b in zip(fam.cell, lo, hi) for f in (k >= a, k <= b)])
        r = q.check()
        try:
            cex = _replayed(q, piece, oid, fam.relaxed) if r == smt.SAT else None
        except Relaxed:
            cex = None           # a window model proves nothing either way
        q.pop()
        if cex:
            return cex
    return None


def suprema(run: Run, families: list[Family], kappa_name: str, out: list) -> None:
    """Ask every piece in an optimiser maximising the variable ``kappa_name``; append
    ``(query name, supremum or None if unbounded, attained)`` for every satisfiable piece
    (no entry when a piece never fails)."""
    for fam in families:
        q = run.query(fam.label, optimize=True)
        run.queries -= 1
        for piece in fam.open(q):
            run.queries += 1
            q.name = f"{run.oid}:{fam.label}:{piece.label}"
            q.comments = [f"{fam.comment}, piece {piece.label}"]
            q.push()
            q.add(piece.failure(q))
            if run.solve(q) == smt.SAT:
                opt = q.objective_value()
                out.append((q.name, None, False) if opt is None else (q.name, opt[0], not opt[1]))
            q.pop()


# ------------------------------------------------------------------ as shards
class _Rendered:
    """One (family, piece) as a stand-alone script: the family opened in a query of its
    own that is never solved here (a script builder), the piece's failure on top."""

    def __init__(self, run: Run, fam: Family, index: int):
        q = smt.Query(f"{run.oid}:{fam.label}", timeout_ms=run.timeout_ms, expect=smt.UNSAT)
        opened = fam.open(q)
        self.count = len(opened)            # the family's pieces
        self.query, self.piece, self.text = q, None, ""
        if index < len(opened):
            piece = self.piece = opened[index]
            q.name = f"{run.oid}:{fam.label}:{piece.label}"
            q.comments = [f"{fam.comment}, piece {piece.label}"]
            q.add(piece.failure(q))
            self.text = q.to_smt2()

    def task(self, timeout_ms, read=()) -> SmtTask:
        return SmtTask(self.query.name, self.text, read, timeout_ms)

    def kept(self, status) -> str:
        self.query.last = status
        return self.query.to_smt2()


def decide_shards(run: Run, families: list[Family], executor, *, short_first: bool = True) -> Counterexample | None:
    """:func:`decide` with every (family, piece) a shard on ``executor``: pass 1 asks every
    piece with the short budget in one round, pass 2 the undecided ones with the full
    timeout; the first satisfiable piece in (family, piece) order is asked again for its
    model (a stand-alone task that reads every constant), which is replayed exactly.
    Violated only with a replayed model, holds only if every piece is unsat; a failed
    task is unknown with its reason."""
    pieces = []
    for fam in families:
        first = _Rendered(run, fam, 0)
        pieces += [first] * (first.count > 0) + [_Rendered(run, fam, i) for i in range(1, first.count)]
    short = min(run.timeout_ms, FIRST_PASS_MS)
    budgets = (short, run.timeout_ms) if short_first and short < run.timeout_ms else (run.timeout_ms,)
    todo = pieces
    for n, budget in enumerate(budgets):
        last = n == len(budgets) - 1
        answers = solve_tasks(executor, [p.task(budget) for p in todo], batch=auto_batch(len(todo), executor.jobs))
        run.queries += len(todo)
        deferred = []
        for p, a in zip(todo, answers):
            if a.status == smt.UNKNOWN and not last:
                deferred.append(p)
                continue
            if run.keep_smt2:
                run.smt2.append(p.kept(a.status))
            if a.status == smt.UNKNOWN:
                run.unknown.append(f"{p.query.name}: {a.why(budget)}")
        for p, a in zip(todo, answers):
            if a.status == smt.SAT:
                cex = _model_replayed(run, p, executor)
                if cex is not None:
                    return cex
        if not deferred:
            return None
        todo = deferred
    return None


def _model_replayed(run: Run, p: _Rendered, executor) -> Counterexample | None:
    """A satisfiable piece's model (asked again, reading every constant) replayed; None
    with an unknown reason when that solve gives no model."""
    a = solve_tasks(executor, [p.task(run.timeout_ms, declared(p.text))])[0]
    if a.status != smt.SAT:
        run.unknown.append(f"{p.query.name}: satisfiable, but asked again for its model: {a.status} "
                           f"({a.why(run.timeout_ms)})")
        return None
    cex = p.piece.replay(a.model())
    if cex is None:
        raise InternalError(f"{run.oid}: the solver's model for {p.query.name} does not replay exactly")
    return cex
