"""What relcheck writes: output directories replaced as a whole, files written atomically,
no write through a symbolic link (docs/output.md).

The output-directory protocol, for ``DIR = PARENT/NAME`` given as ``certify --out``,
``simulate --out`` or ``check --smt2`` (:class:`OutputDir`):

1. **Lock.**  ``PARENT/.NAME.relcheck.lock`` is opened (created if needed, never through a
   symbolic link) and locked with ``flock(LOCK_EX | LOCK_NB)`` for the whole run.  A second
   run into DIR fails at once (:class:`~relcheck.model.errors.OutputError`, exit 2).  The
   kernel drops the lock when its holder dies, so a killed run never leaves it stuck.  The
   holder unlinks the file when it is done; a run that locked a file that has meanwhile been
   unlinked or replaced notices the inode change and locks again.
2. **Recover.**  Under the lock, leftovers of a killed run are recognised by their names:
   ``PARENT/.NAME.relcheck-new-R-*`` (the staging directory of run R) and
   ``PARENT/.NAME.relcheck-old-R`` (DIR as it was before run R's swap).  If DIR is missing
   and both exist for one R, run R was killed between its two renames: its complete staging
   directory becomes DIR (roll forward).  If DIR is missing and only an ``old`` copy with a
   marker exists, it becomes DIR again (roll back).  Every other leftover is deleted.
3. **Check DIR.**  Missing, or a real directory (never a symbolic link) that is empty or
   holds relcheck's marker ``.relcheck`` as a regular file.  Anything else is refused unless
   ``--force``, which replaces it; a symbolic link or a non-directory is always refused.
4. **Stage.**  ``tempfile.mkdtemp(prefix=".NAME.relcheck-new-R-", dir=PARENT)`` (mode 0700,
   so nothing in it was planted by another user); R is a fresh ``uuid4().hex``, the run id,
   recorded in every file that can carry one.  The marker ``.relcheck`` (JSON: run id, pid,
   command, status, number of files) is written last: a staging directory with a marker of
   its own run id is complete.
5. **Swap.**  ``rename(DIR, PARENT/.NAME.relcheck-old-R)``, ``rename(staging, DIR)``, then
   the old copy is deleted (:func:`remove_tree`, which never follows a link out of it).
   Both renames stay in PARENT, so each is atomic.

After ``kill -9`` at any moment DIR therefore holds the complete old result, the complete
new one, or nothing (only between the two renames); never files of two runs.

Every file is written by :func:`atomic_write`: a temporary file made with ``O_EXCL`` in the
target's directory (:func:`tempfile.mkstemp`), renamed over the target; a rename replaces a
symbolic link at the target instead of writing through it.  Directories are made by
:func:`make_dir`, which refuses an existing link.

Test hook (:func:`pause_point`): with ``RELCHECK_TEST_PAUSE_AT=<stage>`` and
``RELCHECK_TEST_PAUSE_FILE=<path>`` in the environment the process writes ``"<pid>
<stage>"`` to that path when it reaches the stage and stops itself with SIGSTOP, so that a
test can look at the directory at that instant and kill the process there
(tests/test_outdir.py).  Stages, in order: ``locked``, ``staging``, the writers' own
(``smt2-written``, ``controller-written``, ``report-json-written``, ``trace-written``),
``staged``, ``renamed-aside``, ``swapped``.
"""
from __future__ import annotations

import errno
import fcntl
import json
import os
import re
import shutil
import signal
import stat
import tempfile
import uuid
from pathlib import Path

from ..model.errors import OutputError, RelcheckError, UsageError

MARKER = ".relcheck"
_MARKER_CAP = 1 << 16


# ------------------------------------------------------------------ test hook
def pause_point(stage: str) -> None:
    """Stop here when the environment asks for it (module docstring); a no-op otherwise."""
    if os.environ.get("RELCHECK_TEST_PAUSE_AT") != stage:
        return
    path = os.environ.get("RELCHECK_TEST_PAUSE_FILE")
    if path:
        tmp = f"{path}.{os.getpid()}.tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(f"{os.getpid()} {stage}\n")
        os.replace(tmp, path)
    os.kill(os.getpid(), signal.SIGSTOP)


