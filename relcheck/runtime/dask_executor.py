"""The Dask distributed executor (``--executor dask [--scheduler tcp://HOST:PORT]``).

:meth:`DaskExecutor.map` sends pure tasks (a module-level function, items that carry
their own inputs: an SMT-LIB2 script, a design's TOML text) to the workers of a Dask
cluster and gathers the results in item order:

- without a scheduler address it starts, with the first task, a ``distributed.LocalCluster``
  of worker *processes* (one thread each: z3 releases the GIL only partly), sized to the
  usable cores, and closes it in :meth:`close` (a ``with`` block closes it on an error or
  Ctrl-C too);
- a worker lost mid-run: the scheduler reschedules its tasks on the other workers (Dask's
  default; the tasks are pure, so running one twice gives the same answer).  A task whose
  workers keep dying (``distributed.scheduler.allowed-failures``) comes back as a
  :class:`relcheck.runtime.executor.TaskFailed` marker;
- a task that raises is retried ``retries`` times (a transient failure of a machine) and
  then comes back as a ``TaskFailed`` marker with the exception's text: the caller makes
  its obligation unknown with that reason, never holds;
- tasks submitted while the LocalCluster starts in the background are queued with the
  starting thread, which sends them once the cluster is up (the caller goes on);
- a task can send sub-tasks to its own cluster (:func:`from_task`).

dask and distributed are an optional extra (``relcheck[dask]``), imported here only.
"""
from __future__ import annotations

import contextlib
import logging
import signal
import threading
import uuid
from typing import Callable, Iterable

from ..model.errors import UsageError
from .executor import Done, TaskFailed, _Base, default_jobs, failure, interrupts_redelivered, make_executor, usable_cores

INSTALL = "install relcheck[dask] (pip install 'relcheck[dask]')"


def _distributed():
    try:
        import distributed
    except ImportError:
        raise UsageError(f"--executor dask needs dask and distributed: {INSTALL}") from None
    return distributed


def _require_distributed():
    """Whether distributed can be imported, without importing it (about a second)."""
    import importlib.util
    try:
        found = importlib.util.find_spec("distributed") is not None
    except (ImportError, ValueError):
        found = False
    if not found:
        raise UsageError(f"--executor dask needs dask and distributed: {INSTALL}")


