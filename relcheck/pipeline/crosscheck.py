"""Cross-check of relcheck's SMT queries with a second, independent solver: cvc5.

Every query an obligation keeps (``Options(keep_smt2=True)``) is an SMT-LIB2 script
written by :meth:`relcheck.smt.query.Query.to_smt2`: the assertions in force when z3 answered
(for the queries solved as pieces pushed on a common part: the common part and the
piece), with the obligation id and the expected status in comments::

    ; relcheck query c.acasr.step:00:u0:e0:coord0:+
    ; expected status: unsat

The expected status is the answer under which the query supports *holds*: ``unsat``
for a negated obligation (no counterexample), ``sat`` for a witness query (e.g. an
initial state related to an abstract one).  This module re-solves each script with
cvc5's Python API (``pip install cvc5``; nothing is installed or imported before it is
needed) and, unless asked not to, with z3 from the text, and compares:

- an obligation reported **holds** is confirmed when cvc5 answers the expected status on
  every one of its queries; a query where cvc5 answers the opposite is a disagreement;
- an obligation reported **violated** is confirmed when cvc5 answers the opposite of the
  expected status on at least one of its queries (the counterexample's query);
- per query, a decided cvc5 answer that differs from z3's answer on the same text is a
  disagreement whatever the verdict;
- a cvc5 ``unknown`` (timeout) or a script cvc5 cannot read is *undecided*: never counted
  as agreement.

:func:`cross_check` returns a JSON-ready dict (``agree`` is ``True`` only when nothing
disagrees and nothing that a verdict rests on is undecided).
"""
from __future__ import annotations

import re
import time

SAT, UNSAT, UNKNOWN, ERROR = "sat", "unsat", "unknown", "error"
_EXPECTED = re.compile(r"^;\s*expected status:\s*(\w+)", re.M)
_NAME = re.compile(r"^;\s*relcheck query\s+(\S+)", re.M)


def available() -> bool:
    """Whether cvc5's Python API can be imported."""
    try:
        import cvc5  # noqa: F401
    except Exception:
        return False
    return True


def solver_name() -> str:
    import cvc5
    return f"cvc5 {getattr(cvc5, '__version__', '?')}"


def expected_status(text: str) -> str:
    """The expected status written in a script's comments (``unknown`` when absent)."""
    m = _EXPECTED.search(text)
    return m.group(1) if m and m.group(1) in (SAT, UNSAT) else UNKNOWN


def query_name(text: str) -> str:
    m = _NAME.search(text)
    return m.group(1) if m else ""


def _with_logic(text: str) -> str:
    """z3 writes no ``set-logic``; cvc5 then warns on stderr and assumes ALL.  Say ALL."""
    if re.search(r"^\s*\(set-logic\b", text, re.M):
        return text
    return "(set-logic ALL)\n" + text


def solve_cvc5(text: str, timeout_ms: int = 60_000) -> tuple[str, str]:
    """``(status, note)`` of an SMT-LIB2 script under cvc5: status ``sat``, ``unsat``,
    ``unknown`` (with cvc5's reason) or ``error`` (the script could not be read)."""
    import cvc5
    try:
        tm = cvc5.TermManager()
        solver = cvc5.Solver(tm)
        solver.setOption("tlimit-per", str(max(1, int(timeout_ms))))
        sm = cvc5.SymbolManager(tm)
        parser = cvc5.InputParser(solver, sm)
        parser.setStringInput(cvc5.InputLanguage.SMT_LIB_2_6, _with_logic(text), query_name(text) or "query")
        answers = []
        while True:
            cmd = parser.nextCommand()
            if cmd.isNull():
                break
            out = cmd.invoke(solver, sm)
            if str(cmd).lstrip().startswith("(check-sat"):
                answers.append(str(out).strip())
    except Exception as e:  # parse errors, API errors: undecided, with the reason
        return ERROR, f"{type(e).__name__}: {e}"
    if len(answers) != 1:
        return ERROR, f"expected one check-sat, found {len(answers)}"
    a = answers[0]
    if a in (SAT, UNSAT):
        return a, ""
    return UNKNOWN, a


def solve_z3(text: str, timeout_ms: int = 60_000) -> str:
    from ..smt.query import check_smt2
    try:
        return check_smt2(text, timeout_ms)
    except Exception:
        return ERROR


