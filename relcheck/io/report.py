"""Reports: the terminal table, SMT-LIB2 files, report.json and report.md."""
from __future__ import annotations

from fractions import Fraction

import hashlib
import re
from pathlib import Path

from .outdir import atomic_write, make_dir, pause_point
from .safe_text import md_code, md_fence, md_text, one_line


def results_table(results) -> str:
    """The terminal table of ``results`` (every cell through :func:`safe_text.one_line`:
    a counterexample summary quotes design data)."""
    rows = [("obligation", "verdict", "queries", "time", "note")]
    for r in results:
        note = one_line(r.counterexample.summary if r.counterexample else (r.reason or r.route))
        if len(note) > 90:
            note = note[:87] + "..."
        rows.append((one_line(r.id), r.verdict, str(r.queries), f"{r.seconds * 1000:.0f} ms", note))
    w = [max(len(row[i]) for row in rows) for i in range(4)]
    out = []
    for n, row in enumerate(rows):
        out.append("  ".join(c.ljust(w[i]) for i, c in enumerate(row[:4])) + "  " + row[4])
        if n == 0:
            out.append("  ".join("-" * x for x in w) + "  " + "-" * 4)
    return "\n".join(out)


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def write_smt2(directory, results) -> list[str]:
    """Write every kept query of ``results`` as ``DIR/<obligation>/<n>.smt2`` (each file
    atomically, no directory or file through a symbolic link: relcheck.io.outdir)."""
    d = make_dir(directory, parents=True)
    written = []
    for r in results:
        if not r.smt2:
            continue
        for p, text in zip(smt2_paths(r), _smt2_bodies(r)):
            make_dir((d / p).parent)
            atomic_write(d / p, text)
            written.append(str(d / p))
    return written


BUNDLE = 64   # obligations with more queries write one script with (reset) between queries


def smt2_paths(r) -> list[str]:
    """The paths under ``smt2/`` of ``r``'s kept queries: one file per query, or one
    ``all.smt2`` (queries separated by ``(reset)``) beyond :data:`BUNDLE` queries."""
    if len(r.smt2) > BUNDLE:
        return [f"{_safe(r.id)}/all.smt2"]
    return [f"{_safe(r.id)}/{i:04d}.smt2" for i in range(len(r.smt2))]


def _smt2_bodies(r) -> list[str]:
    if len(r.smt2) > BUNDLE:
        return ["\n(reset)\n".join(r.smt2) + "\n"]
    return list(r.smt2)


def parameters_text(params: dict) -> str:
    """The tightest-parameter lines of the terminal output."""
    lines = ["", "parameters:"]
    for role, p in params.items():
        lines.append(f"  {role}: claimed κ = {p['claimed_kappa']}, tightest κ = {p['tightest_kappa_text']}"
                     f" (β = {p['beta']}); smallest β that can hold: {p['smallest_beta_text']}")
    return "\n".join(lines)


SCHEMA = "relcheck.report/1"
# The readings of the paper the run relies on: (section of docs/semantics.md, topic, choice).
DECISIONS = [
    ("1.1", "norm", "the relations' norm is named per relation; the paper's |·| is read as the ∞-norm (κ = η for rounding to a 2η grid holds in the ∞-norm only)"),
    ("1.2", "ties", "rd_2, rd_1 and rd_Z use the tie rule declared in the design (the paper's example: half-up); the abstraction builder, the SMT encoder and the replay use the same rule"),
    ("1.3", "exactness", "every datum is an exact rational from parsing on; no binary float decides a verdict (floats only in plots)"),
    ("1.4", "domain exit", "an abstract successor outside the domain disables the input (block) or is removed (drop), as declared per abstraction"),
    ("1.5", "all ε", "ε is a real variable with ε ≥ κ in every step query: one query covers every ε"),
    ("1.6", "output condition", "the output condition is checked and reported; the observer filters candidates by the measurement (proof of Thm. 2), so it does not rely on it"),
    ("1.7", "implementable systems", "the observer and the controller have exactly one successor per measured output (Def. 5 and Def. 6 read with the measurement)"),
    ("1.8", "ε band", "the observer, the controller and thm2/thm4 use the reachable band ε1 ∈ [κ, (κ + λ·d_max)/(1−β)], ε2 ∈ [κ', (κ' + λ'·ď_max)/(1−β')] (d_max: the largest d over matched inputs; the band is [κ, κ/(1−β)] when λ = 0); whether thm2/thm4 also hold for every ε is reported"),
    ("1.9", "ď's type", "ď is read as U × Ǔ → ℝ≥0"),
    ("1.10", "side assumptions", "the four side assumptions of Thm. 3 (eqs. restrictive_R_Chat, assum_map, assum_R(epsilon), assum_Rcheck(epsilon)) are checked as obligations, never assumed"),
    ("1.11", "Ŝ_C", "Ŝ_C is synthesised from the specification (the permissive controller of docs/specifications.md: maximal for safety, rank-respecting for the liveness kinds), R̂_C the identity, unless an explicit automaton is given"),
]