class DaskExecutor(_Base):
    """Pure tasks on a Dask cluster; see the module docstring.  With ``scheduler`` it
    connects at once (a bad address is an error before any work); without, the
    ``LocalCluster`` of ``workers`` processes (default: the usable cores) starts with the
    first :meth:`map` (or :meth:`start`), so a run that sends no task pays nothing for it.
    ``local_jobs``: the local fork pool of :meth:`run` (inherited-state work)."""

    kind = "dask"
    remote = True

    def __init__(self, scheduler: str | None = None, workers: int | None = None, *, retries: int = 1,
                 connect_timeout_s: float = 10.0, wait_workers_s: float = 60.0, local_jobs: int | None = None):
        _require_distributed()
        n = workers or usable_cores()
        if n < 1:
            raise UsageError(f"--jobs must be ≥ 1 (got {n})")
        self.retries, self.local_tasks, self.tasks, self.jobs = retries, 0, 0, n
        self.cluster = self.client = self.scheduler = None
        self._local_cluster = scheduler is None
        self._pending, self._closed = {}, False     # token -> futures in flight
        self._starting = self._config = None        # a background start; its dask settings
        self._lock = threading.Lock()
        self._start_lock = threading.RLock()
        self._local = make_executor(local_jobs if local_jobs is not None else default_jobs())
        self._interrupts = interrupts_redelivered().__enter__()
        if scheduler is not None:
            try:
                self.client = _connect(_distributed(), scheduler, connect_timeout_s, wait_workers_s)
                self.scheduler = self.client.scheduler.address
                self.jobs = self._workers()
            except BaseException:
                self.close()
                raise

    def prepare(self) -> None:
        """For a LocalCluster not started yet, from the main thread: start the forkserver
        that its workers are forked from (:func:`_warm_forkserver`; it imports
        :data:`PRELOAD` in its own process from now on) and import distributed here, in
        this thread, while no other thread runs.  A later ``start(wait=False)`` then
        only starts the scheduler and the workers on its helper thread.  That thread
        shares this process's interpreter lock with the caller's work: importing
        distributed on it (0.5–0.7 s of Python) while certify built the controller took
        1.6 s, and every task waited for it.  A no-op otherwise (a connected executor, a
        start under way, another thread)."""
        with self._start_lock:
            if self.client is not None or self._starting is not None or self._closed or not self._local_cluster \
                    or threading.current_thread() is not threading.main_thread():
                return
            _require_distributed()
            if _forkserver_allowed():
                _warm_forkserver()          # first: it imports in its own process meanwhile
            _distributed()

    def start(self, wait: bool = True) -> None:
        """Start the LocalCluster now (idempotent; a connected executor is started).
        ``wait=False``: start it in a helper thread while this one goes on (the next task,
        :meth:`describe` or :meth:`close` waits for it), where the workers can be forked
        from a forkserver that ignores SIGINT (:func:`_background_start`); else now."""
        with self._start_lock:                  # two threads send tasks (certify's thm2 and thm4)
            self._start(wait)

    def _start(self, wait: bool) -> None:
        if self.client is not None:
            return
        if self._closed:
            raise RuntimeError("the Dask executor is closed")
        if self._starting is None and not wait:
            self._starting = _background_start(self.jobs)
        if not wait and self._starting is not None:
            return
        try:
            if self._starting is not None:
                parts = self._starting.join()    # (still set meanwhile: other threads queue their tasks)
                self._starting = None
                self.cluster, self.client, self._config = parts
            else:
                dist = _distributed()
                forkserver = _forkserver_allowed()      # (the main thread: it ignores SIGINT, as do its children)
                self._config = _Settings(FORKSERVER if forkserver else WORKER_SETTINGS)   # read as the workers start
                if forkserver:
                    _warm_forkserver()                  # (started already by prepare(), if it was called)
                with _sigint_ignored_by_children():
                    self.cluster = dist.LocalCluster(n_workers=self.jobs, threads_per_worker=1, processes=True,
                                                     dashboard_address=":0", silence_logs=logging.CRITICAL)
                self.client = dist.Client(self.cluster, set_as_default=False)
            self.scheduler = self.client.scheduler.address
            self.jobs = self._workers()
        except BaseException:
            self.close()
            raise

    def _workers(self) -> int:
        return _workers(self.client)

    @property
    def forks_this_process(self) -> bool:
        """Whether the LocalCluster's nannies fork this process for a worker (the user
        chose ``distributed.worker.multiprocessing-method: fork``): then no helper thread
        may import modules meanwhile (a forked child would inherit its import locks)."""
        import dask
        return self._local_cluster and dask.config.get("distributed.worker.multiprocessing-method", None) == "fork"

    def submit(self, fn: Callable, items: Iterable) -> "_Pending":
        """The tasks sent now; the handle's ``result()`` waits for them (``map`` in two
        steps, so that the caller prepares the next tasks while these run).  While the
        LocalCluster starts in the background (``start(wait=False)``) the caller does not
        wait for it: the tasks are sent by the starting thread as soon as the cluster is up."""
        items = list(items)
        if not items:
            return Done([])
        pending = _Pending(self)
        if self._starting is not None and self._starting.later(lambda client: _send(self, client, fn, items, pending)):
            with self._lock:
                self.tasks += len(items)
            return pending
        self.start()
        with self._lock:
            self.tasks += len(items)
        return _send(self, self.client, fn, items, pending)

    def map(self, fn: Callable, items: Iterable, on_done: Callable | None = None) -> list:
        return self.submit(fn, items).result(on_done)

    def add_tasks(self, n: int) -> None:
        """Count ``n`` tasks that one of this executor's tasks sent from its worker
        (:func:`from_task`) in :meth:`describe`'s ``tasks``."""
        with self._lock:
            self.tasks += n

    def run(self, fn: Callable, items: Iterable, state: dict):
        """Inherited-state work cannot travel: it runs in the local fork pool."""
        items = list(items)
        out = self._local.run(fn, items, state)
        self.local_tasks += len(items)
        return out

    def describe(self) -> dict:
        if self._starting is not None:
            self.start()
        started = self.client is not None or self.scheduler is not None
        return {"kind": self.kind, "scheduler": self.scheduler, "workers": self.jobs if started else 0,
                "tasks": self.tasks, "local_cluster": self._local_cluster, "local_tasks": self.local_tasks,
                "retries": self.retries}

    def close(self) -> None:
        with self._start_lock:
            self._close()

    def _close(self) -> None:
        if self._closed:
            return
        self._closed = True
        _quiet_teardown()
        if self._starting is not None:          # the start not joined yet (its tasks may have run): wait for it
            try:
                self.cluster, self.client, self._config = self._starting.join()
                self.scheduler = self.client.scheduler.address       # for describe()
            except BaseException:
                self.cluster, self.client, self._config = self._starting.parts()
            self._starting = None
        for what, f in (("cancel", lambda: self._pending and self.client.cancel(
                             [f for fs in self._pending.values() for f in fs])),
                        ("client", lambda: self.client and self.client.close(timeout=10)),
                        ("cluster", lambda: self.cluster and self.cluster.close(timeout=10))):
            try:
                f()
            except Exception:    # closing after a lost scheduler: nothing left to release
                logging.getLogger(__name__).debug("closing the Dask %s failed", what, exc_info=True)
        if self._config is not None:
            self._config.restore()
        _quiet_teardown()            # the cluster's close restored the level it found
        self._interrupts.__exit__()


