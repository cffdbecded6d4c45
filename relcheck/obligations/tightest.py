"""Tightest parameters of the grid relations (docs/semantics.md §2.9).

For the claimed β, the smallest κ for which the relation's obligations hold:

* step (Defs. 2, 3, cond. 2), ∞- and 1-norms: decided exactly by the explicit engine
  (:mod:`.explicit.tightest`): "none" with the reason where no κ works (an expanding map,
  a blocked or missing matched input, no successor in a target mode), else κ* from closed
  forms and an exact optimisation (real-only queries with κ a variable, an exact LP per
  polyhedron).  κ* is confirmed by the symbolic and the explicit engine at κ* (holds, or
  violated when not attained) and just below it (violated).  Only when the exact route has
  no answer (an unsupported shape, a solver timeout, a lattice too large to enumerate) is
  κ made a variable of every decomposed symbolic query and maximised by z3's optimiser;
  its failure is reported as "optimiser gave up".
* step, 2-norm: an exact rational bisection on the decision procedure brackets κ*.
* init (cond. 1): the exact distance of the initial states.

The smallest β that can hold at all is the largest induced norm ‖W A_e W⁻¹‖ over the
plant's maps (the growth of the ε-ball in one step); for a polyhedral norm or an enclosed
map, the largest growth over the unit ball's vertices with the enclosure's term.

Polyhedral norms and enclosed maps take the exact route too (∞-type norms).  For an
enclosed map the explicit engine decides the condition under the enclosure's linear
relaxation, as the symbolic engine does, so κ* is the smallest κ at which the relaxed
condition holds: the step holds there (sound), and the exact κ* is at most that much
smaller (just below κ*, an engine may answer unknown).
"""
from __future__ import annotations

from fractions import Fraction
from functools import partial

from ..model.numbers import fmt, to_json_number
from .def2 import acsr_step
from .def3 import acasr_step
from .catalogue import explicit_fits
from .context import CheckContext
from .explicit import ExplicitUnsupported, explicit_acasr_step, explicit_acsr_step
from .explicit.expanding import growth
from .explicit.tightest import explicit_tightest
from .result import HOLDS, VIOLATED


def induced_norm(A, weights, norm: str):
    """Exact ‖W A W⁻¹‖ (a sympy number for the 2-norm)."""
    n = len(A)
    M = [[Fraction(A[i][j]) * weights[i] / weights[j] for j in range(n)] for i in range(n)]
    if norm == "inf":
        return max(sum(abs(x) for x in row) for row in M)
    if norm == "1":
        return max(sum(abs(M[i][j]) for i in range(n)) for j in range(n))
    import sympy          # only the 2-norm needs it (importing sympy costs ~0.4 s)
    S = sympy.Matrix(M)
    ev = (S.T * S).eigenvals()
    return sympy.sqrt(max(ev, key=lambda e: sympy.N(e, 50)))


def smallest_beta(ctx: CheckContext, role: str):
    """The smallest β that can hold at all (docs/semantics.md §2.9): the largest growth of a
    ball in one step over the plant's maps: the induced norm ‖W A_e W⁻¹‖ (exact; a sympy
    algebraic number for the 2-norm); for a polyhedral norm or an enclosed map (∞, 1) the
    max over the unit ball's vertices of ‖A v‖ plus the enclosure's term
    (:func:`.explicit.expanding.growth`), below which the step fails for every κ."""
    rm = ctx.relation(role)
    maps = [rm.plant.maps[e.map] for e in rm.plant.edges]
    if rm.rel.norm != "2" and (not rm.norm.diagonal or any(m.radius is not None for m in maps)):
        return max(growth(rm.norm, m)[0] for m in maps)
    vals = [induced_norm(m.A, rm.weights, rm.rel.norm) for m in maps]
    if rm.rel.norm == "2":
        import sympy
        return max(vals, key=lambda v: sympy.N(v, 50))
    return max(vals)


def _init_kappa(ctx, role) -> Fraction:
    rm = ctx.relation(role)
    scale, off = rm.rel.scale, rm.rel.offset
    best = Fraction(0)
    def need(dist):   # smallest κ with dist ≤ ρ(κ)
        return max(Fraction(0), (dist - off) / scale) if scale > 0 else Fraction(0)
    def dist(a, b):
        v = rm.norm_value([Fraction(x) - Fraction(y) for x, y in zip(a, b)])
        if rm.rel.norm == "2":
            import sympy
            r = sympy.sqrt(sympy.Rational(v.numerator, v.denominator))
            return Fraction(str(sympy.nsimplify(r))) if r.is_rational else None
        return v
    if rm.rel.kind == "acASR":
        for mode, pt in rm.grid.spec.initial:
            ds = []
            for s in rm.plant.initial:
                if s.mode != mode:
                    continue
                near = s.point if s.point is not None else tuple(min(max(Fraction(c), lo), hi)
                                                                 for c, lo, hi in zip(pt, s.box.lo, s.box.hi))
                ds.append(dist(pt, near))
            if ds and all(d is not None for d in ds):
                best = max(best, need(min(ds)))
    else:
        for s in rm.plant.initial:
            if s.point is None:
                continue
            ds = [dist(s.point, pt) for m, pt in rm.grid.spec.initial if m == s.mode]
            if ds and all(d is not None for d in ds):
                best = max(best, need(min(ds)))
    return best