def _is_paper(d) -> bool:
    return d.source == "mizoguchi-ushio-2016"


def smt2_digests(r) -> list[str]:
    """SHA-256 (hex) of each SMT-LIB file body :func:`write_smt2` writes for ``r``, in the
    order of :func:`smt2_paths`: the text relcheck decided, so that a re-solver can refuse
    a file that differs from it (:func:`relcheck.pipeline.crosscheck.cross_check_written`)."""
    if not r.smt2:
        return []
    return [hashlib.sha256(body.encode("utf-8")).hexdigest() for body in _smt2_bodies(r)]


def certification_json(cert) -> dict:
    """report.json of a certification (docs/report-schema.md, schema ``relcheck.report/1``)."""
    from ..smt import query as smt
    d = cert.design
    res = []
    for r in cert.results:
        j = r.to_json()
        j["smt2"] = [f"smt2/{p}" for p in smt2_paths(r)] if r.smt2 else []
        j["smt2_sha256"] = smt2_digests(r)
        res.append(j)
    return {
        "schema": SCHEMA,
        "design": {"title": d.title, "reference": d.reference, "source": d.source},
        "verdict": cert.verdict,
        "basis": cert.basis,
        "failed_stage": getattr(cert, "failed_stage", None),
        "solver": smt.solver_name(),
        "seconds": round(cert.seconds, 3),
        "obligations": res,
        "parameters": {"claimed": {role: {"kappa": str(r.kappa), "beta": str(r.beta), "lambda": str(r.lam), "norm": r.norm}
                                   for role, r in d.relations.items()},
                       "tightest": cert.parameters},
        "sizes": cert.sizes,
        "paper": ({"observer_states": 10, "controller_states": 27, "c_abstraction_states": 6724, "o_abstraction_states": 100,
                   "claims": {"c": "(0.005, 0.5, 0)-acASR", "o": "(0.05, 0.5, 0)-acSR", "closed_loop": "(0.055, 0.5, 0)-acASR"}}
                  if _is_paper(d) else {}),
        "decisions": [{"topic": t, "choice": c, "section": s} for s, t, c in DECISIONS],
        "extra": cert.extra,
    }


def _md_cex(ce) -> str:
    import json as _json
    body = _json.dumps(ce.to_json(), indent=1, ensure_ascii=False)
    if len(body) > 4000:
        body = body[:4000] + "\n…"
    return (f"**Counterexample** (replayed exactly: {'yes' if ce.replayed else 'no'}): {md_text(ce.summary)}\n\n"
            + md_fence(body, "json"))