class FromTask(_Base):
    """The cluster seen from inside one of its tasks (:func:`from_task`): :meth:`map` sends
    sub-tasks through ``distributed.worker_client`` and gathers them in item order, a
    :class:`TaskFailed` per failed sub-task, as :class:`DaskExecutor` does; the task
    secedes from its worker's thread while they run, so that the worker runs them too.
    The connection is made with the first sub-task (a task that sends none makes none).
    ``tasks`` counts what it sent (the task returns it, and the client adds it to its own
    count)."""

    kind = "dask"
    remote = True

    def __init__(self, stack: contextlib.ExitStack, retries: int = 1):
        self.retries, self.tasks, self._stack, self._client = retries, 0, stack, None
        self._pending, self._lock = {}, threading.Lock()

    @property
    def client(self):
        """The worker's client (connected, and this task seceded, on first use)."""
        if self._client is None:
            self._client = self._stack.enter_context(_distributed().worker_client())
        return self._client

    @property
    def jobs(self) -> int:
        return _workers(self.client)

    def start(self, wait: bool = True) -> None:
        pass

    def submit(self, fn: Callable, items: Iterable) -> "_Pending":
        items = list(items)
        if not items:
            return Done([])
        with self._lock:
            self.tasks += len(items)
        return _send(self, self.client, fn, items, _Pending(self))

    def map(self, fn: Callable, items: Iterable, on_done: Callable | None = None) -> list:
        return self.submit(fn, items).result(on_done)

    def run(self, fn: Callable, items: Iterable, state: dict):
        raise RuntimeError("work that inherits this process's state cannot be sent from inside a Dask task")


@contextlib.contextmanager
def from_task(retries: int = 1):
    """Inside a task running on a Dask worker: a :class:`FromTask` executor on the same
    cluster, for the sub-tasks of that task."""
    with contextlib.ExitStack() as stack:
        yield FromTask(stack, retries)


def _quiet_teardown() -> None:
    """distributed logs the comms that close during a teardown, with a traceback, at INFO
    (``distributed.batched``: "Batched Comm Closed"), also after an interrupt; once the
    executor closes, nothing of its cluster is relcheck's to report, so those loggers stay
    at ERROR from then on."""
    for name in ("distributed", "distributed.batched", "distributed.core", "distributed.comm"):
        lg = logging.getLogger(name)
        if lg.getEffectiveLevel() < logging.ERROR:
            lg.setLevel(logging.ERROR)


def _workers(client) -> int:
    return len(client.scheduler_info(n_workers=-1).get("workers", {})) or 1


