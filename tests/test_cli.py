"""The command line (issues 6 and 7): exit codes, bad input, --out, atomic reports.

Exit codes: 0 holds/certified, 1 violated, 3 unknown, 2 bad input or usage (one clear
message, no traceback).  Certification runs use tests/designs/cases/certify-small.toml
(certifies in a few seconds); the paper's certify (~60 s) is not run here.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from relcheck.obligations.catalogue import CATALOGUE

CASES = Path(__file__).parent / "designs" / "cases"
SMALL = CASES / "certify-small.toml"
HOSTILE = "__import__('os').system('touch /tmp/relcheck_pwned')"


def run(*args, cwd=None, timeout=300):
    env = {k: v for k, v in os.environ.items() if k != "RELCHECK_DEBUG"}
    p = subprocess.run([sys.executable, "-m", "relcheck.cli", *map(str, args)], capture_output=True, text=True,
                       cwd=cwd, env=env, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def assert_bad_input(rc, out, err, *fragments):
    assert rc == 2, (rc, out, err)
    assert "Traceback" not in err and "Traceback" not in out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("relcheck: error:"), err
    for f in fragments:
        assert f in lines[0], (f, lines[0])


# ------------------------------------------------------------------------- check
def test_check_holds_exit_0():
    rc, out, err = run("check", CASES / "base-1d.toml", "--quiet")
    assert rc == 0, err
    assert "overall: holds" in out


def test_check_violated_exit_1():
    rc, out, err = run("check", CASES / "kappa-small.toml", "--quiet")
    assert rc == 1, err
    assert "overall: violated" in out


def test_check_json_has_the_documented_keys():
    rc, out, err = run("check", "--json")   # the paper
    assert rc == 1, err   # the output condition fails (docs/semantics.md §1.6)
    doc = json.loads(out)
    assert {"obligations", "parameters"} <= set(doc)
    assert [o["id"] for o in doc["obligations"]] == [o.id for o in CATALOGUE]
    for o in doc["obligations"]:
        assert {"id", "reference", "verdict", "seconds", "queries", "counterexample"} <= set(o)
        assert o["verdict"] in ("holds", "violated", "unknown")
        assert (o["counterexample"] is not None) == (o["verdict"] == "violated")
    ce = next(o for o in doc["obligations"] if o["id"] == "o.output-consistency")["counterexample"]
    assert ce["replayed"] is True


@pytest.fixture
def solver_says_unknown(monkeypatch):
    """Every solver query answers unknown (as after a timeout), whatever the machine's
    speed: the deterministic form of "a tiny --timeout"."""
    from relcheck.smt import query as smt

    def check(self):
        self.reason = "timeout (forced by the test)"
        return smt.UNKNOWN
    monkeypatch.setattr(smt.Query, "check", check)


def test_check_unknown_solver_is_unknown_exit_3(solver_says_unknown, capsys):
    """output-aligned's output condition holds; when the solver answers unknown it is
    unknown (exit 3) with the solver's reason, never holds (in process, so the patched
    solver is the one the command uses)."""
    from relcheck.cli.main import main
    rc = main(["check", str(CASES / "output-aligned.toml"), "--only", "o.output-consistency", "--engine", "symbolic",
               "--json"])
    out = capsys.readouterr().out
    assert rc == 3, out
    doc = json.loads(out)
    [o] = doc["obligations"]
    assert o["verdict"] == "unknown" and "forced" in o["reason"] and o["counterexample"] is None
    assert doc["verdict"] == "unknown"


def test_check_tiny_timeout_is_unknown_exit_3():
    """A 1 µs budget (1 ms after rounding) on a violated step: whether the solver finds
    the counterexample in time depends on the machine, so the answer may be unknown (exit
    3, with the timeout as reason) or violated with an exactly replayed counterexample
    (exit 1); never holds.  The normal run is violated."""
    design = CASES / "kappa-small.toml"
    rc, out, err = run("check", design, "--only", "c.acasr.step", "--engine", "symbolic", "--timeout", "1e-6", "--json")
    doc = json.loads(out)
    [o] = doc["obligations"]
    assert o["verdict"] != "holds" and doc["verdict"] != "holds"
    if o["verdict"] == "unknown":
        assert rc == 3 and "timeout" in o["reason"], (out, err)
    else:
        assert rc == 1 and o["verdict"] == "violated" and o["counterexample"]["replayed"] is True
    rc, out, err = run("check", design, "--only", "c.acasr.step", "--engine", "symbolic", "--json")
    assert rc == 1 and json.loads(out)["obligations"][0]["verdict"] == "violated"


def test_show_paper_sizes():
    rc, out, err = run("show")
    assert rc == 0, err
    assert "6724" in out and "100" in out
    assert "41 × 41" in out and "5 × 5" in out


def test_the_program_freezes_its_objects_before_the_exit_and_a_library_call_does_not():
    """main() as the program leaves its objects out of the interpreter's last collection
    (the exit is 0.1–0.2 s shorter); called with arguments (a library caller, a test) it
    leaves the caller's garbage collector as it was.  Both print the same summary."""
    code = ("import gc, sys\n"
            "from relcheck.cli.main import main\n"
            "lib = main(['show'])\n"
            "after_lib = gc.get_freeze_count()\n"
            "sys.argv = ['relcheck', 'show']\n"
            "prog = main()\n"
            "print('FREEZE', lib, after_lib, prog, gc.get_freeze_count() > 0)\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines()[-1] == "FREEZE 0 0 0 True"
    summary = p.stdout.split("FREEZE")[0]
    half = len(summary) // 2
    assert summary[:half] == summary[half:] and "6724" in summary


# ------------------------------------------------------------------- bad input
@pytest.fixture
def write(tmp_path):
    def w(name, content):
        p = tmp_path / name
        (p.write_bytes if isinstance(content, bytes) else p.write_text)(content)
        return p
    return w


def small_text():
    return SMALL.read_text(encoding="utf-8")


def test_missing_file(tmp_path):
    assert_bad_input(*run("check", tmp_path / "nope.toml"), "not found")


def test_malformed_toml(write):
    assert_bad_input(*run("check", write("bad.toml", "format = 1\n[plant\ndimension = 2\n")), "malformed TOML", "line 2")


def test_unknown_key(write):
    text = small_text().replace("[plant]\n", "[plant]\ncolour = \"red\"\n", 1)
    assert_bad_input(*run("check", write("unknown.toml", text)), "plant.colour", "unknown key")


def test_binary_file(write):
    assert_bad_input(*run("check", write("bin.toml", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x01")), "not a text file")


def test_not_utf8(write):
    assert_bad_input(*run("check", write("latin1.toml", "title = \"caf\xe9\"\n".encode("latin-1"))), "not UTF-8")


def test_directory_as_design(tmp_path):
    assert_bad_input(*run("check", tmp_path), "directory")


def test_unknown_obligation_id():
    assert_bad_input(*run("check", CASES / "base-1d.toml", "--only", "c.acasr.nope"), "unknown obligation id")


def test_usage_error_exit_2():
    assert_bad_input(*run("check", "--timeout", "-1"), "--timeout", "finite number of seconds in (0, ")


@pytest.mark.parametrize("where", ["kappa", "matrix", "input"])
def test_hostile_strings_are_data(write, tmp_path, where):
    marker = tmp_path / "pwned"
    fixed = Path("/tmp/relcheck_pwned")
    if fixed.exists():
        fixed.unlink()
    attack = [HOSTILE, f"__import__('os').system('touch {marker}')"]
    if where == "kappa":
        attack += ["{0.__class__.__mro__}", "1/0", "2**3", "sqrt(2)"]
    text = small_text()
    for a in attack:
        s = json.dumps(a)   # a TOML basic string
        if where == "kappa":
            t = text.replace("kappa = 0.025", f"kappa = {s}", 1)
        elif where == "matrix":
            t = text.replace("A = [[0.5, 0], [0, 0.25]]", f"A = [[{s}, 0], [0, 0.25]]", 1)
        else:
            t = text.replace("values = [0.05, 0.1]", f"values = [{s}, 0.1]", 1)
        assert t != text
        rc, out, err = run("check", write("hostile.toml", t))
        assert_bad_input(rc, out, err, "not a number literal" if a not in ("1/0",) else "")
    assert not fixed.exists(), "a design string was executed"
    assert not marker.exists(), "a design string was executed"


def test_hostile_title_is_inert(write, tmp_path):
    marker = tmp_path / "pwned"
    text = small_text().replace('title = "case: certify-small (a design that certifies in a few seconds)"',
                                f"title = {json.dumps(HOSTILE + ' {0} %s ' + str(marker))}", 1)
    rc, out, err = run("check", write("title.toml", text), "--quiet", "--json")
    assert rc == 1, err   # the output condition, as for certify-small
    assert json.loads(out)["design"].startswith("__import__")
    assert not marker.exists() and not Path("/tmp/relcheck_pwned").exists()


# ------------------------------------------------------------------ certify + --out
def test_out_refuses_a_foreign_nonempty_directory(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    assert_bad_input(*run("certify", SMALL, "--out", out, "--quiet"), "not empty", "--force")
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    assert (out / "notes.txt").read_text() == "mine"


def test_out_refuses_a_file(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    assert_bad_input(*run("certify", SMALL, "--out", f, "--quiet"), "not a directory")
    assert f.read_text() == "x"


@pytest.fixture(scope="module")
def certified(tmp_path_factory):
    """certify-small with --force into a directory that already holds a foreign file."""
    out = tmp_path_factory.mktemp("cert") / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    rc, stdout, err = run("certify", SMALL, "--out", out, "--force", "--quiet")
    return rc, stdout, err, out


def test_certify_certified_exit_0(certified):
    rc, out, err, d = certified
    assert rc == 0, err
    assert "verdict: certified" in out
    assert "Traceback" not in err


def test_certify_force_replaces_a_foreign_directory_and_marks_it(certified):
    """--force replaces the whole directory (docs/output.md): the foreign file is gone, the
    marker names the run, and the directory is reusable without --force."""
    rc, out, err, d = certified
    assert not (d / "notes.txt").exists()
    marker = json.loads((d / ".relcheck").read_text(encoding="utf-8"))
    assert marker["run_id"] == json.loads((d / "report.json").read_text(encoding="utf-8"))["run_id"]
    from relcheck.io.outdir import OutputDir
    with OutputDir(d, force=False) as od:    # a directory relcheck wrote is replaceable without --force
        assert od.staging.is_dir()
    assert (d / ".relcheck").is_file()       # ... and left as it was when nothing is committed


def test_report_json_complete_and_no_temp_files(certified):
    rc, out, err, d = certified
    doc = json.loads((d / "report.json").read_text(encoding="utf-8"))
    assert doc["verdict"] == "certified"
    assert {"schema", "design", "verdict", "obligations", "parameters", "sizes"} <= set(doc)
    for o in doc["obligations"]:
        assert {"id", "reference", "statement", "verdict", "seconds", "queries", "counterexample", "smt2"} <= set(o)
        for rel in o["smt2"]:
            assert (d / rel).is_file()
    leftovers = [p for p in d.rglob("*") if ".tmp" in p.name]
    assert not leftovers


def test_report_md_names_every_obligation(certified):
    rc, out, err, d = certified
    doc = json.loads((d / "report.json").read_text(encoding="utf-8"))
    md = (d / "report.md").read_text(encoding="utf-8")
    ids = [o["id"] for o in doc["obligations"]]
    assert set(o.id for o in CATALOGUE) <= set(ids) and "thm4.closed-loop" in ids
    for i in ids:
        assert f"`{i}`" in md, i


def test_certify_strict_fails_on_a_violated_hypothesis():
    rc, out, err = run("certify", SMALL, "--strict", "--quiet")
    assert rc == 1, err   # certified, but o.output-consistency is violated
    assert "verdict: certified" in out


def test_certify_violated_exit_1(write):
    text = small_text().replace("kappa = 0.025", "kappa = 0.02", 1)
    rc, out, err = run("certify", write("k.toml", text), "--quiet")
    assert rc == 1, err
    assert "verdict: violated" in out


def _timed_out_are_never_holds(doc):
    timed_out = [o for o in doc["obligations"] if "timeout" in (o.get("reason") or "")]
    for o in timed_out:
        if "decided by the explicit engine" in o["reason"]:
            # auto: the symbolic engine timed out and the exact per-cell engine decided;
            # the steps hold on both designs (tests/test_verdict_table.py, proofs/)
            assert o["engine"] == "explicit" and o["verdict"] == "holds", o["id"]
        elif o["verdict"] == "violated":
            # some piece timed out, another gave a counterexample: violated beats unknown,
            # and only on a model replayed exactly (which piece finishes first is timing)
            assert o["counterexample"] and o["counterexample"]["replayed"] is True, o["id"]
        else:
            assert o["verdict"] == "unknown", o["id"]
    return timed_out


def test_certify_tiny_timeout_is_unknown_never_holds(tmp_path):
    """The paper with a 1 ms budget per query: whatever timed out is unknown (or decided
    by the exact engine), never holds; the verdict is certified only when thm4.closed-loop
    itself was decided within the budget (how much finishes depends on the machine)."""
    out = tmp_path / "out"
    rc, stdout, err = run("certify", "--timeout", "1e-6", "--quiet", "--out", out)
    doc = json.loads((out / "report.json").read_text(encoding="utf-8"))
    _timed_out_are_never_holds(doc)
    t4 = next(o for o in doc["obligations"] if o["id"] == "thm4.closed-loop")
    if doc["verdict"] == "certified":
        assert rc == 0 and t4["verdict"] == "holds"
    else:
        assert rc == 3 and doc["verdict"] == "unknown" and t4["verdict"] != "holds", (stdout, err)


def test_certify_names_the_undecided_hypotheses(monkeypatch):
    """The solver answers unknown on c.acasr.step's queries only (deterministic, in
    process): thm4.closed-loop is decided directly and the basis names c.acasr.step as
    unknown."""
    from relcheck.io.loader import load_design
    from relcheck.obligations.context import Options
    from relcheck.pipeline.certify import certify
    from relcheck.smt import query as smt
    real = smt.Query.check

    def check(self):
        if self.name.startswith("c.acasr.step"):
            self.reason = "timeout (forced by the test)"
            return smt.UNKNOWN
        return real(self)
    monkeypatch.setattr(smt.Query, "check", check)
    cert = certify(load_design(SMALL), Options(engine="symbolic"), tightest=False, jobs=1)
    step = cert.result("c.acasr.step")
    assert step.verdict == "unknown" and "forced" in step.reason
    assert cert.result("thm4.closed-loop").verdict == "holds"
    assert cert.verdict == "certified" and "c.acasr.step (unknown)" in cert.basis


# --------------------------------------------------------------- atomic report.json
@pytest.fixture(scope="module")
def cert():
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    from relcheck.obligations.context import Options
    return certify(load_design(SMALL), Options(keep_smt2=True), tightest=False)


def _no_temp(d: Path):
    return [p.name for p in d.rglob("*") if ".tmp" in p.name]


def test_crash_while_serialising_leaves_no_report(cert, tmp_path, monkeypatch):
    from relcheck.io.report import write_certification
    real = json.dumps

    def dumps(obj, *a, **k):
        if isinstance(obj, dict) and "schema" in obj:
            raise RuntimeError("simulated crash while serialising report.json")
        return real(obj, *a, **k)
    monkeypatch.setattr(json, "dumps", dumps)
    with pytest.raises(RuntimeError, match="simulated"):
        write_certification(cert, tmp_path)
    assert not (tmp_path / "report.json").exists()
    assert not (tmp_path / "report.md").exists()
    assert not _no_temp(tmp_path)


def test_crash_keeps_the_previous_report_intact(cert, tmp_path, monkeypatch):
    from relcheck.io.report import write_certification
    write_certification(cert, tmp_path)
    before = (tmp_path / "report.json").read_bytes()
    json.loads(before)
    real = json.dumps

    def dumps(obj, *a, **k):
        if isinstance(obj, dict) and "schema" in obj:
            raise KeyboardInterrupt   # Ctrl-C while the new report is being built
        return real(obj, *a, **k)
    monkeypatch.setattr(json, "dumps", dumps)
    with pytest.raises(KeyboardInterrupt):
        write_certification(cert, tmp_path)
    assert (tmp_path / "report.json").read_bytes() == before


def _half_write(monkeypatch, exc):
    """The low-level write of relcheck.io.outdir.atomic_write writes half of a report.json
    temp file, then fails."""
    from relcheck.io import outdir
    real = outdir._write_all

    def write_all(fd, data):
        if os.path.basename(os.readlink(f"/proc/self/fd/{fd}")).startswith(".report.json"):
            real(fd, data[: len(data) // 2])
            raise exc
        return real(fd, data)
    monkeypatch.setattr(outdir, "_write_all", write_all)


def test_crash_mid_write_never_exposes_a_partial_report(cert, tmp_path, monkeypatch):
    from relcheck.io.report import write_certification
    write_certification(cert, tmp_path)
    before = (tmp_path / "report.json").read_bytes()
    _half_write(monkeypatch, OSError(28, "No space left on device"))
    with pytest.raises(OSError):
        write_certification(cert, tmp_path)
    assert (tmp_path / "report.json").read_bytes() == before    # old report, whole


def test_crash_mid_write_leaves_no_temp_file(cert, tmp_path, monkeypatch):
    from relcheck.io.report import write_certification
    _half_write(monkeypatch, KeyboardInterrupt())
    with pytest.raises(KeyboardInterrupt):
        write_certification(cert, tmp_path)
    assert not (tmp_path / "report.json").exists()
    assert not _no_temp(tmp_path), _no_temp(tmp_path)


@pytest.mark.slow
def test_certify_the_paper(tmp_path):
    """The paper's example end to end (about a minute; run with -m slow)."""
    out = tmp_path / "paper"
    rc, stdout, err = run("certify", "--out", out, "--quiet", timeout=1200)
    assert rc == 0, err
    doc = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert doc["verdict"] == "certified"
    assert doc["sizes"]["c_abstraction_states"] == 6724 and doc["sizes"]["o_abstraction_states"] == 100
    md = (out / "report.md").read_text(encoding="utf-8")
    assert all(f"`{o['id']}`" in md for o in doc["obligations"])