def certification_markdown(cert, figures=()) -> str:
    """report.md.  Every design-derived string (title, reference, basis, statements,
    reasons, counterexample summaries and data) goes through the Markdown escapers of
    :mod:`relcheck.io.safe_text`: no heading, raw HTML or code-fence escape can come from
    the design."""
    from ..smt import query as smt
    d = cert.design
    T = md_text
    L = ["# relcheck proof-obligation report", "", f"**Design:** {T(d.title)}  ", f"**Reference:** {T(d.reference)}  ",
         f"**Verdict:** **{T(cert.verdict)}** — {T(cert.basis)}  ",
         f"**Solver:** {T(smt.solver_name())}; total time {cert.seconds:.2f} s", "",
         "## Summary", "", "| obligation | paper | verdict | queries | time |", "|---|---|---|---|---|"]
    for r in cert.results:
        adv = " (advice, not claimed)" if r.details.get("part_of_verdict") is False else ""
        L.append(f"| {md_code(r.id)} | {T(r.reference)} | **{T(r.verdict)}**{adv} | {r.queries} | {r.seconds * 1000:.0f} ms |")
    s = cert.sizes
    if s:
        paper = _is_paper(d)
        pc = (lambda v: f" | {v} |") if paper else (lambda v: " |")
        L += ["", "## Sizes", "", "| object | relcheck" + (" | paper |" if paper else " |"), "|---|---|" + ("---|" if paper else ""),
              f"| c-abstraction Ŝ | {s['c_abstraction_states']} states, {s['c_abstraction_transitions']} transitions" + pc("41·41·4 = 6724")]
        if "o_abstraction_states" in s:
            L.append(f"| o-abstraction Š | {s['o_abstraction_states']} states" + pc("5·5·4 = 100"))
        L += [f"| Ŝ_C (reachable) | {s['spec_states']} states, {s['spec_transitions']} transitions" + pc("Fig. 2 (not in the source)"),
              f"| S_C = Ŝ_C ×_R̂C Ŝ (reachable) | {s.get('composed_states', '?')} states" + pc("—")]
        if s.get("winning_states") is not None:
            L.append(f"| winning domain of the specification on Ŝ | {s['winning_states']} states" + pc("—"))
        if "observer_states" in s:
            L += [f"| observer S̃ (reachable in the closed loop) | {s['observer_states']} states, at most {s['max_observer_candidates']} candidates" + pc("10"),
                  f"| output-feedback controller bar-S_C (permissive) | {s['controller_states']} states, at most {s['max_controller_candidates']} candidates" + pc("27"),
                  f"| deployed controller (determinised, minimised; docs/deployment.md) | {s.get('deployed_controller_states') if s.get('deployed_controller_states') is not None else 'not built'} states" + pc("27")]
        L.append("")
        if paper:
            L.append("The sizes differ from the paper's because Fig. 2 (the paper's Ŝ_C) is not available: relcheck synthesises a "
                     "maximally permissive Ŝ_C from the documented specification (recurrence of |y_c − 1| ≤ δ, docs/specifications.md), "
                     "and the observer and controller are the implementable, measurement-filtered systems of docs/semantics.md §1.6–1.7 "
                     "(reachable part only, with the input chosen by the non-blocking belief game).")
    if cert.parameters:
        L += ["", "## Parameters", "", "| relation | claimed κ | tightest κ (claimed β) | smallest β that can hold | route |", "|---|---|---|---|---|"]
        for role, p in cert.parameters.items():
            L.append(f"| {T(role)} | {T(p['claimed_kappa'])} | {T(p['tightest_kappa_text'])} | {T(p['smallest_beta_text'])} "
                     f"| {T(p.get('route', ''))} |")
    ex = cert.extra
    if "thm4_every_epsilon" in ex:
        L += ["", "## Beyond the band", "",
              f"thm4.closed-loop for every ε1 ≥ κ, ε2 ≥ κ' (not only the reachable band): **{T(ex['thm4_every_epsilon']['verdict'])}**.  ",
              f"thm2.observer for every ε ≥ κ': **{T(ex.get('thm2_every_epsilon', {}).get('verdict', 'not run'))}**."]
        ce = ex["thm4_every_epsilon"].get("counterexample")
        if ce:
            L.append(f"\nOutside the band: {T(ce['summary'])}")
    if "enclosures" in ex:
        L += ["", "## Sampled maps", "",
              "Each continuous-time map is sampled with a validated enclosure: the map used is the rational centre, and "
              "every obligation quantifies over the enclosure term within the radii (docs/semantics.md §1.13; the exact "
              "centres and radii: `relcheck show DESIGN --json`).", "",
              "| map | τ | widest radius (enclosure width) |", "|---|---|---|"]
        for name, e in ex["enclosures"].items():
            w = Fraction(e["width"])
            L.append(f"| {md_code(name)} | {T(e['tau'])} | {T(e['width']) if w == 0 else f'≈ {float(w):.3g}'} |")
    if "plant_guarantee" in ex:
        L += _md_plant_guarantee(ex["plant_guarantee"])
    L += ["", "## Obligations", ""]
    for r in cert.results:
        L += [f"### {md_code(r.id)} — {T(r.verdict)}", "", f"*{T(r.reference)}*", ""]
        if r.statement:
            L += [f"Statement: {T(r.statement)}", ""]
        L += [f"Evidence: engine {T(r.engine or '—')}; route: {T(r.route or '—')}; {r.queries} queries; {r.seconds * 1000:.1f} ms.", ""]
        if r.reason:
            L += [f"Note: {T(r.reason)}", ""]
        if r.counterexample:
            L.append(_md_cex(r.counterexample))
    if figures:
        L += ["## Figures", ""] + [f"![{T(Path(f).stem)}](figures/{_safe(Path(f).name)})" for f in figures] + [""]
    L += ["## Decisions relied on", ""] + [f"- **{t}** (docs/semantics.md §{s}): {c}" for s, t, c in DECISIONS] + [""]
    return "\n".join(L)