def _send(ex, client, fn, items, pending: "_Pending") -> "_Pending":
    """Send ``fn`` over ``items`` through ``client`` (one task per item, in ``pending``)."""
    token = uuid.uuid4().hex[:10]
    name = getattr(fn, "__name__", "task")
    keys = [f"relcheck-{name}-{token}-{i}" for i in range(len(items))]
    futures = client.map(fn, items, key=keys, retries=ex.retries, pure=False)
    with ex._lock:                          # submit may be called from two threads (certify's thm2)
        ex._pending[token] = futures
    pending.token, pending.futures, pending.client = token, futures, client
    pending.sent.set()
    return pending


class _Pending:
    """Submitted tasks (:meth:`DaskExecutor.submit`): ``result()`` waits for them, in
    item order, a :class:`TaskFailed` marker per failed task; ``cancel()`` drops them."""

    def __init__(self, ex):
        self.ex, self.token, self.futures, self.client = ex, None, None, None
        self.sent = threading.Event()         # set once the tasks are with the scheduler

    def result(self, on_done: Callable | None = None) -> list:
        """The results in item order; ``on_done(k, result)`` as each task ``k`` finishes."""
        if not self.sent.is_set():
            self.ex.start()                   # the background start sends them before it ends
            if not self.sent.is_set():
                raise RuntimeError("the Dask executor closed before these tasks were sent")
        ex, futures, client = self.ex, self.futures, self.client
        dist = _distributed()
        try:
            with client.as_current():
                got = _wait_all(dist, futures, on_done)
            done = [f for f in futures if f.status == "finished" and f.key not in got]
            values = dict(zip((f.key for f in done), client.gather(done))) if done else {}
            values.update(got)
            out = [values[f.key] if f.key in values else _failed(f) for f in futures]
        except BaseException:                    # Ctrl-C, a lost scheduler: stop what is left
            client.cancel(futures)
            raise
        finally:
            ex._pending.pop(self.token, None)    # dropping the futures releases their results
        if not isinstance(ex, FromTask):
            ex.jobs = _workers(client)
        return out

    def cancel(self) -> None:
        if self.token is not None and self.ex._pending.pop(self.token, None) is not None:
            self.client.cancel(self.futures)


# The LocalCluster's processes spend no CPU on monitoring that a run of relcheck does not
# read, since on a machine whose cores the workers fill, every CPU-second taken beside the
# tasks is taken from them:
# - distributed's profiler (``distributed.worker.profile``) takes the GIL from the task's
#   thread every 10 ms to walk its stack, which made a certify job 10 % slower in a worker
#   than in this process: off;
# - the event-loop health check (``admin.tick``, every 20 ms: it only warns about a blocked
#   loop), the system monitor (``admin.system-monitor``, CPU and memory figures for the
#   dashboard, every 0.5 s) and the memory monitor (every 0.1 s: spilling, pausing, and the
#   nanny's restart of a worker beyond 95 % of its memory limit) ran at about 2 % of a core
#   per idle worker and 5 % in this process (the scheduler and the nannies live here); at
#   1 s, 2 s and 1 s they take 0.5 %.
# Workers a user starts have their own settings (docs/distributed.md, "A cluster", says how
# to set the same there).
WORKER_SETTINGS = {"distributed.worker.profile.enabled": False, "distributed.admin.tick.interval": "1s",
                   "distributed.admin.system-monitor.interval": "2s",
                   "distributed.worker.memory.monitor-interval": "1s"}
FORKSERVER = {"distributed.worker.multiprocessing-method": "forkserver", **WORKER_SETTINGS}


