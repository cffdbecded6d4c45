"""The deployed controller as files: ``controller.json`` (exact data) and portable C99
``controller.c`` + ``controller.h`` (docs/deployment.md §4, the C API).

The C code allocates nothing and has no floating point: a measurement y is passed as its
integer levels k with y = Δ·k (Δ in the header; 1 for the paper's rd_Z sensor), the state
is one small integer, the tables are ``const`` arrays, and a step is a binary search over
the current state's measurements, sorted (O(log d), d ≤ the state's transitions).  The
function returns the index of the plant input to apply; the inputs are a table of exact
rationals (numerator, denominator).  An unknown measurement returns
``RELCHECK_UNKNOWN`` and keeps the state.
"""
from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

from ..model.errors import DesignError
from ..model.numbers import fmt, to_json_number

INT32 = (-(2 ** 31), 2 ** 31 - 1)
INT64 = (-(2 ** 63), 2 ** 63 - 1)


def comment_text(text: str) -> str:
    """Free text made safe inside a C block comment: printable ASCII except ``*`` (so no
    ``*/`` or ``/*`` can form), ``\\`` and ``?`` (a line splice, a trigraph); anything else
    is written as ``U+XXXX``."""
    safe = []
    for ch in str(text):
        if " " <= ch <= "~" and ch not in "*\\?":
            safe.append(ch)
        else:
            safe.append(f"U+{ord(ch):04X}")
    return "".join(safe)


def levels(D) -> dict:
    """Every measurement of D as integer levels k = y/Δ; a DesignError when one is not a
    multiple of Δ or does not fit int64.  ``{y: k}`` plus the C type of a level."""
    delta = Fraction(D.measurement.get("delta", 1))
    ys = set(D.initial_by_y) | {y for t in D.trans for y in t}
    out = {}
    for y in ys:
        k = []
        for x in y:
            q = Fraction(x) / delta
            if q.denominator != 1:
                raise DesignError("measurement", f"the measurement {to_json_number(x)} is not an integer multiple of "
                                  f"Δ = {to_json_number(delta)}", value=[to_json_number(v) for v in y])
            k.append(int(q))
        out[y] = tuple(k)
    flat = [v for k in out.values() for v in k] or [0]
    if not (INT64[0] <= min(flat) and max(flat) <= INT64[1]):
        raise DesignError("measurement", "a measurement level does not fit a 64-bit integer", value=max(flat, key=abs))
    ctype = "int32_t" if INT32[0] <= min(flat) and max(flat) <= INT32[1] else "int64_t"
    return {"levels": out, "ctype": ctype}


def _uint(n: int) -> tuple[str, int]:
    for t, bits in (("uint8_t", 8), ("uint16_t", 16), ("uint32_t", 32)):
        if n < 2 ** bits:
            return t, bits // 8
    raise DesignError("states", "too many states for the C export", value=n)


def footprint(D) -> dict:
    """Bytes of the constant tables (flash) and of the state (RAM), from the C types used."""
    lv = levels(D)
    n, e, ni = D.n_states, sum(len(t) for t in D.trans), len(D.initial_by_y)
    dim = int(D.measurement.get("dimension", 1))
    st, sb = _uint(n)            # n itself fits: the range check on q is not always false
    it, ib = _uint(max(len(D.inputs) - 1, 0))
    et, eb = _uint(e)
    lb = 4 if lv["ctype"] == "int32_t" else 8
    udim = len(D.inputs[0]) if D.inputs else 0
    flash = (n * ib + (n + 1) * eb + e * dim * lb + e * sb + ni * dim * lb + ni * sb + len(D.inputs) * udim * 16)
    return {"flash_table_bytes": flash, "ram_bytes": sb, "state_type": st, "input_index_type": it,
            "edge_index_type": et, "level_type": lv["ctype"], "states": n, "transitions": e}


def _rat(x) -> str:
    x = Fraction(x)
    if not (INT64[0] <= x.numerator <= INT64[1] and x.denominator <= INT64[1]):
        raise DesignError("inputs", "a plant input does not fit 64-bit numerator/denominator", value=to_json_number(x))
    return f"{{{x.numerator}LL, {x.denominator}LL}}"