# ------------------------------------------------------------------ primitives
def _umask() -> int:
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)      # no /proc: read it by setting it (and restore at once)
    os.umask(mask)
    return mask


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        view = view[n:]


def atomic_write(path, data, *, replace: bool = True) -> Path:
    """Write ``data`` (str: UTF-8, or bytes) to ``path`` as a whole.

    The bytes go to a fresh temporary file in the same directory (``mkstemp``: ``O_EXCL``,
    never an existing file or link), which is then renamed onto ``path``: ``os.replace``
    replaces whatever is at ``path`` (a symbolic link included: the link, not its target).
    With ``replace=False`` an existing ``path`` is never replaced (``os.link`` fails with
    EEXIST).  On any failure the temporary file is removed and the OSError names ``path``."""
    path = Path(path)
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        try:
            os.fchmod(fd, 0o666 & ~_umask())
            _write_all(fd, raw)
        finally:
            os.close(fd)
        if replace:
            os.replace(tmp, path)
        else:
            _link_new(tmp, path)
    except BaseException as e:     # disk full, Ctrl-C: no temporary file stays behind
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(e, OSError) and not isinstance(e, RelcheckError) and e.filename is None:
            raise OSError(e.errno, e.strerror, str(path)) from e
        raise
    return path


def _link_new(tmp, path) -> None:
    """Give ``tmp`` the name ``path`` unless ``path`` exists (FileExistsError)."""
    try:
        os.link(tmp, path)
    except OSError as e:
        if e.errno not in (errno.EPERM, errno.EOPNOTSUPP, errno.ENOTSUP, errno.EMLINK):
            raise
        if os.path.lexists(path):     # a file system without hard links: check, then rename
            raise FileExistsError(errno.EEXIST, "File exists", str(path)) from None
        os.replace(tmp, path)
        return
    os.unlink(tmp)


def make_dir(path, parents: bool = False) -> Path:
    """``mkdir`` that accepts an existing real directory and refuses anything else at
    ``path`` (a symbolic link to a directory included, which ``Path.mkdir(exist_ok=True)``
    would accept and later writes would follow)."""
    path = Path(path)
    if parents and not os.path.lexists(path.parent) and path.parent != path:
        make_dir(path.parent, parents=True)
    try:
        os.mkdir(path)
    except FileExistsError:
        st = os.lstat(path)
        if stat.S_ISLNK(st.st_mode):
            raise OSError(errno.ELOOP, "is a symbolic link, not a directory", str(path)) from None
        if not stat.S_ISDIR(st.st_mode):
            raise OSError(errno.ENOTDIR, "exists and is not a directory", str(path)) from None
    return path