class _Starting:
    """A LocalCluster starting in a helper thread: :meth:`join` waits for it (in short
    slices, so that a Ctrl-C gets through) and returns ``(cluster, client, settings)``."""

    def __init__(self, jobs, config):
        self.config, self.box = config, {}
        self.lock, self.queue, self.up = threading.Lock(), [], False
        self.thread = threading.Thread(target=self._run, args=(jobs,), name="relcheck-dask-start", daemon=True)
        self.thread.start()

    def later(self, send) -> bool:
        """Have ``send(client)`` called once the cluster is up; False when it is up (or
        failed) already: the caller then sends itself."""
        with self.lock:
            if self.up:
                return False
            self.queue.append(send)
            return True

    def _run(self, jobs):
        try:
            dist = _distributed()
            self.box["cluster"] = dist.LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                                    dashboard_address=":0", silence_logs=logging.CRITICAL)
            self.box["client"] = dist.Client(self.box["cluster"], set_as_default=False)
        except BaseException as e:       # raised again by join()
            self.box["error"] = e
        with self.lock:
            self.up, queue, self.queue = True, self.queue, []
        for send in queue if "error" not in self.box else ():
            try:
                send(self.box["client"])
            except BaseException as e:   # raised again by join(); the waiting handle reports it
                self.box.setdefault("error", e)

    def join(self) -> tuple:
        while self.thread.is_alive():
            self.thread.join(0.2)
        if "error" in self.box:
            raise self.box["error"]
        return self.parts()

    def parts(self) -> tuple:
        return self.box.get("cluster"), self.box.get("client"), self.config


# what a forked worker has imported already: the shards' solver, the relation obligations'
# task and the sweep's job (imported once in the forkserver instead of once per worker);
# last, the forkserver's own fast exit when its parent ends (relcheck.runtime.forkserver_exit)
PRELOAD = ["distributed", "relcheck.smt.task", "relcheck.pipeline.relations", "relcheck.pipeline.sweep",
           "relcheck.pipeline.certify", "relcheck.runtime.forkserver_exit"]


def _forkserver_allowed() -> bool:
    """Whether the LocalCluster's workers may come from the forkserver: not off the main
    thread (see :func:`_background_start`), where there is none, or when the user chose
    another start method in dask's settings."""
    import multiprocessing
    if threading.current_thread() is not threading.main_thread() or "forkserver" not in \
            multiprocessing.get_all_start_methods():
        return False
    import dask
    return dask.config.get(next(iter(FORKSERVER)), None) in (None, "spawn", "forkserver")


def _warm_forkserver() -> None:
    """Start the forkserver (from the main thread) with SIGINT ignored, which its children
    inherit, preloading :data:`PRELOAD`; one that runs already (an earlier executor's, or
    :meth:`DaskExecutor.prepare`'s) is used as it is."""
    import multiprocessing
    import multiprocessing.forkserver as fs
    multiprocessing.get_context("forkserver").set_forkserver_preload(PRELOAD)
    with _sigint_ignored_by_children():
        fs.ensure_running()


def _background_start(jobs):
    """Start a LocalCluster in a helper thread, or None where that cannot be done safely.
    Its workers must ignore SIGINT (a Ctrl-C is the client's), and a signal disposition
    can only be set from the main thread, for the whole process: so the workers are forked
    from a forkserver started here (or by :meth:`DaskExecutor.prepare`), from the main
    thread, with SIGINT ignored, which its children inherit; the helper thread then starts
    the cluster.  The forkserver preloads distributed and the solver (:data:`PRELOAD`), so
    a worker starts in a fraction of a fresh interpreter's time.  Not when the user chose
    another start method (a forkserver that already runs, for an earlier executor, is
    used as it is)."""
    _require_distributed()
    if not _forkserver_allowed():
        return None
    config = _Settings(FORKSERVER)              # until close(): read as the nannies start their workers
    try:
        _warm_forkserver()
        return _Starting(jobs, config)
    except BaseException:
        config.restore()
        raise


class _Settings:
    """Dask settings for this executor's cluster, in force until :meth:`restore`.  Not
    ``dask.config.set``'s context: made before distributed is imported, its exit would
    also remove the defaults that the import added under the same top-level key (and break
    the next executor in this process)."""

    def __init__(self, settings: dict):
        import dask
        self.old = {k: dask.config.get(k, _MISSING) for k in settings}
        dask.config.set(settings)            # kept until restore()

    def restore(self) -> None:
        import dask
        defaults = dask.config.merge(*dask.config.defaults)
        back = {k: dask.config.get(k, _MISSING, config=defaults) if v is _MISSING else v for k, v in self.old.items()}
        dask.config.set({k: v for k, v in back.items() if v is not _MISSING})


