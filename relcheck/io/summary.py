"""``relcheck show``: a summary of a design and its abstractions.

Only the abstractions the pipeline uses (those of the c- and o-relations) have their
transition tables built; an unused abstraction is listed with its lattice and marked
unused.  :func:`format_summary` is terminal text: every design-derived string goes
through :func:`relcheck.io.safe_text.one_line`.
"""
from __future__ import annotations

from fractions import Fraction

from ..systems.abstraction import build_abstraction, used_abstractions
from ..model.design import Design
from ..model.numbers import fmt
from .safe_text import one_line


def _count(k: int):
    """A count for JSON (an int) or, beyond int64, its size as text."""
    return k if k.bit_length() < 63 else f"about 10^{int(k.bit_length() * 0.30103)}"


def design_summary(d: Design) -> dict:
    """The summary of ``relcheck show --json``: dimensions, modes, edges, inputs, and per
    abstraction its lattice and (when a relation uses it) its table's sizes and the pairs
    the out-of-domain semantics disables (docs/semantics.md §1.4)."""
    p = d.plant
    used = set(used_abstractions(d))
    out = {"title": d.title, "reference": d.reference, "dimension": p.n, "modes": list(p.modes),
           "edges": [f"{e.source}→{e.target} ({e.map})" + _guard_text(e) for e in p.edges],
           "inputs": ([[fmt(x) for x in u] for u in p.inputs.values] if p.inputs.kind == "finite"
                      else {"box": [[fmt(x) for x in p.inputs.box.lo], [fmt(x) for x in p.inputs.box.hi]]}),
           "abstractions": {}, "relations": {}, "unused_abstractions": sorted(set(d.abstractions) - used)}
    for name in d.abstractions:
        g = build_abstraction(d, name)
        a = g.spec
        entry = {"eta": [fmt(e) for e in a.eta], "lattice": [_count(k) for k in g.lattice.shape],
                 "cells": _count(g.ncells), "inputs": len(a.inputs), "ties": a.ties,
                 "out_of_domain": a.out_of_domain, "used": name in used}
        if name in used:
            entry.update({
                "states": g.system.n_states, "transitions": g.system.n_transitions,
                "pairs_with_successor_outside_domain": g.blocked_pairs,
                "pairs_disabled_under_block": g.blocked_pairs,
                "pairs_disabled_under_drop": g.dead_pairs_drop,
            })
        out["abstractions"][name] = entry
    for name, r in d.relations.items():
        out["relations"][name] = {"abstraction": r.abstraction, "kind": r.kind, "kappa": fmt(r.kappa),
                                  "beta": fmt(r.beta), "lambda": fmt(r.lam), "norm": r.norm,
                                  "inputs": r.matching.kind}
        if r.directions:
            out["relations"][name]["directions"] = [[fmt(x) for x in row] for row in r.directions]
    sampled = sampled_maps(d)
    if sampled:
        out["sampled_maps"] = sampled
    return out


def _guard_text(e) -> str:
    return "" if e.when is None else " when u ∈ {" + ", ".join("(" + ", ".join(fmt(x) for x in u) + ")" for u in e.when) + "}"


def _exact(M) -> list[list[str]]:
    return [[str(x) for x in row] for row in M]


def sampled_maps(d: Design) -> dict:
    """Each sampled (continuous-time) map's enclosure as exact rational strings ("p/q"):
    τ, the centres and radii of Φ = e^{Aτ}, Γ_B, γ_c and Γ_E, the arb precision used and the
    widest radius, so that anyone can re-check the enclosure (docs/semantics.md §1.13)."""
    out = {}
    for name, m in d.plant.maps.items():
        sm = m.source
        if sm is None:
            continue
        parts = {"Phi": sm.Phi, "Gamma_B": sm.Gamma_B, "gamma_c": sm.gamma_c}
        if sm.Gamma_E is not None:
            parts["Gamma_E"] = sm.Gamma_E
        out[name] = {"tau": str(sm.tau), "precision_bits": sm.precision_bits, "width": str(sm.width()),
                     **{k: {"centre": _exact(e.centre), "radius": _exact(e.radius)} for k, e in parts.items()}}
    return out


def _list(items, limit: int = 40) -> str:
    items = list(items)
    shown = ", ".join(items[:limit])
    return shown if len(items) <= limit else f"{shown}, … ({len(items)} in all)"


def format_summary(s: dict) -> str:
    """The text form of :func:`design_summary` (every name through :func:`one_line`)."""
    L = one_line
    lines = [L(s["title"]), f"  plant: n = {s['dimension']}, modes {L(_list(s['modes']))}, inputs {L(s['inputs'])}",
             f"  mode edges: {L(_list(s['edges']))}"]
    for name, a in s["abstractions"].items():
        head = (f"  abstraction {L(name)}: η = {L(a['eta'])}, lattice {' × '.join(map(str, a['lattice']))} = "
                f"{a['cells']} cells")
        if not a["used"]:
            lines.append(f"{head}, {a['inputs']} inputs: unused (no relation c or o uses it; no table built)")
            continue
        lines.append(f"{head}, {a['states']} states, {a['inputs']} inputs, {a['transitions']} transitions,"
                     f" ties {a['ties']}, out-of-domain {a['out_of_domain']}")
        lines.append(f"      (state, input) pairs with a successor outside the domain: {a['pairs_with_successor_outside_domain']}"
                     f" (disabled under block: {a['pairs_disabled_under_block']}, under drop: {a['pairs_disabled_under_drop']})")
    for name, r in s["relations"].items():
        lines.append(f"  relation {L(name)}: ({r['kappa']}, {r['beta']}, {r['lambda']})-{r['kind']} on abstraction "
                     f"{L(r['abstraction'])}, "
                     + (f"polyhedral ∞-norm ({len(r['directions'])} directions)" if "directions" in r else f"{r['norm']}-norm")
                     + f", inputs {r['inputs']}")
    for name, m in s.get("sampled_maps", {}).items():
        w = Fraction(m["width"])
        lines.append(f"  map {L(name)}: sampled over τ = {m['tau']} (zero-order hold), validated enclosure, widest radius "
                     f"{'0' if w == 0 else f'≈ {float(w):.3g}'} ({m['precision_bits']}-bit arb; exact values: --json)")
    return "\n".join(lines)
