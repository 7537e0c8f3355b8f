"""Running a sweep: cases on local processes or a Dask cluster, resumable, one table at the end.

Layout of the output folder::

    results.csv        one row per case (see walker_sim.sweep.results), sorted by case id
    cached_rows.csv    finished rows of cases not in the current grid (or of an earlier
                       version of a case): reused when a later grid has them again
    cases/<id>.yaml    each case's scenario: `walker-sim run cases/<id>.yaml` reproduces its row
    logs/<id>.mcap     with logs=True
    heatmap_<controller>.png

While the sweep runs, ``results.csv`` grows by one flushed row per finished case; a rerun reuses
rows whose case id and scenario hash match and runs the rest. The hash covers the case's scenario
text without its name and description (so a copied or renamed spec reuses the rows), not
walker_sim's code nor the robot file's content: after changing either, sweep into a fresh folder.

Full-body cases go to an :class:`Executor`; LIPM cases run in batches of the vectorised simulator
in this process (with ``logs=True`` they run one by one through the executor instead, as only
single runs log).
"""

from __future__ import annotations

import itertools
import multiprocessing
import traceback
from collections.abc import Callable, Collection, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, TypeVar

from walker_sim.errors import InputError, SimulationDiverged, WalkerSimError
from walker_sim.runner import RunOutcome
from walker_sim.sweep.cases import SweepCase, expand_cases
from walker_sim.sweep.results import (
    CACHE_FILE,
    RESULTS_FILE,
    ResultsWriter,
    Row,
    case_row,
    read_rows,
    write_table,
)
from walker_sim.sweep.spec import LoadedSweep

J = TypeVar("J")
R = TypeVar("R")


@dataclass(frozen=True)
class CaseJob:
    """What a worker needs to run one case (picklable)."""

    case: SweepCase
    case_path: str
    log_path: str | None


@dataclass(frozen=True)
class CaseResult:
    case_id: str
    row: Row | None
    error: str = ""
    input_error: bool = False


def run_case(job: CaseJob) -> CaseResult:
    """Run one case from its scenario text, exactly as `walker-sim run <case_path>` would."""
    from walker_sim.runner import run_scenario
    from walker_sim.scenario import LoadedScenario, parse_scenario

    case = job.case
    try:
        scenario = parse_scenario(case.text, job.case_path)
        loaded = LoadedScenario(scenario=scenario, path=Path(job.case_path), text=case.text)
        log_path = Path(job.log_path) if job.log_path is not None else None
        try:
            outcome, _ = run_scenario(loaded, log_path)
        except SimulationDiverged as exc:
            outcome = RunOutcome(
                name=case.case_id,
                model=scenario.model,
                fell=True,
                fall_reason=f"simulation diverged: {exc}",
                diverged=True,
            )
    except InputError as exc:
        return CaseResult(case.case_id, None, f"{type(exc).__name__}: {exc}", input_error=True)
    except WalkerSimError as exc:
        return CaseResult(case.case_id, None, f"{type(exc).__name__}: {exc}")
    except Exception as exc:  # a bug in one case must not end a long sweep: report it, go on
        trace = traceback.format_exc(limit=-8)
        return CaseResult(case.case_id, None, f"internal error: {exc!r}\n{trace}")
    return CaseResult(case.case_id, case_row(case, outcome))


class Executor(Protocol):
    """Runs `fn` over `jobs` and yields the results as they finish (in any order)."""

    def map_unordered(self, fn: Callable[[J], R], jobs: Sequence[J]) -> Iterator[R]: ...


class SerialExecutor:
    """This process, one case after the other."""

    def map_unordered(self, fn: Callable[[J], R], jobs: Sequence[J]) -> Iterator[R]:
        for job in jobs:
            yield fn(job)


#: Imported once by the fork server, so that each worker starts with MuJoCo, Pinocchio and the
#: controller loaded (imports only: no model or simulator state is forked).
FORKSERVER_PRELOAD = ("walker_sim.sweep.execute", "walker_sim.control.scenario_run")