def _header_comment(D, fp) -> list[str]:
    d = D.design
    delta = Fraction(D.measurement.get("delta", 1))
    lines = ["/*", " * relcheck deployed controller (generated; do not edit)",
             f" * Design: {comment_text(d.get('title', ''))}",
             f" * Reference: {comment_text(d.get('reference', ''))}" if d.get("reference") else None,
             f" * Design SHA-256 ({comment_text(d.get('sha256_of', 'file'))}): {comment_text(d.get('sha256', ''))}",
             f" * Verdict: {comment_text(D.verdict or 'not certified')}"
             + "".join(f"; {comment_text(k)}: {comment_text(v)}" for k, v in sorted(D.obligations.items())),
             " *" if D.verdict == "certified" else " * WARNING: this controller is NOT certified; do not deploy it.",
             f" * {D.n_states} states, {len(D.inputs)} distinct plant inputs, {fp['transitions']} transitions;",
             f" * tables {fp['flash_table_bytes']} bytes (const), state {fp['ram_bytes']} byte(s).",
             " *",
             " * Measurements: pass y as integer levels k with y = DELTA * k, DELTA = "
             + comment_text(to_json_number(delta)) + (" (the level is the measured value)." if delta == 1 else "."),
             ]
    for c in D.measurement.get("constant_outputs", []):
        lv = [comment_text(to_json_number(Fraction(x) / delta)) for x in c["value"]]
        lines.append(f" * In mode(s) {comment_text(', '.join(c['modes']))} the sensor gives the constant "
                     f"y = ({comment_text(', '.join(to_json_number(x) for x in c['value']))}), e.g. a lost packet:")
        lines.append(f" * pass the level(s) ({', '.join(lv)}), as the plant's output rule says; the controller")
        lines.append(" * cannot tell it from a measured value with the same level, and the certificate covers both.")
    lines += [" * See docs/deployment.md of relcheck for the API and the certificate.", " */"]
    return [x for x in lines if x is not None]


def header(D, fp) -> str:
    """``controller.h``: the C99 interface of the deployed controller D (docs/deployment.md §4)."""
    dim = int(D.measurement.get("dimension", 1))
    udim = len(D.inputs[0]) if D.inputs else 0
    L = _header_comment(D, fp) + [
        "#ifndef RELCHECK_CONTROLLER_H", "#define RELCHECK_CONTROLLER_H", "", "#include <stdint.h>", "",
        f"#define RELCHECK_CERTIFIED {1 if D.verdict == 'certified' else 0}",
        f"#define RELCHECK_N_STATES {D.n_states}",
        f"#define RELCHECK_N_INPUTS {len(D.inputs)}     /* distinct plant inputs */",
        f"#define RELCHECK_INPUT_DIM {udim}     /* components of a plant input u */",
        f"#define RELCHECK_MEAS_DIM {dim}      /* components of a measurement y */",
        "#define RELCHECK_UNKNOWN (-1)      /* no transition on this measurement: the state is kept */", "",
        f"typedef {fp['level_type']} relcheck_level_t;     /* a measurement level k: y = DELTA * k */",
        f"typedef struct {{ {fp['state_type']} q; }} relcheck_state_t;", "",
        "/* An exact rational num/den (den > 0). */",
        "typedef struct { int64_t num; int64_t den; } relcheck_rational_t;", "",
        "/* The plant inputs: relcheck_inputs[i] is the u applied when a call returns i. */",
        "extern const relcheck_rational_t relcheck_inputs[RELCHECK_N_INPUTS][RELCHECK_INPUT_DIM];", "",
        "/* Start from the first measurement y0 (its levels): sets *state and returns the index",
        " * of the plant input to apply now, or RELCHECK_UNKNOWN (no initial state for y0). */",
        "int relcheck_init(relcheck_state_t *state, const relcheck_level_t y0[RELCHECK_MEAS_DIM]);", "",
        "/* One step: after applying the last input, measure y and call u = relcheck_step(&state, y);",
        " * returns the index of the plant input to apply now, or RELCHECK_UNKNOWN when the",
        " * controller has no transition on y (the state is kept; the certificate says this",
        " * cannot happen in the certified closed loop).  O(log d), d = transitions of the state. */",
        "int relcheck_step(relcheck_state_t *state, const relcheck_level_t y[RELCHECK_MEAS_DIM]);", "",
        "#endif", ""]
    return "\n".join(L)