_MISSING = object()


@contextlib.contextmanager
def _sigint_ignored_by_children():
    """Start the LocalCluster's worker processes with SIGINT ignored (an ignored signal
    stays ignored in a spawned child): Ctrl-C reaches the whole process group, and it is
    this process's to handle, by closing the cluster, not the workers' to print
    tracebacks about.  A Ctrl-C during the start-up (about a second) is lost."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _connect(dist, scheduler, connect_timeout_s, wait_workers_s):
    try:
        client = dist.Client(scheduler, timeout=f"{connect_timeout_s}s", set_as_default=False)
    except (OSError, ValueError, TypeError) as e:       # TimeoutError is an OSError
        raise UsageError(f"--scheduler {scheduler}: cannot connect to a Dask scheduler ({type(e).__name__}: {e}); "
                         "start one with `dask scheduler` and give its address, e.g. tcp://HOST:8786") from None
    try:
        client.wait_for_workers(1, timeout=wait_workers_s)
    except (OSError, TimeoutError):
        client.close()
        raise UsageError(f"--scheduler {scheduler}: no worker connected within {wait_workers_s:g} s; "
                         f"start workers with `dask worker {scheduler}`") from None
    try:
        _same_relcheck(client, scheduler)
    except BaseException:
        client.close()
        raise
    return client


def _same_relcheck(client, scheduler):
    """The scheduler (which unpickles the tasks) and every worker (which runs them) have
    this relcheck version: a shard must be decided by the same code everywhere."""
    from importlib.metadata import version          # run remotely too: the standard library's
    mine = version("relcheck")
    try:
        where = {"the scheduler": client.run_on_scheduler(version, "relcheck")}
    except Exception as e:
        where = {"the scheduler": e}
    where.update({f"worker {w}": v for w, v in client.run(version, "relcheck", on_error="return").items()})
    where = {k: f"no relcheck ({type(v).__name__}: {v})" if isinstance(v, BaseException) else f"relcheck {v}"
             for k, v in where.items()}
    bad = {k: v for k, v in where.items() if v != f"relcheck {mine}"}
    if bad:
        k, v = next(iter(bad.items()))
        raise UsageError(f"--scheduler {scheduler}: {k} has {v}, this process relcheck {mine}; install the same "
                         f"relcheck[dask] on the scheduler and every worker")


def _wait_all(dist, futures, on_done=None) -> dict:
    """Wait in short slices: a Ctrl-C taken by another thread still reaches this one.
    With ``on_done``: each task's result (or :class:`TaskFailed`) is fetched as it
    finishes and passed to ``on_done(k, result)``; returns the finished ones' values by
    key.  A cancelled task (a restarted scheduler) is done: it comes back as a TaskFailed."""
    cancelled = dist.client.FuturesCancelledError
    index = {f.key: k for k, f in enumerate(futures)}
    left, got = set(futures), {}
    while left:
        try:
            ready = dist.wait(list(left), timeout=0.2, return_when="ALL_COMPLETED" if on_done is None
                              else "FIRST_COMPLETED").done
        except TimeoutError:
            continue
        except cancelled:          # raised for the others too: they are looked at again
            ready = {f for f in left if f.status != "pending"}
        for f in sorted(ready, key=lambda f: index[f.key]):
            left.discard(f)
            if on_done is None:
                continue
            if f.status != "finished":
                r = _failed(f)
            else:
                try:
                    got[f.key] = r = f.result()
                except Exception as e:      # its result was lost with its worker after all
                    r = failure(e)
            on_done(index[f.key], r)
    return got


def _failed(future) -> TaskFailed:
    if future.status == "cancelled":
        return TaskFailed("the task was cancelled (scheduler lost or restarted)", "CancelledError")
    try:
        e = future.exception()
    except BaseException as e2:        # the exception itself cannot be read back
        return failure(e2)
    if type(e).__name__ == "KilledWorker":
        return TaskFailed(f"worker lost: {e}", "KilledWorker")
    return failure(e)

