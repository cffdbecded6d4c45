"""Tightest parameters of the grid relations.

For the claimed β, the smallest κ for which the relation's obligations hold:

* step (Defs. 2, 3, cond. 2): κ is made a variable of every decomposed negated query and
  maximised (z3's exact optimisation); the supremum of the violating κ over all pieces is
  the tightest κ.  It is *attained* (the claim holds at κ*) when every piece's supremum
  is strict.  A final exact query at κ* confirms it.
* init (cond. 1): the exact distance of the initial states.

For the 2-norm (quadratic, outside the optimiser) an exact rational bisection on the
decision procedure brackets κ*.  The smallest β that can hold at all is the largest
induced norm ‖W A_e W⁻¹‖ over the plant's maps (the growth of the ε-ball in one step).
"""
from __future__ import annotations

from fractions import Fraction


from ..model.numbers import fmt, to_json_number
from . import relation_checks as rc
from .context import CheckContext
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
    rm = ctx.relation(role)
    vals = [induced_norm(rm.plant.maps[e.map].A, rm.weights, rm.rel.norm) for e in rm.plant.edges]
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


def tightest_kappa(ctx: CheckContext, role: str) -> dict:
    rm = ctx.relation(role)
    step = rc.acasr_step if rm.rel.kind == "acASR" else rc.acsr_step
    init_k = _init_kappa(ctx, role)
    out = {"claimed_kappa": fmt(rm.rel.kappa), "beta": fmt(rm.rel.beta), "norm": rm.rel.norm}
    sb = smallest_beta(ctx, role)
    if rm.rel.norm == "2":
        import sympy
        from .explicit import explicit_acasr_step, explicit_acsr_step
        out["smallest_beta"] = str(sb)
        out["smallest_beta_text"] = f"{sb} ≈ {float(sympy.N(sb, 20)):.6g}"
        exp = explicit_acasr_step if rm.rel.kind == "acASR" else explicit_acsr_step
        return {**out, **_bisect(ctx, role, exp, init_k)}
    out["smallest_beta"] = to_json_number(sb)
    out["smallest_beta_text"] = fmt(sb) + ("" if sb < 1 else " (no β < 1 works)")
    from .catalogue import explicit_fits
    kx = None
    if explicit_fits(ctx, role):
        try:   # the explicit engine's closed form, confirmed below by the symbolic engine
            from .explicit import ExplicitUnsupported, explicit_tightest_kappa
            kx, _, _ = explicit_tightest_kappa(ctx, role)
        except ExplicitUnsupported:
            kx = None
    if kx is not None:
        kstar = max(kx, init_k)
        confirm = step(ctx, role, kappa=kstar)
        below = step(ctx, role, kappa=kstar - Fraction(1, 10 ** 12)) if kstar > 0 and kx >= init_k else None
        ok = confirm.verdict == HOLDS and (below is None or below.verdict == VIOLATED)
        if ok:
            return {**out, "tightest_kappa": to_json_number(kstar), "attained": True, "tightest_kappa_text": fmt(kstar),
                    "confirmation": confirm.verdict, "route": "closed form (explicit engine), confirmed by exact symbolic "
                    "queries at κ* (holds) and κ* − 10⁻¹² (violated)"}
    sups: list = []
    res = step(ctx, role, sup_kappa=sups)
    if res.verdict != HOLDS and res.verdict != VIOLATED and res.reason:
        return {**out, "tightest_kappa": None, "tightest_kappa_text": f"unknown ({res.reason})", "route": "optimisation"}
    if any(v is None for _, v, _ in sups):
        return {**out, "tightest_kappa": None, "route": "optimisation",
                "tightest_kappa_text": f"none: the step condition fails for every κ with β = {fmt(rm.rel.beta)}"}
    kstar, attained = Fraction(0), True
    for _, v, att in sups:
        if v > kstar:
            kstar, attained = v, not att
        elif v == kstar and att:
            attained = False
    if init_k > kstar:
        kstar, attained = init_k, True
    confirm = step(ctx, role, kappa=kstar)
    text = fmt(kstar) if attained else f"{fmt(kstar)} (not attained: every κ > {fmt(kstar)} holds)"
    return {**out, "tightest_kappa": to_json_number(kstar), "attained": attained and confirm.verdict == HOLDS,
            "tightest_kappa_text": text, "confirmation": confirm.verdict, "route": "exact optimisation (z3 Optimize) per piece"}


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


def tightest_parameters(ctx: CheckContext) -> dict:
    return {role: tightest_kappa(ctx, role) for role in ("c", "o")}