def tightest_kappa(ctx: CheckContext, role: str, executor=None) -> dict:
    """The tightest κ of the role's relation for its claimed β (module docstring): the
    exact route of the explicit engine for the ∞- and 1-norms, the bisection for the
    2-norm, the optimiser as the last resort."""
    rm = ctx.relation(role)
    step = acasr_step if rm.rel.kind == "acASR" else acsr_step
    init_k = _init_kappa(ctx, role)
    out = {"claimed_kappa": fmt(rm.rel.kappa), "beta": fmt(rm.rel.beta), "norm": rm.rel.norm}
    sb = smallest_beta(ctx, role)
    if rm.rel.norm == "2":
        import sympy
        out["smallest_beta"] = str(sb)
        out["smallest_beta_text"] = f"{sb} ≈ {float(sympy.N(sb, 20)):.6g}"
        exp = explicit_acasr_step if rm.rel.kind == "acASR" else explicit_acsr_step
        return {**out, **_bisect(ctx, role, exp, init_k)}
    out["smallest_beta"] = to_json_number(sb)
    out["smallest_beta_text"] = fmt(sb) + ("" if sb < 1 else " (no β < 1 works)")
    why = "the c-abstraction is too large for the explicit engine" if role == "c" else \
        "the o-abstraction is too large for the explicit engine"
    if explicit_fits(ctx, role):
        got, why = _exact(ctx, role, step, init_k, executor)
        if got is not None:
            return {**out, **got}
    return {**out, **_optimise(ctx, role, step, init_k, why, executor)}


def _below(kstar: Fraction) -> Fraction:
    """The κ just below κ* at which the confirmation expects a violation: κ* − 10⁻¹²,
    or κ*/2 when κ* is smaller than that (a positive κ, meaningful for any rational κ*)."""
    return kstar - min(Fraction(1, 10 ** 12), kstar / 2)


def _exact(ctx, role, step, init_k, executor=None):
    """The explicit engine's exact answer, confirmed by the symbolic engine; ``(None,
    why)`` when it has none (the caller falls back to the optimiser)."""
    rm = ctx.relation(role)
    try:
        ans = explicit_tightest(ctx, role)
    except ExplicitUnsupported as exc:
        return None, f"exact route: {exc}"
    if ans.status == "unknown":
        return None, f"exact route: {ans.reason}"
    if ans.status == "none":
        return {"tightest_kappa": None, "route": ans.route,
                "tightest_kappa_text": f"none: the step condition fails for every κ with β = {fmt(rm.rel.beta)} "
                                       f"({ans.reason})"}, ""
    kx = ans.kappa
    kstar = max(kx, init_k)
    attained = ans.attained or init_k > kx
    checks = {"at": (kstar, HOLDS if attained else VIOLATED)}
    if kstar > 0 and kx >= init_k:
        checks["below"] = (_below(kstar), VIOLATED)
    exp = partial(explicit_acasr_step if rm.rel.kind == "acASR" else explicit_acsr_step, executor=executor)
    engines = [("explicit", exp)] if _explicit_only(rm) else [("symbolic", partial(step, executor=executor)),
                                                              ("explicit", exp)]
    seen = {}
    for name, (k, want) in checks.items():
        for engine, fn in engines:
            r = fn(ctx, role, kappa=k)
            seen[f"{name}:{engine}"] = r.verdict
            if r.verdict in (HOLDS, VIOLATED) and r.verdict != want:
                return {"tightest_kappa": None, "route": ans.route,
                        "tightest_kappa_text": f"unknown (the engines disagree: the exact route gives κ* = {fmt(kstar)}, "
                                               f"but the {engine} engine answers {r.verdict} at κ = {fmt(k)})"}, ""
    text = fmt(kstar) if attained else f"{fmt(kstar)} (not attained: every κ > {fmt(kstar)} holds)"
    below = f" and κ* − δ = {fmt(checks['below'][0])} (violated)" if "below" in checks else ""
    relaxed = "" if all(m.radius is None for m in rm.plant.maps.values()) else (
        "; enclosed maps: κ* of the enclosure's linear relaxation |ξ_j| ≤ M_j + e_j ρ(ε), an upper bound of the "
        "exact κ*")
    decided = [e for e, _ in engines if seen[f"at:{e}"] in (HOLDS, VIOLATED)]
    by = (" and ".join(decided) + " queries") if decided else "no engine (every confirmation was undecided)"
    skipped = ("; the symbolic confirmation is not run for a polyhedral norm or a sampled map (its queries at κ* "
               "stay undecided for minutes; `relcheck check --engine symbolic` asks them)") if len(engines) == 1 else ""
    got = {"tightest_kappa": to_json_number(kstar), "attained": attained, "tightest_kappa_text": text,
           "confirmation": seen.get("at:symbolic", seen["at:explicit"]), "confirmations": seen,
           "route": f"{ans.route}, confirmed by exact {by} at κ* "
                    f"({'holds' if attained else 'violated'}){below}{relaxed}{skipped}"}
    if "below" in checks and attained:      # violated at the first, holds at the second
        got["bracket"] = [to_json_number(checks["below"][0]), to_json_number(kstar)]
    return got, ""