def _md_plant_guarantee(pg: dict) -> list[str]:
    """The "Lattice and plant" section: each region as written, as synthesised on the
    lattice and as guaranteed for the real plant (docs/specifications.md)."""
    T = md_text
    L = ["", "## Lattice and plant", "",
         f"guarantee = {T(pg['guarantee'])}; certified distance between the real and the abstract state: "
         f"{T(pg['radius'])} (docs/specifications.md, Lattice and plant).", "",
         "| region | lo ≤ a·x ≤ hi | written | lattice (synthesis) | real plant |", "|---|---|---|---|---|"]
    for name, rows in pg.get("regions", {}).items():
        for row in rows:
            L.append(f"| {T(name)} | a = ({T(', '.join(row['a']))}) | {_iv(row['written'])} | {_iv(row['lattice'])} "
                     f"| {_iv(row['plant'])} |")
    return L


def _iv(pair) -> str:
    lo, hi = pair
    return md_text(f"[{'−∞' if lo is None else lo}, {'∞' if hi is None else hi}]")


def _with_run_id(doc: dict, run_id) -> dict:
    """``doc`` with ``run_id`` after its ``schema``/``format``/``kind`` keys (docs/output.md)."""
    if run_id is None:
        return doc
    head = [k for k in ("schema", "format", "kind") if k in doc]
    out = {k: doc[k] for k in head}
    out["run_id"] = run_id
    out.update((k, v) for k, v in doc.items() if k not in out)
    return out


def write_certification(cert, out, run_id: str | None = None) -> None:
    """report.json, report.md, smt2/, controller.json, deployed/, sc.json and figures/ in ``out``.

    The command line passes the staging directory of :class:`relcheck.io.outdir.OutputDir`
    and its ``run_id``, which every file that can carry one records (report.json
    ``run_id``, controller.json and sc.json ``run_id``, report.md's last line)."""
    import json as _json
    out = Path(out)
    write_smt2(out / "smt2", cert.results)
    pause_point("smt2-written")
    if cert.controller is not None:
        atomic_write(out / "controller.json", _json.dumps(_with_run_id(cert.controller.to_json(), run_id), indent=1))
        if getattr(cert.controller, "deployed", None) is not None:     # deployed/: docs/deployment.md
            from .c_export import write_deployed
            write_deployed(cert.controller.deployed, out / "deployed", cert.verdict,
                           {r.id: r.verdict for r in cert.results if r.id in ("thm4.deployed", "ctrl.nonblocking.deployed")})
    if cert.sc is not None and getattr(cert.sc, "labels", None) is not None:
        atomic_write(out / "sc.json", _json.dumps(_with_run_id(cert.sc.to_json(), run_id), indent=1))
    pause_point("controller-written")
    figures = []
    worker = getattr(cert, "figure_worker", None)
    if worker is not None and Path(worker.outdir).resolve() == (out / "figures").resolve():
        figures, err = worker.result()         # drawn while certify ran
        if err:
            cert.extra["figures_error"] = err
    else:
        try:
            from .report_figures import certification_figures
            make_dir(out / "figures")
            figures = certification_figures(cert, out / "figures")
        except Exception as e:  # figures are optional; the verdict never depends on them
            cert.extra["figures_error"] = str(e)
    atomic_write(out / "report.json", _json.dumps(_with_run_id(certification_json(cert), run_id), indent=1,
                                                  ensure_ascii=False))
    pause_point("report-json-written")
    md = certification_markdown(cert, figures)
    if run_id is not None:
        md = md.rstrip("\n") + f"\n\n---\n\nrelcheck run `{run_id}` (the run id of every file here: docs/output.md)\n"
    atomic_write(out / "report.md", md)
