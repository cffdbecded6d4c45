"""``relcheck show``: a summary of a design and its abstractions.

Only the abstractions the pipeline uses (those of the c- and o-relations) have their
transition tables built; an unused abstraction is listed with its lattice and marked
unused.  :func:`format_summary` is terminal text: every design-derived string goes
through :func:`relcheck.io.safe_text.one_line`.
"""
from __future__ import annotations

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
           "edges": [f"{e.source}→{e.target} ({e.map})" for e in p.edges],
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
                     f"{L(r['abstraction'])}, {r['norm']}-norm, inputs {r['inputs']}")
    return "\n".join(lines)