def _opposite(status: str) -> str:
    return {SAT: UNSAT, UNSAT: SAT}.get(status, "")


def _results_of(obj):
    return list(obj.results) if hasattr(obj, "results") else list(obj)


def _regenerate(cert):
    """The relation obligations re-run with their queries kept (certify without --out
    keeps none).  Their verdicts must be the certification's."""
    from ..obligations.catalogue import run_obligations
    from ..obligations.context import CheckContext, Options
    opts = cert.ctx.options
    ctx = CheckContext(cert.design, Options(timeout_s=opts.timeout_s, engine=opts.engine, keep_smt2=True,
                                            decompose=opts.decompose))
    return run_obligations(ctx)


def cross_check(cert, *, timeout_s: float | None = None, z3: bool = True) -> dict:
    """Re-solve every kept query of ``cert`` (a :class:`relcheck.pipeline.certify.Certification`
    or a list of :class:`~relcheck.obligations.result.Result`) with cvc5 and compare (see
    the module docstring).  When ``cert`` is a certification that kept no query, the
    relation obligations are re-run with their queries kept."""
    t0 = time.perf_counter()
    if not available():
        return {"solver": "cvc5", "available": False, "agree": None,
                "reason": "cvc5 is not installed (pip install cvc5); nothing was cross-checked"}
    results = _results_of(cert)
    source = "queries kept by the run"
    if hasattr(cert, "results") and not any(r.smt2 for r in results):
        regenerated = _regenerate(cert)
        mine = {r.id: r.verdict for r in results}
        changed = [r.id for r in regenerated if r.id in mine and mine[r.id] != r.verdict]
        results = regenerated
        source = "relation obligations re-run with their queries kept"
        if changed:
            source += f" (verdicts differ from the certification's for {', '.join(changed)})"
    if timeout_s is None:
        timeout_s = cert.ctx.options.timeout_s if hasattr(cert, "ctx") else 60.0
    tms = max(1, int(timeout_s * 1000))
    per, disagreements, undecided, n = {}, [], [], 0
    for r in results:
        if not r.smt2:
            continue
        counts = {SAT: 0, UNSAT: 0, UNKNOWN: 0, ERROR: 0}
        as_expected = opposite = 0
        for i, text in enumerate(r.smt2):
            n += 1
            exp = expected_status(text)
            status, note = solve_cvc5(text, tms)
            counts[status] += 1
            where = {"obligation": r.id, "index": i, "query": query_name(text), "expected": exp, "cvc5": status}
            zs = None
            if z3:
                zs = solve_z3(text, tms)
                where["z3"] = zs
            if status in (SAT, UNSAT):
                if status == exp:
                    as_expected += 1
                elif status == _opposite(exp):
                    opposite += 1
                if zs in (SAT, UNSAT) and zs != status:
                    disagreements.append({**where, "why": "cvc5 and z3 answer differently on the same text"})
                elif r.verdict == "holds" and status == _opposite(exp):
                    disagreements.append({**where, "why": "holds was reported but cvc5 finds the query "
                                                          f"{status} (expected {exp})"})
            else:
                undecided.append({**where, "note": note})
        if r.verdict == "holds":
            agrees = as_expected == len(r.smt2)
        elif r.verdict == "violated":
            agrees = opposite >= 1
            if not agrees and counts[UNKNOWN] + counts[ERROR] == 0:
                disagreements.append({"obligation": r.id, "why": "violated was reported but cvc5 answers every "
                                                                 "query with its expected status"})
        else:
            agrees = None
        per[r.id] = {"verdict": r.verdict, "queries": len(r.smt2), "cvc5": counts, "agrees": agrees}
    decided = [v["agrees"] for v in per.values() if v["verdict"] in ("holds", "violated")]
    return {
        "solver": solver_name(), "available": True, "source": source, "queries": n,
        "agree": bool(decided) and all(decided) and not disagreements,
        "obligations": per, "disagreements": disagreements, "undecided": undecided[:50],
        "undecided_count": len(undecided), "z3_resolved": z3,
        "timeout_s": timeout_s, "seconds": round(time.perf_counter() - t0, 3),
    }