def remove_tree(path) -> None:
    """Delete ``path``: a real directory with everything in it, or a link or file itself.
    Never follows a symbolic link (``shutil.rmtree`` walks by file descriptors where
    ``shutil.rmtree.avoids_symlink_attacks``: a link inside is unlinked, not entered)."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    if stat.S_ISDIR(st.st_mode):
        shutil.rmtree(path)
    else:
        os.unlink(path)


def _kind(st) -> str:
    if st is None:
        return "missing"
    if stat.S_ISLNK(st.st_mode):
        return "link"
    if stat.S_ISDIR(st.st_mode):
        return "dir"
    return "file" if stat.S_ISREG(st.st_mode) else "other"


def _lstat(path):
    try:
        return os.lstat(path)
    except FileNotFoundError:
        return None


def describe_os_error(e: OSError) -> str:
    """An OS error for a message: its text and its errno name (``No space left on device (ENOSPC)``)."""
    name = errno.errorcode.get(e.errno, "") if e.errno else ""
    return f"{e.strerror or e}" + (f" ({name})" if name else "")


def read_marker(directory):
    """The marker of ``directory``: a dict (``{}`` for a marker of an older relcheck), or
    None when there is none or it is not a regular file (never read through a link)."""
    try:
        fd = os.open(os.path.join(directory, MARKER), os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError:
        return None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        raw = os.read(fd, _MARKER_CAP)
    except OSError:
        return None
    finally:
        os.close(fd)
    try:
        doc = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        return {}
    return doc if isinstance(doc, dict) else {}


def _count_files(root) -> int:
    n = 0
    for _, dirs, files in os.walk(root):
        n += len(files)
    return n


# ------------------------------------------------------------------ the lock
class _Lock:
    """flock(LOCK_EX | LOCK_NB) on ``path`` (created, never through a link); ``busy(pid)``
    is the message when another process holds it."""

    def __init__(self, path: Path, busy):
        self.path, self.fd = path, None
        flags = os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC
        while self.fd is None:
            fd = os.open(path, flags, 0o600)
            try:
                st = os.fstat(fd)
                if not stat.S_ISREG(st.st_mode):
                    raise OSError(errno.EINVAL, "the lock file is not a regular file", str(path))
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except BlockingIOError:
                    holder = os.read(fd, 32).decode("ascii", "replace").strip()
                    raise OutputError(busy(f"pid {holder}" if holder.isdigit() else "pid unknown")) from None
                now = _lstat(path)
                if now is None or (now.st_dev, now.st_ino) != (st.st_dev, st.st_ino):
                    os.close(fd)          # the previous holder unlinked it meanwhile: lock the new one
                    continue
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()}\n".encode("ascii"))
                self.fd = fd
            except BaseException:
                if self.fd is None:
                    os.close(fd)
                raise

    def release(self):
        """Release the lock: unlink the lock file while it is still ours, then close it."""
        if self.fd is None:
            return
        try:
            now = _lstat(self.path)
            st = os.fstat(self.fd)
            if now is not None and (now.st_dev, now.st_ino) == (st.st_dev, st.st_ino):
                os.unlink(self.path)      # unlinked while still locked (see the module docstring)
        except OSError:
            pass
        os.close(self.fd)
        self.fd = None


# ------------------------------------------------------------------ the directory
def _sibling_pattern(name: str):
    return re.compile(r"\." + re.escape(name) + r"\.relcheck-(new|old)-([0-9a-f]{32})(?:-[a-z0-9_]+)?")


def _target(path, option: str) -> Path:
    if path is None or str(path) == "":
        raise UsageError(f"{option}: needs a directory name")
    p = Path(os.path.abspath(os.fspath(path)))
    if p.name in ("", ".", ".."):
        raise UsageError(f"{option} {path}: cannot replace the root directory")
    return p


class OutputDir:
    """``with OutputDir(path) as od:`` write everything into ``od.staging``, then
    ``od.commit()``; leaving the block without a commit discards the staging directory and
    leaves DIR as it was.  See the module docstring for the protocol; ``protect`` are paths
    (e.g. the design file) that must not lie inside a directory that ``--force`` would delete."""

    def __init__(self, path, *, force: bool = False, option: str = "--out", command: str = "relcheck",
                 protect=()):
        self.given = str(path)
        self.path = _target(path, option)
        self.parent, self.name = self.path.parent, self.path.name
        self.force, self.option, self.command = force, option, command
        self.protect = [Path(os.path.abspath(p)) for p in protect if p]
        self.run_id = uuid.uuid4().hex
        self.staging: Path | None = None
        self.committed = False
        self.recovered: str | None = None     # "rolled forward R" / "rolled back R" when a killed run was repaired
        self._lock = None
        self._staging_id = None

    def _where(self) -> str:
        return f"{self.option} {self.given}"

    # -------------------------------------------------------------- enter
    def __enter__(self):
        try:
            self._check_link_or_file()
            os.makedirs(self.parent, exist_ok=True)
            lock = self.parent / f".{self.name}.relcheck.lock"
            self._lock = _Lock(lock, lambda pid: f"{self._where()}: in use by another relcheck run ({pid}; lock {lock}); "
                                                 "wait for it to end or choose another directory")
            self._recover()
            self._check_replaceable()
            pause_point("locked")
            self.staging = Path(tempfile.mkdtemp(prefix=f".{self.name}.relcheck-new-{self.run_id}-", dir=self.parent))
            st = os.lstat(self.staging)
            self._staging_id = (st.st_dev, st.st_ino)
            pause_point("staging")
        except BaseException as e:
            self._discard()
            if isinstance(e, OSError) and not isinstance(e, RelcheckError):
                raise OutputError(f"{self._where()}: cannot prepare the directory: {self._what(e)}") from None
            raise
        return self

    def _what(self, e: OSError) -> str:
        where = f" ({self._shown(e.filename)})" if e.filename else ""
        return describe_os_error(e) + where

    def _shown(self, filename) -> str:
        """A path inside the staging directory shown as the DIR path it is written for."""
        f = os.fspath(filename)
        if self.staging is not None:
            s = os.fspath(self.staging)
            if f == s or f.startswith(s + os.sep):
                return os.path.join(self.given, os.path.relpath(f, s)) if f != s else self.given
        return f

    def _check_link_or_file(self):
        st = _lstat(self.path)
        k = _kind(st)
        if k == "link":
            target = os.readlink(self.path)
            dangling = "" if os.path.exists(self.path) else ", which does not exist"
            raise UsageError(f"{self._where()}: is a symbolic link (to {target}{dangling}); relcheck does not write "
                             "through links: give the real directory, or remove the link")
        if k in ("file", "other"):
            raise UsageError(f"{self._where()}: exists and is not a directory")

    def _check_replaceable(self):
        self._check_link_or_file()
        if _kind(_lstat(self.path)) != "dir":
            return
        here = Path(os.path.abspath(os.getcwd()))
        if self.path == here or self.path in here.parents or self.path == Path.home():
            raise UsageError(f"{self._where()}: is the current directory, one of its parents or the home directory; "
                             "relcheck replaces the whole directory: choose a directory of its own")
        for p in self.protect:
            if self.path in p.parents:
                raise UsageError(f"{self._where()}: contains the input {p}; relcheck replaces the whole directory: "
                                 "choose another one")
        marker = read_marker(self.path)
        if marker is None and any(os.scandir(self.path)) and not self.force:
            why = ("its .relcheck marker is not a regular file" if os.path.lexists(self.path / MARKER)
                   else "the directory is not empty and was not created by relcheck")
            raise UsageError(f"{self._where()}: {why}; use --force to replace it (everything in it is deleted)")

    # -------------------------------------------------------------- recovery
    def _siblings(self):
        pat = _sibling_pattern(self.name)
        new, old = {}, {}
        for entry in os.scandir(self.parent):
            m = pat.fullmatch(entry.name)
            if m:
                (new if m.group(1) == "new" else old).setdefault(m.group(2), []).append(self.parent / entry.name)
        return new, old

    def _complete(self, d: Path, run_id: str) -> bool:
        if _kind(_lstat(d)) != "dir":
            return False
        m = read_marker(d)
        return bool(m) and m.get("run_id") == run_id

    def _recover(self):
        """Step 2 of the protocol (under the lock)."""
        new, old = self._siblings()
        if not os.path.lexists(self.path):
            for rid, olds in old.items():
                done = next((d for d in new.get(rid, []) if self._complete(d, rid)), None)
                if done is not None:            # killed between its two renames: its result is complete
                    os.rename(done, self.path)
                    self.recovered = f"rolled forward run {rid}"
                    break
            else:
                backs = [d for ds in old.values() for d in ds if _kind(_lstat(d)) == "dir" and read_marker(d) is not None]
                if backs:
                    back = max(backs, key=lambda d: os.lstat(d).st_mtime_ns)
                    os.rename(back, self.path)
                    self.recovered = f"rolled back to {back.name}"
        new, old = self._siblings()
        for ds in list(new.values()) + list(old.values()):
            for d in ds:
                remove_tree(d)

    # -------------------------------------------------------------- commit
    def commit(self, status: str = "complete") -> Path:
        """Publish the staging directory as DIR (steps 4–5 of the protocol)."""
        if self.staging is None or self.committed:
            raise RuntimeError("commit() needs an open, uncommitted OutputDir")
        try:
            return self._commit(status)
        except OSError as e:
            if isinstance(e, RelcheckError):
                raise
            raise OutputError(f"{self._where()}: cannot write the result: {self._what(e)}; "
                              f"the previous content of {self.given} is unchanged") from None

    def _commit(self, status: str) -> Path:
        st = _lstat(self.staging)
        if st is None or _kind(st) != "dir" or (st.st_dev, st.st_ino) != self._staging_id:
            raise OutputError(f"{self._where()}: the staging directory {self.staging} was replaced during the run")
        doc = {"written_by": "relcheck", "run_id": self.run_id, "pid": os.getpid(), "command": self.command,
               "status": status, "files": _count_files(self.staging)}
        atomic_write(self.staging / MARKER, json.dumps(doc, indent=1) + "\n", replace=False)
        os.chmod(self.staging, 0o777 & ~_umask())
        pause_point("staged")
        self._check_link_or_file()
        aside = None
        if os.path.lexists(self.path):
            aside = self.parent / f".{self.name}.relcheck-old-{self.run_id}"
            os.rename(self.path, aside)
            pause_point("renamed-aside")
        try:
            os.rename(self.staging, self.path)
        except OSError:
            if aside is not None:
                try:
                    os.rename(aside, self.path)     # put the old result back
                except OSError:
                    pass
            raise
        self.committed, self.staging = True, None
        pause_point("swapped")
        if aside is not None:
            try:
                remove_tree(aside)
            except OSError:
                pass                                # the next run removes it (step 2)
        return self.path

    # -------------------------------------------------------------- exit
    def _discard(self):
        try:
            if self.staging is not None and not self.committed:
                try:
                    remove_tree(self.staging)
                except OSError:
                    pass                            # the next run removes it (step 2)
                self.staging = None
        finally:
            if self._lock is not None:
                self._lock.release()
                self._lock = None

    def __exit__(self, et, ev, tb):
        error = None
        if isinstance(ev, OSError) and not isinstance(ev, RelcheckError) and self.staging is not None:
            s = os.fspath(self.staging)
            names = [os.fspath(f) for f in (ev.filename, ev.filename2) if f is not None]
            if any(f == s or f.startswith(s + os.sep) for f in names):     # a write into the staging directory failed
                error = OutputError(f"{self._where()}: cannot write the result: {self._what(ev)}; "
                                    f"the previous content of {self.given} is unchanged")
        self._discard()
        if error is not None:
            raise error from None
        return False


def recover(path, option: str = "--out") -> str | None:
    """Repair what a killed run left next to ``path`` (step 2), as the next run would."""
    od = OutputDir(path, option=option)
    od._check_link_or_file()
    od._lock = _Lock(od.parent / f".{od.name}.relcheck.lock", lambda pid: f"{od._where()}: in use by another relcheck run ({pid})")
    try:
        od._recover()
    finally:
        od._lock.release()
    return od.recovered


# ------------------------------------------------------------------ single files
def check_output_file(path, *, force: bool, option: str = "--out") -> Path:
    """Refuse, before any work, an output FILE that is a link, a directory or another
    non-regular file, or that exists without ``--force``."""
    if path is None or str(path) == "":
        raise UsageError(f"{option}: needs a file name")
    p = Path(os.path.abspath(os.fspath(path)))
    k = _kind(_lstat(p))
    if k == "link":
        raise UsageError(f"{option} {path}: is a symbolic link (to {os.readlink(p)}); relcheck does not write "
                         "through links: give the real file name, or remove the link")
    if k == "dir":
        raise UsageError(f"{option} {path}: is a directory; give a file name")
    if k == "other":
        raise UsageError(f"{option} {path}: exists and is not a regular file")
    if k == "file" and not force:
        raise UsageError(f"{option} {path}: exists; use --force to replace it")
    return p


def publish_file(path, data, *, force: bool, option: str = "--out") -> Path:
    """Write one output file as a whole (:func:`atomic_write` in its own directory);
    without ``force`` an existing file is never replaced, even one created meanwhile."""
    p = check_output_file(path, force=force, option=option)
    try:
        os.makedirs(p.parent, exist_ok=True)
        return atomic_write(p, data, replace=force)
    except FileExistsError:
        raise UsageError(f"{option} {path}: exists; use --force to replace it") from None
    except OSError as e:
        if isinstance(e, RelcheckError):
            raise
        raise OutputError(f"{option} {path}: cannot write: {describe_os_error(e)}"
                          + (f" ({e.filename})" if e.filename and os.fspath(e.filename) != str(p) else "")) from None
