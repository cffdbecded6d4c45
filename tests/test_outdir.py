"""What relcheck writes (issue 14, items 1, 2 and the output side of 5; docs/output.md).

- Fault injection: ``certify --out O`` of a violated design into an O that holds the
  complete result of a certified one, stopped (RELCHECK_TEST_PAUSE_AT, a SIGSTOP hook in
  relcheck.io.outdir) and killed with SIGKILL at every stage of the protocol, and at
  moments chosen by watching the staging directory fill: O then holds the complete old
  result, the complete new one, or nothing; every run id in it agrees; the next run (no
  --force) repairs and succeeds.
- Concurrency: a second run into a locked O refuses (exit 2); a killed holder leaves no
  stuck lock.
- Symbolic links planted inside O, at O, at the lock and sibling names: nothing outside O
  is created, changed or removed.
- Environment errors (dangling link, regular file, read-only, /sys, no space): exit 2,
  one line, old result intact, no staging directory left.
- --force, synthesize --out FILE, check --smt2 DIR, simulate --out DIR.

Every subprocess has a timeout and is killed and reaped by the test that started it; the
tests wait for events (a stopped child, a file appearing), never for a fixed delay.
"""
from __future__ import annotations

import contextlib
import errno
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from relcheck.io import outdir
from relcheck.io.outdir import OutputDir, atomic_write, make_dir, recover, remove_tree

HERE = Path(__file__).parent
OLD = HERE / "designs" / "cases" / "certify-small.toml"          # certified (exit 0)
NEW = HERE / "designs" / "pipeline" / "initial-box-uncovered.toml"  # violated (exit 1), with a controller
BASE = HERE / "designs" / "cases" / "base-1d.toml"               # check holds in a second
TIMEOUT = 180
SIBLING = re.compile(r"\.(?P<name>.+)\.relcheck-(?P<kind>new|old)-(?P<rid>[0-9a-f]{32})(?:-[a-z0-9_]+)?")


# ------------------------------------------------------------------ helpers
def _env(**extra):
    env = {k: v for k, v in os.environ.items() if not k.startswith("RELCHECK_")}
    env.update(extra)
    return env


def run(*args, cwd=None, **extra):
    p = subprocess.run([sys.executable, "-m", "relcheck.cli", *map(str, args)], capture_output=True, text=True,
                       cwd=cwd, env=_env(**extra), timeout=TIMEOUT)
    return p.returncode, p.stdout, p.stderr


def certify(design, out, *more, **extra):
    return run("certify", design, "--out", out, "--jobs", "1", "--quiet", *more, **extra)


def one_line_error(rc, out, err, *fragments):
    assert rc == 2, (rc, out, err)
    assert "Traceback" not in err and "Traceback" not in out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("relcheck: error:"), err
    for f in fragments:
        assert f in lines[0], (f, lines[0])
    return lines[0]


