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
  as agreement;
- a text that is not as relcheck writes it (:func:`header_problem`: a command inside the
  comment header, a second ``; expected status:`` line) is refused, not re-solved, and
  counts as a disagreement.

The cross-check re-solves exactly the text relcheck decided.  In memory
(:func:`cross_check`) these are the texts the run kept; for a written certification
(:func:`cross_check_written`) a file is re-solved only when its SHA-256 is the one
report.json recorded for it (``smt2_sha256``, docs/report-schema.md); a changed,
missing or unrecorded file is a disagreement.

:func:`cross_check` returns a JSON-ready dict (``agree`` is ``True`` only when nothing
disagrees and nothing that a verdict rests on is undecided).
"""
from __future__ import annotations

import hashlib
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
    """cvc5 and its version, for the report."""
    import cvc5
    return f"cvc5 {getattr(cvc5, '__version__', '?')}"


def expected_status(text: str) -> str:
    """The expected status written in a script's comments (``unknown`` when absent)."""
    m = _EXPECTED.search(text)
    return m.group(1) if m and m.group(1) in (SAT, UNSAT) else UNKNOWN


def query_name(text: str) -> str:
    """The query id in a script's ``; relcheck query`` comment (``""`` when absent)."""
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
    """z3's answer to a script (``error`` when z3 cannot read it)."""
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


