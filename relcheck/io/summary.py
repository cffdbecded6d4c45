"""``relcheck show``: a summary of a design and its abstractions."""
from __future__ import annotations

from ..systems.abstraction import build_abstraction
from ..model.design import Design
from ..model.numbers import fmt


def design_summary(d: Design) -> dict:
    p = d.plant
    out = {"title": d.title, "reference": d.reference, "dimension": p.n, "modes": list(p.modes),
           "edges": [f"{e.source}→{e.target} ({e.map})" for e in p.edges],
           "inputs": ([[fmt(x) for x in u] for u in p.inputs.values] if p.inputs.kind == "finite"
                      else {"box": [[fmt(x) for x in p.inputs.box.lo], [fmt(x) for x in p.inputs.box.hi]]}),
           "abstractions": {}, "relations": {}}
    for name in d.abstractions:
        g = build_abstraction(d, name)
        a = g.spec
        out["abstractions"][name] = {
            "eta": [fmt(e) for e in a.eta], "lattice": list(g.lattice.shape), "cells": g.ncells,
            "states": g.system.n_states, "inputs": len(a.inputs), "transitions": g.system.n_transitions,
            "ties": a.ties, "out_of_domain": a.out_of_domain,
            "pairs_with_successor_outside_domain": g.blocked_pairs,
            "pairs_disabled_under_block": g.blocked_pairs,
            "pairs_disabled_under_drop": g.dead_pairs_drop,
        }
    for name, r in d.relations.items():
        out["relations"][name] = {"abstraction": r.abstraction, "kind": r.kind, "kappa": fmt(r.kappa),
                                  "beta": fmt(r.beta), "lambda": fmt(r.lam), "norm": r.norm,
                                  "inputs": r.matching.kind}
    return out


def format_summary(s: dict) -> str:
    lines = [s["title"], f"  plant: n = {s['dimension']}, modes {', '.join(s['modes'])}, inputs {s['inputs']}",
             f"  mode edges: {', '.join(s['edges'])}"]
    for name, a in s["abstractions"].items():
        lines.append(f"  abstraction {name}: η = {a['eta']}, lattice {' × '.join(map(str, a['lattice']))} = {a['cells']} cells,"
                     f" {a['states']} states, {a['inputs']} inputs, {a['transitions']} transitions,"
                     f" ties {a['ties']}, out-of-domain {a['out_of_domain']}")
        lines.append(f"      (state, input) pairs with a successor outside the domain: {a['pairs_with_successor_outside_domain']}"
                     f" (disabled under block: {a['pairs_disabled_under_block']}, under drop: {a['pairs_disabled_under_drop']})")
    for name, r in s["relations"].items():
        lines.append(f"  relation {name}: ({r['kappa']}, {r['beta']}, {r['lambda']})-{r['kind']} on abstraction "
                     f"{r['abstraction']}, {r['norm']}-norm, inputs {r['inputs']}")
    return "\n".join(lines)