class Paused:
    """A relcheck run started with the pause hook; ``wait()`` returns when it has stopped
    itself at ``stage`` (SIGSTOP), ``kill()`` sends SIGKILL and reaps it."""

    def __init__(self, tmp, args, stage):
        self.flag = tmp / f"paused-{stage}-{random.getrandbits(32):08x}"
        self.log = open(tmp / f"{self.flag.name}.log", "w+")
        self.proc = subprocess.Popen([sys.executable, "-m", "relcheck.cli", *map(str, args)],
                                     stdout=self.log, stderr=subprocess.STDOUT,
                                     env=_env(RELCHECK_TEST_PAUSE_AT=stage, RELCHECK_TEST_PAUSE_FILE=str(self.flag)))
        self.stage = stage

    def wait(self):
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline:
            pid, status = os.waitpid(self.proc.pid, os.WUNTRACED | os.WNOHANG)
            if pid and os.WIFSTOPPED(status):
                assert self.flag.read_text().split() == [str(self.proc.pid), self.stage]
                return self
            if pid:                       # it ended without reaching the stage
                self.proc.returncode = os.waitstatus_to_exitcode(status)
                self.log.seek(0)
                pytest.fail(f"the run ended (exit {self.proc.returncode}) before {self.stage}: {self.log.read()}")
            time.sleep(0.005)             # polling for the stop (an event), not a delay
        self.kill()
        pytest.fail(f"the run did not reach {self.stage} within {TIMEOUT} s")

    def kill(self):
        if self.proc.returncode is None:
            try:
                os.kill(self.proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.proc.wait(timeout=TIMEOUT)
        self.log.close()


def tree(d: Path) -> dict:
    """relative path → bytes of every file under ``d``; fails on any symbolic link."""
    out = {}
    for root, dirs, files in os.walk(d):
        for n in dirs + files:
            p = Path(root) / n
            assert not p.is_symlink(), f"{p} is a symbolic link"
        for n in files:
            p = Path(root) / n
            out[str(p.relative_to(d))] = p.read_bytes()
    return out


def siblings(o: Path) -> list:
    return sorted(p.name for p in o.parent.iterdir() if SIBLING.fullmatch(p.name) and
                  SIBLING.fullmatch(p.name)["name"] == o.name)


def lock_of(o: Path) -> Path:
    return o.parent / f".{o.name}.relcheck.lock"


def complete_result(o: Path, title: str, verdict: str) -> str:
    """Check that ``o`` holds one complete certify result; return its run id."""
    assert o.is_dir() and not o.is_symlink()
    t = tree(o)
    marker = json.loads(t[".relcheck"])
    rid = marker["run_id"]
    assert marker["status"] == "complete" and marker["command"] == "certify"
    assert marker["files"] == len(t) - 1, "files missing or added after the marker"
    rep = json.loads(t["report.json"])
    assert rep["run_id"] == rid and rep["design"]["title"] == title and rep["verdict"] == verdict
    assert f"`{rid}`" in t["report.md"].decode("utf-8")
    for f in ("controller.json", "sc.json"):
        assert json.loads(t[f])["run_id"] == rid, f
    listed = {rel for ob in rep["obligations"] for rel in ob["smt2"]}
    assert listed == {k for k in t if k.startswith("smt2/")}
    return rid


def _title(design: Path) -> str:
    from relcheck.io.loader import load_design
    return load_design(str(design)).title


@pytest.fixture(scope="module")
def old_result(tmp_path_factory):
    """The complete certify result of certify-small (certified), made once."""
    o = tmp_path_factory.mktemp("old") / "O"
    rc, out, err = certify(OLD, o)
    assert rc == 0, err
    return o, complete_result(o, _title(OLD), "certified")


def test_the_run_id_fits_the_schema_and_sc_json_stays_loadable(old_result):
    """report.json with its run_id is valid against relcheck/schemas/report.schema.json,
    and certify's sc.json (with its run_id) loads back as an explicit Ŝ_C."""
    jsonschema = pytest.importorskip("jsonschema")
    from importlib.resources import files
    from relcheck.io.loader import load_design
    from relcheck.obligations.context import CheckContext
    from relcheck.synthesis.fixpoints import ControllerAutomaton
    o, rid = old_result
    schema = json.loads(files("relcheck").joinpath("schemas/report.schema.json").read_text(encoding="utf-8"))
    report = json.loads((o / "report.json").read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator(schema).validate(report)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.Draft202012Validator(schema).validate(dict(report, run_id="not a run id"))
    sc = json.loads((o / "sc.json").read_text(encoding="utf-8"))
    grid = CheckContext(load_design(str(OLD))).relation("c").grid
    assert sc["run_id"] == rid and ControllerAutomaton.from_json(sc, grid).n_states > 0


@pytest.fixture
def o(old_result, tmp_path):
    """A fresh copy of the old result at tmp_path/work/O."""
    d = tmp_path / "work" / "O"
    d.parent.mkdir()
    shutil.copytree(old_result[0], d, symlinks=True)
    return d


def observe(o: Path, old: dict) -> str:
    """The invariant: "old" (byte for byte), "new" (complete, one run id) or "none"."""
    if not os.path.lexists(o):
        return "none"
    if tree(o) == old:
        return "old"
    complete_result(o, _title(NEW), "violated")
    return "new"


# ------------------------------------------------------------------ fault injection
# stage → what a reader sees in O, and the leftover siblings of the killed run
STAGES = [("locked", "old", []), ("staging", "old", ["new"]), ("smt2-written", "old", ["new"]),
          ("controller-written", "old", ["new"]), ("report-json-written", "old", ["new"]), ("staged", "old", ["new"]),
          ("renamed-aside", "none", ["new", "old"]), ("swapped", "new", ["old"])]


@pytest.mark.parametrize("stage,seen,left", STAGES, ids=[s for s, _, _ in STAGES])
def test_kill_9_at_each_stage_leaves_old_new_or_nothing(o, tmp_path, stage, seen, left):
    old = tree(o)
    run_ = Paused(tmp_path, ["certify", NEW, "--out", o, "--jobs", "1", "--quiet"], stage)
    try:
        run_.wait()
        assert observe(o, old) == seen                # what a reader sees at that instant
    finally:
        run_.kill()
    assert observe(o, old) == seen                    # and after the kill
    found = [SIBLING.fullmatch(n) for n in siblings(o)]
    assert sorted(m["kind"] for m in found) == left
    assert len({m["rid"] for m in found}) <= 1        # all of one run
    killed = {m["rid"] for m in found}
    if stage == "renamed-aside":                      # the next run rolls the killed run forward first
        assert recover(o).startswith("rolled forward") and observe(o, old) == "new"
        assert complete_result(o, _title(NEW), "violated") in killed and not siblings(o)
    rc, out, err = certify(NEW, o)                    # no --force: the leftovers are relcheck's own
    assert rc == 1, err
    rid = complete_result(o, _title(NEW), "violated")
    assert rid not in killed
    assert not siblings(o) and not os.path.lexists(lock_of(o))


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_kill_9_while_the_staging_directory_fills(o, tmp_path, seed):
    """Kill when the staging directory holds a chosen number of entries (seeded): the
    invariant holds whatever the moment."""
    old = tree(o)
    target = random.Random(seed).randint(1, 45)
    p = subprocess.Popen([sys.executable, "-m", "relcheck.cli", "certify", str(NEW), "--out", str(o), "--jobs", "1",
                          "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=_env())
    try:
        deadline = time.monotonic() + TIMEOUT
        while p.poll() is None and time.monotonic() < deadline:
            staged = [o.parent / n for n in siblings(o) if "-new-" in n]
            if staged and sum(len(f) for _, _, f in os.walk(staged[0])) >= target:
                break
            time.sleep(0.002)            # polling for the files (an event), not a delay
    finally:
        p.kill()
        p.wait(timeout=TIMEOUT)
    assert observe(o, old) in ("old", "new", "none")
    rc, out, err = certify(NEW, o)
    assert rc == 1, err
    complete_result(o, _title(NEW), "violated")
    assert not siblings(o)


# ------------------------------------------------------------------ concurrency
def test_a_second_run_into_a_locked_directory_refuses_and_a_dead_holder_releases(o, tmp_path):
    old = tree(o)
    first = Paused(tmp_path, ["certify", NEW, "--out", o, "--jobs", "1", "--quiet"], "staging")
    try:
        first.wait()
        line = one_line_error(*certify(OLD, o), "in use by another relcheck run", f"pid {first.proc.pid}")
        assert str(o) in line
        one_line_error(*run("check", BASE, "--smt2", o, "--quiet"), "in use")   # the same lock for every command
        assert tree(o) == old
    finally:
        first.kill()
    rc, out, err = certify(NEW, o)       # the kernel dropped the killed run's lock
    assert rc == 1, err
    complete_result(o, _title(NEW), "violated")
    assert not siblings(o) and not os.path.lexists(lock_of(o))


def test_a_lock_file_unlinked_meanwhile_is_locked_again(tmp_path, monkeypatch):
    """A run that opened the lock file just before its holder unlinked it (the holder's
    cleanup) notices, and locks the new file: two runs never both hold DIR."""
    import fcntl
    from relcheck.model.errors import OutputError
    o = tmp_path / "O"

    def BUSY(pid):
        return f"busy {pid}"
    holder = outdir._Lock(lock_of(o), BUSY)
    with pytest.raises(OutputError, match=f"busy pid {os.getpid()}"):
        outdir._Lock(lock_of(o), BUSY)          # flock: one holder per open file, even in one process

    class Racing:                 # the holder releases between the next run's open() and its flock()
        LOCK_EX, LOCK_NB = fcntl.LOCK_EX, fcntl.LOCK_NB
        calls = 0

        @classmethod
        def flock(cls, fd, op):
            cls.calls += 1
            if cls.calls == 1:
                holder.release()
            return fcntl.flock(fd, op)
    monkeypatch.setattr(outdir, "fcntl", Racing)
    second = outdir._Lock(lock_of(o), BUSY)
    assert Racing.calls == 2                             # it locked the unlinked file, noticed, locked again
    assert os.fstat(second.fd).st_ino == os.lstat(lock_of(o)).st_ino
    monkeypatch.setattr(outdir, "fcntl", fcntl)
    with pytest.raises(OutputError, match="busy"):
        outdir._Lock(lock_of(o), BUSY)
    second.release()
    assert not os.path.lexists(lock_of(o))


# ------------------------------------------------------------------ symbolic links
def _outside(tmp_path):
    """Files and directories outside O, and their state (contents, mtimes, listings)."""
    d = tmp_path / "outside"
    (d / "dir").mkdir(parents=True)
    (d / "dir" / "keep.txt").write_text("keep")
    for n in ("file.smt2", "report.json", "marker"):
        (d / n).write_text(f"outside {n}")
    return d


def _state(d: Path) -> dict:
    return {str(p.relative_to(d)): (p.read_bytes() if p.is_file() else None, p.lstat().st_mtime_ns)
            for p in sorted(d.rglob("*"))} | {".": d.lstat().st_mtime_ns}


def _plant(o: Path, what: str, out: Path):
    first = sorted((o / "smt2").iterdir())[0]
    if what == "smt2-file":
        f = sorted(first.iterdir())[0]
        f.unlink()
        f.symlink_to(out / "file.smt2")
    elif what in ("smt2-dir", "figures-dir"):
        d = o / what.split("-")[0]
        shutil.rmtree(d)
        d.symlink_to(out / "dir", target_is_directory=True)
    elif what == "report.json":
        (o / "report.json").unlink()
        (o / "report.json").symlink_to(out / "report.json")
    elif what == "marker":
        (o / ".relcheck").unlink()
        (o / ".relcheck").symlink_to(out / "marker")


@pytest.mark.parametrize("what", ["smt2-file", "smt2-dir", "figures-dir", "report.json", "marker"])
def test_links_planted_inside_an_earlier_result_are_never_written_through(o, tmp_path, what):
    out = _outside(tmp_path)
    _plant(o, what, out)
    before = _state(out)
    if what == "marker":                  # a linked marker is not relcheck's: refused, then replaced with --force
        one_line_error(*certify(NEW, o), "marker is not a regular file", "--force")
        assert _state(out) == before and (o / ".relcheck").is_symlink()
        rc, stdout, err = certify(NEW, o, "--force")
    else:
        rc, stdout, err = certify(NEW, o)
    assert rc == 1, err
    assert _state(out) == before
    complete_result(o, _title(NEW), "violated")    # real directory, real files, no link left
    assert not siblings(o)


@pytest.mark.parametrize("dangling", [False, True], ids=["to-a-directory", "dangling"])
@pytest.mark.parametrize("command", ["certify", "simulate", "check"])
def test_the_output_directory_itself_a_link_is_refused(tmp_path, command, dangling):
    out = _outside(tmp_path)
    link = tmp_path / "O"
    link.symlink_to(out / ("missing" if dangling else "dir"))
    before = _state(out)
    args = {"certify": ["certify", OLD, "--out", link, "--jobs", "1", "--quiet"],
            "simulate": ["simulate", OLD, "--out", link], "check": ["check", BASE, "--smt2", link, "--quiet"]}[command]
    one_line_error(*run(*args, "--force"), "is a symbolic link", "does not exist" if dangling else "(to ")
    assert _state(out) == before and link.is_symlink()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["O", "outside"]   # no lock or staging made


def test_planted_links_at_the_lock_and_sibling_names(o, tmp_path):
    out = _outside(tmp_path)
    before = _state(out)
    old = tree(o)
    lock_of(o).symlink_to(out / "marker")
    one_line_error(*certify(NEW, o), "cannot prepare", "ELOOP")
    assert _state(out) == before and tree(o) == old
    lock_of(o).unlink()
    fake = o.parent / f".O.relcheck-new-{'ab' * 16}-zz"
    fake.symlink_to(out / "dir", target_is_directory=True)
    rc, stdout, err = certify(NEW, o)
    assert rc == 1, err
    assert _state(out) == before and not os.path.lexists(fake)
    complete_result(o, _title(NEW), "violated")


def test_synthesize_out_file(tmp_path):
    out = _outside(tmp_path)
    before = _state(out)
    f = tmp_path / "sc.json"
    rc, stdout, err = run("synthesize", OLD, "--out", f)
    assert rc in (0, 1), err
    first = f.read_bytes()
    json.loads(first)
    f.write_text("mine")
    one_line_error(*run("synthesize", OLD, "--out", f), "exists", "--force")
    assert f.read_text() == "mine"
    design = tmp_path / "design.toml"
    shutil.copy(OLD, design)
    one_line_error(*run("synthesize", design, "--out", design), "exists")       # not even the design file
    assert design.read_bytes() == OLD.read_bytes()
    rc, stdout, err = run("synthesize", OLD, "--out", f, "--force")
    assert rc in (0, 1) and f.read_bytes() == first
    one_line_error(*run("synthesize", OLD, "--out", tmp_path), "is a directory")
    for name, target in (("link", out / "marker"), ("dangling", out / "missing")):
        link = tmp_path / name
        link.symlink_to(target)
        one_line_error(*run("synthesize", OLD, "--out", link, "--force"), "is a symbolic link")
    assert _state(out) == before and not (out / "missing").exists()
    leftovers = [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert not leftovers


def test_check_smt2_dir(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    one_line_error(*run("check", BASE, "--smt2", f, "--quiet"), "not a directory")   # was exit 4
    assert f.read_text() == "x"
    d = tmp_path / "smt2"
    rc, stdout, err = run("check", BASE, "--smt2", d, "--quiet")
    assert rc == 0, err
    marker = json.loads((d / ".relcheck").read_text())
    assert marker["command"] == "check" and marker["files"] == len([p for p in d.rglob("*.smt2")]) > 0
    stale = d / "stale.obligation"
    stale.mkdir()
    (stale / "0000.smt2").write_text("(assert false)")
    rc, stdout, err = run("check", BASE, "--smt2", d, "--quiet", "--only", "c.acasr.step")
    assert rc == 0, err
    assert not stale.exists() and sorted(p.name for p in d.iterdir()) == [".relcheck", "c.acasr.step"]


def test_simulate_says_where_it_writes_and_replaces_as_a_whole(tmp_path):
    rc, stdout, err = run("simulate", OLD, "--steps", "5", cwd=tmp_path)
    assert rc == 0, err
    assert "writing to ./simulation/" in err
    sim = tmp_path / "simulation"
    marker = json.loads((sim / ".relcheck").read_text())
    assert marker["command"] == "simulate" and marker["files"] == len(tree(sim)) - 1
    assert (sim / "trace.csv").is_file()
    (sim / "stale.png").write_bytes(b"old")
    rc, stdout, err = run("simulate", OLD, "--steps", "5", "--out", sim)
    assert rc == 0, err
    assert "writing to" not in err and not (sim / "stale.png").exists()
    assert not siblings(sim)


# ------------------------------------------------------------------ environment errors
def test_env_regular_file_and_sys(tmp_path):
    f = tmp_path / "F"
    f.write_text("x")
    one_line_error(*certify(OLD, f), "exists and is not a directory")
    assert f.read_text() == "x"
    line = one_line_error(*certify(OLD, "/sys/relcheck-test/O"), "/sys/relcheck-test/O", "cannot prepare")
    assert re.search(r"\((EPERM|EACCES|EROFS|ENOENT)\)", line)
    assert not os.path.lexists("/sys/relcheck-test")


def _fail_nth_write(monkeypatch, n, err):
    calls = [0]
    real = outdir._write_all

    def write_all(fd, data):
        calls[0] += 1
        if calls[0] == n:
            raise OSError(err, os.strerror(err))
        return real(fd, data)
    monkeypatch.setattr(outdir, "_write_all", write_all)
    return calls


@pytest.mark.parametrize("nth", [1, 10, "report.json"])    # the new result writes 23 files, 14 of them smt2
def test_env_no_space_mid_staging(o, monkeypatch, capsys, nth):
    """ENOSPC at the first file, mid-way through smt2/, and at report.json: exit 2, one
    line naming the file, the old result intact, no staging directory left."""
    from relcheck.cli.main import main
    old = tree(o)
    if nth == "report.json":
        real = outdir._write_all

        def write_all(fd, data):
            if os.path.basename(os.readlink(f"/proc/self/fd/{fd}")).startswith(".report.json"):
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            return real(fd, data)
        monkeypatch.setattr(outdir, "_write_all", write_all)
    else:
        _fail_nth_write(monkeypatch, nth, errno.ENOSPC)
    rc = main(["certify", str(NEW), "--out", str(o), "--jobs", "1", "--quiet"])
    err = capsys.readouterr().err
    one_line_error(rc, "", err, "No space left on device (ENOSPC)", f"--out {o}", "is unchanged")
    assert re.search(re.escape(str(o)) + r"/(smt2/\S+\.smt2|report\.json)\)", err), err
    assert tree(o) == old and not siblings(o) and not os.path.lexists(lock_of(o))


@pytest.mark.parametrize("where,code", [("mkdtemp", errno.EACCES), ("lock", errno.EROFS)])
def test_env_permission_and_read_only(o, monkeypatch, capsys, where, code):
    from relcheck.cli.main import main
    old = tree(o)

    def refuse(*a, **k):
        raise OSError(code, os.strerror(code), str(o.parent))
    if where == "mkdtemp":
        monkeypatch.setattr(outdir.tempfile, "mkdtemp", refuse)
    else:
        monkeypatch.setattr(outdir, "_Lock", refuse)
    rc = main(["certify", str(NEW), "--out", str(o), "--jobs", "1", "--quiet"])
    one_line_error(rc, "", capsys.readouterr().err, f"({errno.errorcode[code]})")
    assert tree(o) == old and not siblings(o) and not os.path.lexists(lock_of(o))


def test_env_read_only_directory_for_real(o):
    """chmod as a normal user; as root (which ignores modes) a read-only tmpfs when one can
    be mounted; skipped otherwise."""
    old = tree(o)
    if os.geteuid() != 0:
        o.parent.chmod(0o555)
        try:
            line = one_line_error(*certify(NEW, o), "(EACCES)")
        finally:
            o.parent.chmod(0o755)
        assert tree(o) == old and line
        return
    with _tmpfs(o.parent.parent / "ro", "size=4m") as m:
        shutil.copytree(o, m / "O", symlinks=True)
        if subprocess.run(["mount", "-o", "remount,ro", str(m)], capture_output=True).returncode != 0:
            pytest.skip("cannot remount read-only")
        one_line_error(*certify(NEW, m / "O"), "Read-only file system (EROFS)")
        assert tree(m / "O") == old


def test_env_full_disk_for_real(o):
    """A tmpfs just big enough for the old result (skipped where none can be mounted)."""
    old = tree(o)
    # tmpfs counts whole pages per file: room for the old result and 8 pages, fewer than the
    # new result's 23 files need
    size = sum(-(-len(b) // 4096) * 4096 for b in old.values()) + 8 * 4096
    with _tmpfs(o.parent.parent / "full", f"size={size}") as m:
        shutil.copytree(o, m / "O", symlinks=True)
        one_line_error(*certify(NEW, m / "O"), "No space left on device (ENOSPC)")
        assert tree(m / "O") == old and not siblings(m / "O") and not os.path.lexists(lock_of(m / "O"))


class _tmpfs:
    def __init__(self, d: Path, opts: str):
        self.d, self.opts = d, opts

    def __enter__(self):
        self.d.mkdir()
        if os.geteuid() != 0 or not shutil.which("mount"):
            pytest.skip("mounting a tmpfs needs root")
        p = subprocess.run(["mount", "-t", "tmpfs", "-o", self.opts, "tmpfs", str(self.d)], capture_output=True)
        if p.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs: {p.stderr.decode(errors='replace').strip()}")
        return self.d

    def __exit__(self, *exc):
        subprocess.run(["umount", str(self.d)], capture_output=True, timeout=60)
        return False


# ------------------------------------------------------------------ --force
def test_force_replaces_a_foreign_directory_and_stale_leftovers(tmp_path):
    o = tmp_path / "O"
    (o / "smt2" / "stale.obligation").mkdir(parents=True)
    (o / "smt2" / "stale.obligation" / "0000.smt2").write_text("(assert false)")
    (o / "notes.txt").write_text("mine")
    one_line_error(*certify(OLD, o), "not created by relcheck", "--force")
    assert (o / "notes.txt").read_text() == "mine"
    stale_new = tmp_path / f".O.relcheck-new-{'cd' * 16}-q1"
    stale_old = tmp_path / f".O.relcheck-old-{'ef' * 16}"
    for d in (stale_new, stale_old):
        d.mkdir()
        (d / "junk").write_text("junk")
    rc, stdout, err = certify(OLD, o, "--force")
    assert rc == 0, err
    complete_result(o, _title(OLD), "certified")
    assert not (o / "notes.txt").exists() and not (o / "smt2" / "stale.obligation").exists()
    assert not siblings(o)


def test_a_relcheck_directory_is_replaced_whole_without_force(o):
    (o / "smt2" / "stale.obligation").mkdir()
    (o / "smt2" / "stale.obligation" / "0000.smt2").write_text("(assert false)")
    rc, stdout, err = certify(NEW, o)
    assert rc == 1, err
    complete_result(o, _title(NEW), "violated")      # its smt2/ is exactly what report.json lists


def test_force_never_replaces_the_working_directory_or_the_design(tmp_path):
    d = tmp_path / "here"
    d.mkdir()
    shutil.copy(OLD, d / "design.toml")
    one_line_error(*run("certify", "design.toml", "--out", ".", "--force", "--jobs", "1", "--quiet", cwd=d),
                   "current directory")
    one_line_error(*certify(d / "design.toml", d, "--force"), "contains the input")
    assert sorted(p.name for p in d.iterdir()) == ["design.toml"]


# ------------------------------------------------------------------ primitives
def test_atomic_write_replaces_a_link_and_never_opens_an_existing_temp_name(tmp_path, monkeypatch):
    out = _outside(tmp_path)
    before = _state(out)
    d = tmp_path / "d"
    d.mkdir()
    (d / "report.json").symlink_to(out / "report.json")
    import tempfile
    names = iter(["planted", "fresh", "again"])
    monkeypatch.setattr(tempfile, "_get_candidate_names", lambda: names)
    (d / ".report.json.planted.tmp").symlink_to(out / "file.smt2")     # the first name mkstemp tries
    atomic_write(d / "report.json", "new")
    assert not (d / "report.json").is_symlink() and (d / "report.json").read_text() == "new"
    assert _state(out) == before and (d / ".report.json.planted.tmp").is_symlink()
    with pytest.raises(FileExistsError):
        atomic_write(d / "report.json", "again", replace=False)
    assert (d / "report.json").read_text() == "new"
    assert sorted(p.name for p in d.iterdir()) == [".report.json.planted.tmp", "report.json"]


def test_make_dir_refuses_a_link_and_remove_tree_never_follows_one(tmp_path):
    out = _outside(tmp_path)
    before = _state(out)
    link = tmp_path / "link"
    link.symlink_to(out / "dir", target_is_directory=True)
    with pytest.raises(OSError) as ei:
        make_dir(link)
    assert ei.value.errno == errno.ELOOP
    assert shutil.rmtree.avoids_symlink_attacks      # the platform property remove_tree relies on
    t = tmp_path / "t"
    (t / "sub").mkdir(parents=True)
    (t / "sub" / "to-dir").symlink_to(out / "dir", target_is_directory=True)
    (t / "to-file").symlink_to(out / "marker")
    remove_tree(t)
    remove_tree(link)                                # a link at the top: the link itself goes
    assert not os.path.lexists(t) and not os.path.lexists(link)
    assert _state(out) == before


@pytest.mark.parametrize("how", ["no-commit", "ctrl-c", "error"])
def test_a_run_that_does_not_commit_leaves_the_directory_as_it_was(o, how):
    old = tree(o)
    expect = {"no-commit": contextlib.nullcontext(), "ctrl-c": pytest.raises(KeyboardInterrupt),
              "error": pytest.raises(RuntimeError)}[how]
    with expect:
        with OutputDir(o) as od:
            atomic_write(od.staging / "report.json", "{}")
            assert siblings(o) and os.path.lexists(lock_of(o))
            if how == "ctrl-c":
                raise KeyboardInterrupt
            if how == "error":
                raise RuntimeError("a bug")
    assert tree(o) == old and not siblings(o) and not os.path.lexists(lock_of(o))