def _explicit_only(rm) -> bool:
    """Whether κ* is confirmed by the explicit engine alone: a polyhedral norm or a sampled
    map, where the symbolic queries at the boundary κ* do not finish in useful time."""
    return not rm.norm.diagonal or any(m.radius is not None for m in rm.plant.maps.values())


def _optimise(ctx, role, step, init_k, why, executor=None) -> dict:
    """The last resort: z3's optimiser over the symbolic engine's decomposed queries."""
    rm = ctx.relation(role)
    sups: list = []
    res = step(ctx, role, sup_kappa=sups)
    if res.verdict != HOLDS and res.verdict != VIOLATED and res.reason:
        return {"tightest_kappa": None, "route": "optimisation (last resort: " + why + ")",
                "tightest_kappa_text": f"unknown (optimiser gave up: {res.reason})"}
    if any(v is None for _, v, _ in sups):
        return {"tightest_kappa": None, "route": "optimisation",
                "tightest_kappa_text": f"none: the step condition fails for every κ with β = {fmt(rm.rel.beta)}"}
    kstar, attained = Fraction(0), True
    for _, v, att in sups:
        if v > kstar:
            kstar, attained = v, not att
        elif v == kstar and att:
            attained = False
    if init_k > kstar:
        kstar, attained = init_k, True
    confirm = step(ctx, role, kappa=kstar, executor=executor)
    text = fmt(kstar) if attained else f"{fmt(kstar)} (not attained: every κ > {fmt(kstar)} holds)"
    return {"tightest_kappa": to_json_number(kstar), "attained": attained and confirm.verdict == HOLDS,
            "tightest_kappa_text": text, "confirmation": confirm.verdict,
            "route": "exact optimisation (z3 Optimize) per piece (last resort: " + why + ")"}


def _bisect(ctx, role, step, lo_init, iters=24) -> dict:
    """Exact rational bisection of κ (2-norm).  Returns a bracket [lo, hi]: violated at
    lo, holds at hi."""
    rm = ctx.relation(role)
    hi = max(rm.rel.kappa, Fraction(1, 10 ** 9))
    for _ in range(40):
        if step(ctx, role, kappa=hi).verdict == HOLDS:
            break
        hi *= 2
    else:
        return {"tightest_kappa": None, "tightest_kappa_text": "not found (no κ up to the search limit)", "route": "bisection"}
    lo = max(lo_init - Fraction(1, 10 ** 12), Fraction(0))
    if step(ctx, role, kappa=lo).verdict == HOLDS:
        return {"tightest_kappa": to_json_number(lo), "tightest_kappa_text": fmt(lo), "route": "bisection"}
    for _ in range(iters):
        mid = (lo + hi) / 2
        if step(ctx, role, kappa=mid).verdict == HOLDS:
            hi = mid
        else:
            lo = mid
    return {"tightest_kappa": to_json_number(hi), "bracket": [to_json_number(lo), to_json_number(hi)],
            "tightest_kappa_text": f"in ({float(lo):.9g}, {float(hi):.9g}] (holds at {float(hi):.9g})",
            "route": "exact rational bisection (2-norm)"}


def tightest_parameters(ctx: CheckContext, executor=None) -> dict:
    """report.json's ``parameters.tightest``: :func:`tightest_kappa` for each relation (c,
    and o if any); ``executor``: where the symbolic confirmations' queries go (one whose
    tasks leave this process sends them as shards)."""
    return {role: tightest_kappa(ctx, role, executor) for role in ctx.roles}