def text_sha256(text: str) -> str:
    """The SHA-256 (hex) of a query text as UTF-8: what report.json's ``smt2_sha256`` holds."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


_QUERY_LINE = re.compile(r"^;\s*relcheck query\b", re.M)


def header_problem(text: str) -> str | None:
    """What is wrong with the comment header of a query text, or None.

    :meth:`relcheck.smt.query.Query.to_smt2` opens every query with comment lines: one
    ``; relcheck query <id>`` and one ``; expected status: <s>``, before any command.  A
    text with a command inside that header (a name that smuggled a line break:
    ``(assert false)``) or a second expected-status or query line is not a query relcheck
    wrote, and is never re-solved as if it were.  (``(set-info :status …)`` is not
    compared: it records the solver's answer, which differs from the expected status
    exactly when the obligation is violated.)"""
    lines = text.split("\n")
    head = []
    for line in lines:
        if not line.startswith(";"):
            break
        head.append(line)
    if not head or not _QUERY_LINE.match(head[0]):
        return "it does not begin with `; relcheck query`"
    if len(_QUERY_LINE.findall(text)) != 1:
        return "it has more than one `; relcheck query` line"
    if len(_EXPECTED.findall(text)) != 1:
        return "it has no single `; expected status:` line"
    if not any(_EXPECTED.match(h) for h in head):
        return "its `; expected status:` line comes after a command"
    return None


def _check_obligation(oid: str, verdict: str, texts, tms: int, z3: bool, disagreements: list, undecided: list,
                      refused: int = 0) -> dict:
    """Re-solve the query ``texts`` of one obligation (see the module docstring) and
    return its entry; ``refused`` queries were not re-solved (their text is not the one
    relcheck decided) and count against agreement."""
    counts = {SAT: 0, UNSAT: 0, UNKNOWN: 0, ERROR: refused}
    as_expected = opposite = 0
    rejected = refused
    for i, text in enumerate(texts):
        exp = expected_status(text)
        where = {"obligation": oid, "index": i, "query": query_name(text), "expected": exp}
        problem = header_problem(text)
        if problem is not None:
            counts[ERROR] += 1
            rejected += 1
            disagreements.append({**where, "why": f"the query text is not as relcheck writes it: {problem}; not re-solved"})
            continue
        status, note = solve_cvc5(text, tms)
        counts[status] += 1
        where["cvc5"] = status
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
            elif verdict == "holds" and status == _opposite(exp):
                disagreements.append({**where, "why": "holds was reported but cvc5 finds the query "
                                                      f"{status} (expected {exp})"})
        else:
            undecided.append({**where, "note": note})
    n = len(texts) + refused
    if rejected:                  # some text is not the one relcheck decided: never "agrees"
        agrees = False
    elif verdict == "holds":
        agrees = as_expected == n
    elif verdict == "violated":
        agrees = opposite >= 1
        if not agrees and counts[UNKNOWN] + counts[ERROR] == 0:
            disagreements.append({"obligation": oid, "why": "violated was reported but cvc5 answers every "
                                                            "query with its expected status"})
    else:
        agrees = None
    return {"verdict": verdict, "queries": n, "cvc5": counts, "agrees": agrees}


def _summary(per: dict, disagreements: list, undecided: list, n: int, source: str, z3: bool, timeout_s, t0) -> dict:
    decided = [v["agrees"] for v in per.values() if v["verdict"] in ("holds", "violated")]
    return {
        "solver": solver_name(), "available": True, "source": source, "queries": n,
        "agree": bool(decided) and all(decided) and not disagreements,
        "obligations": per, "disagreements": disagreements, "undecided": undecided[:50],
        "undecided_count": len(undecided), "z3_resolved": z3,
        "timeout_s": timeout_s, "seconds": round(time.perf_counter() - t0, 3),
    }


def _unavailable() -> dict:
    return {"solver": "cvc5", "available": False, "agree": None,
            "reason": "cvc5 is not installed (pip install cvc5); nothing was cross-checked"}


def cross_check(cert, *, timeout_s: float | None = None, z3: bool = True) -> dict:
    """Re-solve every kept query of ``cert`` (a :class:`relcheck.pipeline.certify.Certification`
    or a list of :class:`~relcheck.obligations.result.Result`) with cvc5 and compare (see
    the module docstring).  When ``cert`` is a certification that kept no query, the
    relation obligations are re-run with their queries kept.  Each obligation's entry
    records the SHA-256 of the texts it re-solved (``smt2_sha256``, as report.json does
    for the written files)."""
    t0 = time.perf_counter()
    if not available():
        return _unavailable()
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
        n += len(r.smt2)
        per[r.id] = _check_obligation(r.id, r.verdict, list(r.smt2), tms, z3, disagreements, undecided)
        per[r.id]["smt2_sha256"] = [text_sha256(t) for t in r.smt2]
    return _summary(per, disagreements, undecided, n, source, z3, timeout_s, t0)


MAX_REPORT_BYTES = 256 * 2 ** 20
MAX_QUERY_FILE_BYTES = 256 * 2 ** 20
_SMT2_PATH = re.compile(r"smt2/[A-Za-z0-9_.-]+/(?:[0-9]{4,}|all)\.smt2")


def cross_check_written(outdir, *, timeout_s: float = 60.0, z3: bool = True) -> dict:
    """Re-solve the SMT-LIB files of a written certification (``outdir/report.json`` and
    ``outdir/smt2/``) with cvc5, but only files whose SHA-256 is the one report.json
    recorded for them (``smt2_sha256``): a file that was changed after relcheck decided
    it, is missing, or has no recorded digest is a disagreement and is not re-solved."""
    import json
    from pathlib import Path
    from ..io.inputfile import read_capped
    t0 = time.perf_counter()
    if not available():
        return _unavailable()
    out = Path(outdir)
    raw = read_capped(out / "report.json", MAX_REPORT_BYTES, "report.json")
    try:
        doc = json.loads(raw.decode("utf-8"))
        if not isinstance(doc, dict):
            raise ValueError("not a JSON object")
    except (ValueError, RecursionError) as e:
        from ..model.errors import DesignFileError
        raise DesignFileError("", f"{out / 'report.json'}: not a relcheck report ({e})") from None
    tms = max(1, int(timeout_s * 1000))
    per, disagreements, undecided, n = {}, [], [], 0
    for o in doc.get("obligations", []):
        paths, digests = o.get("smt2") or [], o.get("smt2_sha256")
        if not paths:
            continue
        oid, verdict = str(o.get("id", "")), str(o.get("verdict", ""))
        texts, refused = [], 0
        if not isinstance(digests, list) or len(digests) != len(paths):
            disagreements.append({"obligation": oid, "why": "report.json records no SHA-256 for these files; "
                                                            "not re-solved (nothing shows they are what relcheck decided)"})
            per[oid] = _check_obligation(oid, verdict, [], tms, z3, disagreements, undecided, refused=len(paths))
            continue
        for rel, want in zip(paths, digests):
            where = {"obligation": oid, "file": str(rel)}
            if not isinstance(rel, str) or not _SMT2_PATH.fullmatch(rel):
                disagreements.append({**where, "why": "not a path relcheck writes; not re-solved"})
                refused += 1
                continue
            try:
                raw = read_capped(out / rel, MAX_QUERY_FILE_BYTES, "SMT-LIB file")
            except OSError as e:
                disagreements.append({**where, "why": f"cannot read it ({e}); not re-solved"})
                refused += 1
                continue
            got = hashlib.sha256(raw).hexdigest()
            if got != want:
                disagreements.append({**where, "why": f"the written file differs from the query relcheck decided "
                                                      f"(sha256 {got[:16]}…, recorded {str(want)[:16]}…); not re-solved"})
                refused += 1
                continue
            body = raw.decode("utf-8")
            texts += body[:-1].split("\n(reset)\n") if rel.endswith("/all.smt2") else [body]
        n += len(texts) + refused
        per[oid] = _check_obligation(oid, verdict, texts, tms, z3, disagreements, undecided, refused=refused)
    return _summary(per, disagreements, undecided, n, f"files written in {out}", z3, timeout_s, t0)