class ProcessExecutor:
    """Local worker processes, started by forkserver (no fork of a process holding MuJoCo)."""

    def __init__(self, workers: int, start_method: str = "forkserver") -> None:
        if workers < 1:
            raise InputError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self.start_method = start_method

    def map_unordered(self, fn: Callable[[J], R], jobs: Sequence[J]) -> Iterator[R]:
        """On Ctrl-C or SIGTERM (a KeyboardInterrupt here), the jobs not started are cancelled,
        the running ones finish and their results are yielded, then the interrupt goes on."""
        context = multiprocessing.get_context(self.start_method)
        if self.start_method == "forkserver":
            # Takes effect when the fork server starts (the first pool of this process).
            context.set_forkserver_preload(list(FORKSERVER_PRELOAD))  # type: ignore[attr-defined]
        pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=context)
        # Submitted, not yet yielded. At most one job per worker: the pool would mark more
        # jobs running (it queues one ahead), and an interrupt could then not cancel them.
        unreported: set[Future[R]] = set()
        try:
            queue = iter(jobs)
            unreported.update(pool.submit(fn, job) for job in itertools.islice(queue, self.workers))
            while unreported:
                done, _ = wait(unreported, return_when=FIRST_COMPLETED)
                for future in done:
                    unreported.discard(future)
                    yield future.result()
                    unreported.update(pool.submit(fn, job) for job in itertools.islice(queue, 1))
        except KeyboardInterrupt:
            yield from _finish_running(pool, unreported)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def _finish_running(pool: ProcessPoolExecutor, futures: Collection[Future[R]]) -> Iterator[R]:
    """Cancel the `futures` not started, wait for the running ones, and yield the results of
    those that succeeded (a worker hit by the same Ctrl-C, or killed, gives none)."""
    for future in futures:
        future.cancel()
    pool.shutdown(wait=True)
    for future in futures:
        if not future.cancelled() and future.exception() is None:
            yield future.result()


class DaskExecutor:
    """A Dask cluster at `address` (``tcp://host:8786``, or a LocalCluster's address).

    Workers get the case's scenario text, not its file; they need walker_sim installed, and a
    scenario's robot file (``walker.mjcf``, made absolute) and log paths must exist for them:
    on a remote cluster, a shared filesystem at the same paths.
    """

    def __init__(self, address: str) -> None:
        self.address = address

    def map_unordered(self, fn: Callable[[J], R], jobs: Sequence[J]) -> Iterator[R]:
        try:
            from dask.distributed import Client, as_completed
        except ImportError as exc:
            raise InputError(
                "--dask needs dask.distributed: pip install 'walker-sim[dask]'"
            ) from exc
        try:
            client = Client(self.address, timeout=10)
        except OSError as exc:
            raise InputError(
                f"cannot connect to the Dask scheduler at {self.address}: {exc}"
            ) from exc
        try:
            futures = client.map(fn, list(jobs), pure=False)
            try:
                for future in as_completed(futures):
                    yield future.result()
            finally:
                client.cancel(futures)
        finally:
            client.close()


@dataclass
class SweepSummary:
    """What a sweep did."""

    out_dir: Path
    total: int
    reused: int = 0
    ran: int = 0
    failures: list[tuple[str, str]] = field(default_factory=list)
    set_aside: int = 0
    """Rows of the old table left out of the new one (other grid, or changed scenario text),
    kept in :data:`~walker_sim.sweep.results.CACHE_FILE` for a later grid to reuse."""
    heatmaps: list[Path] = field(default_factory=list)

    @property
    def results_path(self) -> Path:
        return self.out_dir / RESULTS_FILE

    @property
    def cache_path(self) -> Path:
        return self.out_dir / CACHE_FILE


ProgressCallback = Callable[[int, int, int], None]
"""Called as (cases done, of them fell, total) at the start and after every case; the reused
rows count as done (and as fell if they fell)."""


@dataclass
class _Progress:
    """Cases done and fallen so far (reused rows included), reported to a callback."""

    callback: ProgressCallback | None
    total: int
    done: int = 0
    fell: int = 0

    def add(self, row: Row | None) -> None:
        """One more case done: `row`, or None for a case that failed without a row."""
        self.done += 1
        self.fell += row is not None and row["fell"] == "true"
        self.report()

    def report(self) -> None:
        if self.callback is not None:
            self.callback(self.done, self.fell, self.total)


def _write_cases(cases: Iterable[SweepCase], folder: Path) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    for case in cases:
        path = folder / f"{case.case_id}.yaml"
        if not path.exists() or path.read_text(encoding="utf-8") != case.text:
            path.write_text(case.text, encoding="utf-8")


LipmBatches = Callable[[set[str]], Iterable[list[Row]]]
"""Given the ids of the cases to run, the rows of every case, one list per simulator batch."""