def source(D, fp) -> str:
    """``controller.c``: D's tables (inputs, transitions sorted by measurement level, initial
    states) and the init/step functions (binary search per state)."""
    lv = levels(D)["levels"]
    dim = int(D.measurement.get("dimension", 1))
    n = D.n_states
    rows = []
    for s in range(n):
        rows.append(sorted(((lv[y], t) for y, t in D.trans[s].items())))
    first = [0]
    for r in rows:
        first.append(first[-1] + len(r))
    edges = [e for r in rows for e in r]
    inits = sorted((lv[y], s) for y, s in D.initial_by_y.items())
    arr = lambda xs: ", ".join(str(x) for x in xs)
    lvl = lambda k: "{" + arr(k) + "}"
    dummy_l, dummy_s = "{" + arr([0] * dim) + "}", "0"
    L = _header_comment(D, fp) + ['#include "controller.h"', "",
                                  "const relcheck_rational_t relcheck_inputs[RELCHECK_N_INPUTS][RELCHECK_INPUT_DIM] = {"]
    L += [f"    {{{', '.join(_rat(x) for x in u)}}},  /* {comment_text(', '.join(fmt(x) for x in u))} */" for u in D.inputs]
    L += ["};", "",
          "/* the input applied in each state (an index into relcheck_inputs) */",
          f"static const {fp['input_index_type']} out_[RELCHECK_N_STATES] = {{{arr(D.out)}}};", "",
          "/* the transitions of state q are first_[q] .. first_[q + 1] - 1, sorted by level */",
          f"static const {fp['edge_index_type']} first_[RELCHECK_N_STATES + 1] = {{{arr(first)}}};",
          f"static const relcheck_level_t level_[{max(len(edges), 1)}][RELCHECK_MEAS_DIM] = "
          f"{{{', '.join(lvl(k) for k, _ in edges) or dummy_l}}};",
          f"static const {fp['state_type']} to_[{max(len(edges), 1)}] = {{{arr(t for _, t in edges) or dummy_s}}};", "",
          "/* the initial state of each first measurement, sorted by level */",
          f"#define N_INIT_ {len(inits)}",
          f"static const relcheck_level_t init_level_[N_INIT_][RELCHECK_MEAS_DIM] = {{{', '.join(lvl(k) for k, _ in inits)}}};",
          f"static const {fp['state_type']} init_to_[N_INIT_] = {{{arr(s for _, s in inits)}}};", "",
          "static int cmp_(const relcheck_level_t *a, const relcheck_level_t *b)",
          "{", "    int i;", "    for (i = 0; i < RELCHECK_MEAS_DIM; i++) {",
          "        if (a[i] < b[i]) return -1;", "        if (a[i] > b[i]) return 1;", "    }", "    return 0;", "}", "",
          "/* the index in [lo, hi) of the row of keys equal to y, or -1 (binary search) */",
          "static long find_(const relcheck_level_t (*keys)[RELCHECK_MEAS_DIM], long lo, long hi, const relcheck_level_t *y)",
          "{", "    while (lo < hi) {", "        long mid = lo + (hi - lo) / 2;", "        int c = cmp_(keys[mid], y);",
          "        if (c == 0) return mid;", "        if (c < 0) lo = mid + 1; else hi = mid;", "    }", "    return -1;", "}", "",
          "int relcheck_init(relcheck_state_t *state, const relcheck_level_t y0[RELCHECK_MEAS_DIM])",
          "{", "    long i = find_(init_level_, 0, N_INIT_, y0);", "    if (i < 0) return RELCHECK_UNKNOWN;",
          "    state->q = init_to_[i];", "    return (int)out_[state->q];", "}", "",
          "int relcheck_step(relcheck_state_t *state, const relcheck_level_t y[RELCHECK_MEAS_DIM])",
          "{", "    long i;", "    if (state->q >= RELCHECK_N_STATES) return RELCHECK_UNKNOWN;   /* not a state: refuse */",
          "    i = find_(level_, (long)first_[state->q], (long)first_[state->q + 1], y);",
          "    if (i < 0) return RELCHECK_UNKNOWN;", "    state->q = to_[i];", "    return (int)out_[state->q];", "}", ""]
    return "\n".join(L)


def write_deployed(D, directory, verdict: str | None = None, obligations: dict | None = None) -> list[Path]:
    """controller.json, controller.c and controller.h in ``directory`` (created); the
    verdict and the deployed obligations' verdicts go into the files."""
    from .report import atomic_write
    if verdict is not None:
        D.verdict = verdict
    if obligations is not None:
        D.obligations = dict(obligations)
    fp = footprint(D)
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    data = D.to_json()
    data["c_export"] = fp
    files = [(d / "controller.json", json.dumps(data, indent=1, ensure_ascii=False)),
             (d / "controller.h", header(D, fp)), (d / "controller.c", source(D, fp))]
    for p, text in files:
        atomic_write(p, text)
    return [p for p, _ in files]
