"""One PNG per curve from results.json (matplotlib, Agg backend)."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FAM = {"P": "paper plant (4 channel modes)", "D2": "two-mode actuator channel"}


def _xy(points, key):
    xs, ys, cut = [], [], []
    for p in points:
        st = p.get("status", "ok")
        v = key(p)
        if st == "ok" and v is not None:
            xs.append(p["cells"])
            ys.append(v)
        elif st == "timeout":
            cut.append((p["cells"], p.get("lower_bound_s")))
    return xs, ys, cut


def _plot(ax, points, key, label, **kw):
    xs, ys, cut = _xy(points, key)
    line = None
    if xs:
        line, = ax.plot(xs, ys, marker="o", label=label, **kw)
    if cut:
        col = line.get_color() if line else kw.get("color")
        ax.scatter([c for c, _ in cut], [t for _, t in cut], marker="^", s=80, color=col,
                   label=f"{label}: killed at the cap (time > marker)", zorder=5)
    return line


def _explicit_op(op, with_build=False):
    def key(p):
        o = p.get("ops", {}).get(op, {})
        if "median_s" not in o:
            return None
        return o["median_s"] + (p["ops"]["build"]["median_s"] if with_build and "build" in p["ops"] else 0.0)
    return key


def _explicit_pts(points, op):
    out = []
    for p in points:
        o = p.get("ops", {}).get(op, {})
        if "median_s" in o:
            out.append({**p, "status": "ok"})
        elif o.get("status") == "timeout":
            out.append({**p, "status": "timeout", "lower_bound_s": o.get("lower_bound_s")})
    return out


def _finish(fig, ax, path, title, xlabel="lattice cells (per mode)", ylabel="time (s), median", legend_out=False):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    if legend_out:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path.name


def plot_all(R, out: Path) -> list[str]:
    out = Path(out)
    figs = []
    eng = R.get("engines", {})
    sym, exp = eng.get("symbolic", {}), eng.get("explicit", {})
    for name, kappa, op, title in (("engines_proof.png", "eta", "proof", "c.acasr.step proof (κ = η, holds)"),
                                   ("engines_counterexample.png", "0.99eta", "cex",
                                    "c.acasr.step counterexample (κ = 0.99η, violated)")):
        fig, ax = plt.subplots(figsize=(7.5, 4.8))
        for fam in ("P", "D2"):
            _plot(ax, sym.get(fam, {}).get(kappa, []), lambda p: p.get("median_s"), f"symbolic, {FAM[fam]}")
        for fam in ("P", "D2"):
            pts = _explicit_pts(exp.get(fam, []), op)
            _plot(ax, pts, _explicit_op(op), f"explicit check, {FAM[fam]}", linestyle="--")
            _plot(ax, pts, _explicit_op(op, True), f"explicit build + check, {FAM[fam]}", linestyle=":")
        if op == "cex":
            ax.axhline(10, color="red", lw=0.8, ls="--", label="target at 10⁹ cells: 10 s")
        figs.append(_finish(fig, ax, out / name, title))
    # tightest κ
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for fam, pts in eng.get("symbolic_tightest", {}).items():
        _plot(ax, pts, lambda p: p.get("median_s"), f"symbolic route (z3 Optimize), {FAM[fam]}")
    for fam in ("D2", "P"):
        pts = exp.get(fam, [])
        _plot(ax, _explicit_pts(pts, "tightest_closed"), _explicit_op("tightest_closed"),
              f"explicit closed form, {FAM[fam]}", linestyle="--")
        _plot(ax, _explicit_pts(pts, "tightest_auto"), _explicit_op("tightest_auto"),
              f"library tightest_kappa (closed form + 2 symbolic confirmations), {FAM[fam]}", linestyle="-.")
    figs.append(_finish(fig, ax, out / "tightest_kappa.png", "tightest κ search (c-relation)"))
    # crossover, D2
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for kappa, op, lab in (("eta", "proof", "proof"), ("0.99eta", "cex", "counterexample")):
        _plot(ax, sym.get("D2", {}).get(kappa, []), lambda p: p.get("median_s"), f"symbolic {lab}")
        pts = _explicit_pts(exp.get("D2", []), op)
        _plot(ax, pts, _explicit_op(op, True), f"explicit {lab} (build + check)", linestyle="--")
    for key, ls in (("D2:proof", "-"), ("D2:counterexample", "--")):
        c = (eng.get("crossover", {}).get(key) or {}).get("with_build") or {}
        if c.get("cells"):
            ax.axvline(c["cells"], color="grey", ls=ls, lw=0.8)
            ax.text(c["cells"], 0.02, f" {key.split(':')[1]} crossover ≈ {c['cells']:.2g} cells",
                    rotation=90, fontsize=7, va="bottom", transform=ax.get_xaxis_transform())
    figs.append(_finish(fig, ax, out / "engines_crossover.png",
                        "both engines side by side (two-mode channel): the crossover"))
    # synthesis
    syn = R.get("synthesis", {})
    if syn.get("dcdc") or syn.get("vehicle"):
        for name, metric, ylabel in (("synthesis_time.png", "time", "time (s), median"),
                                     ("synthesis_memory.png", "memory", "tracemalloc peak (MiB)")):
            fig, ax = plt.subplots(figsize=(7.5, 4.8))
            for kind, lab in (("dcdc", "safety, DCDC-shaped (2-D, 2 inputs)"),
                              ("vehicle", "reach-avoid, vehicle-shaped (3-D, 49 inputs)")):
                pts = [p for p in syn.get(kind, []) if p.get("status") == "ok"]
                pts.sort(key=lambda p: p["transitions"])
                xs = [p["transitions"] for p in pts]
                if metric == "time":
                    l, = ax.plot(xs, [p["full"]["median_s"] for p in pts], marker="o", label=f"{lab}: full call")
                    ax.plot(xs, [p["solve"]["median_s"] for p in pts], marker="x", ls="--", color=l.get_color(),
                            label=f"{lab}: fixed point, predecessor lists built")
                else:
                    l, = ax.plot(xs, [p["tracemalloc_peak_mb"] for p in pts], marker="o", label=lab)
                    ax.plot(xs, [p["array_mb"] for p in pts], ls=":", color=l.get_color(),
                            label=f"{lab}: the system's own arrays (src, inp, dst)")
            if metric == "time":
                refs = syn.get("references", {})
                for kind, mk in (("dcdc", "s"), ("vehicle", "D")):
                    r = refs.get(kind)
                    if r:
                        ax.scatter([r["transitions"]], [r["scots_s"]], marker=mk, color="k", s=50,
                                   label=f"SCOTS v0.2 {kind}: {r['scots_s']} s", zorder=6)
                        ax.scatter([r["transitions"]], [10 * r["scots_s"]], marker=mk, facecolors="none",
                                   edgecolors="red", s=70, label=f"target (10× SCOTS {kind})", zorder=6)
            figs.append(_finish(fig, ax, out / name, f"synthesis {metric} against the number of transitions",
                                xlabel="transitions", ylabel=ylabel))
    # abstraction
    ab = R.get("abstraction", {})
    if ab.get("P"):
        for name, key, ylabel in (("abstraction_time.png", "median_s", "time (s), median"),
                                  ("abstraction_memory.png", "tracemalloc_peak_mb", "tracemalloc peak (MiB)")):
            fig, ax = plt.subplots(figsize=(7.5, 4.8))
            pts = [p for p in ab["P"] if p.get("status") == "ok"]
            ax.plot([p["cells"] for p in pts], [p[key] for p in pts], marker="o",
                    label="paper plant (4 modes, 2 inputs), c-domain scaled")
            d = ab.get("dcdc")
            if d and d.get("status") == "ok":
                ax.scatter([d["cells"]], [d[key]], marker="s", s=60, color="C1",
                           label=f"DCDC-sized one-mode affine (639,200 cells, 2 inputs): {d[key]:.3g}")
                ref = 0.30 if key == "median_s" else 49
                ax.scatter([d["cells"]], [ref], marker="s", s=60, color="k", label=f"SCOTS v0.2 DCDC: {ref}")
                if key == "median_s":
                    ax.scatter([d["cells"]], [0.9], marker="s", s=70, facecolors="none", edgecolors="red",
                               label="target (3× SCOTS)")
            figs.append(_finish(fig, ax, out / name, "abstraction building against the number of cells",
                                ylabel=ylabel))
    # observer
    obs = [p for p in R.get("observer", []) if p.get("o_states")]
    if obs:
        fig, ax = plt.subplots(figsize=(10, 4.8))
        obs.sort(key=lambda p: p["o_states"])
        parts = ["build_controller", "thm2.observer", "thm3.bold-rc", "thm4.closed-loop", "total"]
        for part in parts:
            xs, ys = [], []
            for p in obs:
                if p.get("status") == "ok" and part in p.get("median", {}):
                    xs.append(p["o_states"])
                    ys.append(max(p["median"][part], 1e-5))
            if xs:
                ax.plot(xs, ys, marker="o", label=part if part != "build_controller" else "observer + controller construction")
        cut = [p for p in obs if p.get("status") == "timeout"]
        if cut:
            ax.scatter([p["o_states"] for p in cut], [p["lower_bound_s"] for p in cut], marker="^", s=80, color="k",
                       label="killed at the cap (time > marker)")
        ax.axhline(2, color="red", lw=0.8, ls="--", label="target for the paper (100 o-states): 2 s")
        for p in obs:
            runs = p.get("runs") or [{}]
            txt = f"η'={p['o_eta']}" + (" (paper)" if p.get("paper") else "")
            if runs[-1].get("controller_states"):
                txt += f": {runs[-1]['observer_states']} obs., {runs[-1]['controller_states']} ctrl. states"
            ax.text(p["o_states"], 0.03, txt, fontsize=7, rotation=90, va="bottom", ha="right",
                    transform=ax.get_xaxis_transform())
        figs.append(_finish(fig, ax, out / "observer_controller.png",
                            "observer and controller (with ctrl.nonblocking, thm2–thm4) against the o-abstraction",
                            xlabel="o-abstraction states", ylabel="time (s)", legend_out=True))
    # certify stages
    cer = R.get("certify", {})
    if any("stages_median_s" in e for e in cer.values()):
        fig, ax = plt.subplots(figsize=(9.5, 4.2))
        names = [n for n, e in cer.items() if "stages_median_s" in e]
        stages = []
        for n in names:
            for s in cer[n]["stages_median_s"]:
                if s not in stages:
                    stages.append(s)
        left = [0.0] * len(names)
        for s in stages:
            vals = [cer[n]["stages_median_s"].get(s, 0.0) for n in names]
            ax.barh(names, vals, left=left, label=s)
            left = [a + b for a, b in zip(left, vals)]
        ax.axvline(5, color="red", lw=0.8, ls="--", label="target: 5 s")
        ax.set_xlabel("wall time (s), median stage durations of the cold runs")
        ax.set_title("relcheck certify end to end (cold subprocess), by stage", fontsize=10)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        fig.tight_layout()
        fig.savefig(out / "certify.png", dpi=110)
        plt.close(fig)
        figs.append("certify.png")
    return figs