def run_sweep(
    sweep: LoadedSweep,
    out_dir: Path,
    executor: Executor | None = None,
    *,
    logs: bool = False,
    progress: ProgressCallback | None = None,
    heatmaps: bool = True,
) -> SweepSummary:
    """Run the cases of `sweep` that `out_dir` lacks, then write the sorted table and heat maps.

    `executor` defaults to this process. Cases that raise an internal error get no row (a rerun
    retries them) and are listed in the summary; a case whose input is bad stops the sweep.
    """
    cases = expand_cases(sweep)
    batches: LipmBatches | None = None
    if sweep.base.scenario.model == "lipm" and not logs:
        from walker_sim.sweep.lipm_batch import run_lipm_batches

        gaits = {g.name: sweep.gait_of(g) for g in sweep.gaits}

        def lipm(todo_ids: set[str]) -> Iterable[list[Row]]:
            return run_lipm_batches(
                sweep.base.scenario, sweep.controllers, cases, todo_ids, gaits=gaits
            )

        batches = lipm

    return run_cases(
        cases,
        out_dir,
        executor,
        logs=logs,
        progress=progress,
        heatmaps=heatmaps,
        lipm_batches=batches,
    )


def run_cases(
    cases: Sequence[SweepCase],
    out_dir: Path,
    executor: Executor | None = None,
    *,
    logs: bool = False,
    progress: ProgressCallback | None = None,
    heatmaps: bool = True,
    lipm_batches: LipmBatches | None = None,
) -> SweepSummary:
    """Run the `cases` (sorted by id) that `out_dir` lacks, then write the table and heat maps.

    What :func:`run_sweep` does for a grid, for any set of cases (a sweep's, or the seeded
    held-out sets of :mod:`walker_sim.analysis.held_out`). With `lipm_batches` the cases run in
    this process through it, not through the executor.
    """
    executor = executor if executor is not None else SerialExecutor()
    out_dir.mkdir(parents=True, exist_ok=True)
    case_dir = out_dir / "cases"
    _write_cases(cases, case_dir)
    results_path = out_dir / RESULTS_FILE
    cache_path = out_dir / CACHE_FILE
    old_rows = read_rows(results_path)
    known = [*read_rows(cache_path), *old_rows]  # a row of the table wins over a cached one
    done = _reusable(cases, known)
    summary = SweepSummary(out_dir=out_dir, total=len(cases), reused=len(done))
    summary.set_aside = len({_row_key(r) for r in old_rows} - {_row_key(r) for r in done.values()})
    todo = [c for c in cases if c.case_id not in done]
    tally = _Progress(progress, len(cases), len(done))
    tally.fell = sum(row["fell"] == "true" for row in done.values())
    tally.report()
    with ResultsWriter(results_path) as writer:

        def record(row: Row) -> None:
            writer.append(row)
            done[row["case_id"]] = row
            summary.ran += 1
            tally.add(row)

        if lipm_batches is not None:
            for rows in lipm_batches({c.case_id for c in todo}):
                for row in rows:
                    record(row)
        else:
            log_dir = out_dir / "logs"
            jobs = [
                CaseJob(
                    case=c,
                    case_path=str(case_dir / f"{c.case_id}.yaml"),
                    log_path=str(log_dir / f"{c.case_id}.mcap") if logs else None,
                )
                for c in todo
            ]
            results = executor.map_unordered(run_case, jobs)
            try:
                for result in results:
                    if result.row is not None:
                        record(result.row)
                        continue
                    if result.input_error:
                        where = case_dir / f"{result.case_id}.yaml"
                        raise InputError(f"case {result.case_id} ({where}): {result.error}")
                    summary.failures.append((result.case_id, result.error))
                    tally.add(None)
            finally:
                close = getattr(results, "close", None)
                if close is not None:
                    close()
    table = [done[c.case_id] for c in cases if c.case_id in done]
    cached = _set_aside(known, table)
    if cached or cache_path.exists():
        write_table(cache_path, cached)  # first: an interruption here loses no row
    write_table(results_path, table)
    if heatmaps:
        from walker_sim.sweep.heatmap import write_heatmaps

        summary.heatmaps = write_heatmaps(table, out_dir)
    return summary


def _row_key(row: Row) -> tuple[str, str]:
    return row["case_id"], row["scenario_sha256"]


def _reusable(cases: Sequence[SweepCase], rows: Iterable[Row]) -> dict[str, Row]:
    """case id → the last of `rows` whose id and resume key are those of one of `cases`."""
    keys = {(c.case_id, c.resume_sha256) for c in cases}
    return {row["case_id"]: row for row in rows if _row_key(row) in keys}


def _set_aside(known: Iterable[Row], table: Iterable[Row]) -> list[Row]:
    """The `known` rows (one per case id and resume key) that `table` does not hold, sorted."""
    kept = {_row_key(r) for r in table}
    rows = {_row_key(r): r for r in known if _row_key(r) not in kept}
    return [rows[key] for key in sorted(rows)]
