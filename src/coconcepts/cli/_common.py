"""What every command shares: clean errors, the consoles, progress bars, tables.

Light on purpose: importing this (and every command module) loads typer and rich's console only,
so that ``coconcepts --help`` starts at once; each command imports what it needs when it runs.
"""

from __future__ import annotations

import errno
import functools
import os
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import typer
from rich.console import Console

from ..errors import CoconceptsError, CoconceptsWarning

__all__ = [
    "DASK_HELP",
    "check_output_file",
    "check_output_folder",
    "check_test_objects",
    "console",
    "count_of",
    "err_console",
    "fail",
    "handle_errors",
    "load_model_given",
    "os_error_message",
    "print_frame",
    "print_wide",
    "progress_bar",
    "require_rows",
    "warn",
]

#: The help of every command's ``--dask`` option.
DASK_HELP = (
    "Run the parallel work on a Dask cluster: a scheduler address (tcp://host:8786), or 'local' "
    "to start one on this machine. Needs the 'dask' extra; the numbers do not change."
)

console = Console()
# Messages are not wrapped at 80 columns: in a log file a wrapped line cuts a path or a number in
# two, and a terminal wraps long lines itself.
err_console = Console(stderr=True, soft_wrap=True)

F = TypeVar("F", bound=Callable)


#: Longer messages are cut: a hostile file must not print megabytes of error.
MAX_MESSAGE = 1000

#: What an operating-system error means, in the words of the messages.
_OS_REASONS = {
    errno.ENOENT: "no such file or folder",
    errno.EISDIR: "is a folder, not a file",
    errno.ENOTDIR: "a part of this path is a file, not a folder",
    errno.EACCES: "permission denied",
    errno.EPERM: "operation not permitted",
    errno.EROFS: "read-only file system",
    errno.ENOSPC: "no space left on the device",
    errno.EDQUOT: "disk quota exceeded",
    errno.ENAMETOOLONG: "file name too long",
    errno.EEXIST: "exists already",
    errno.EXDEV: "cannot be moved across file systems",
}


def count_of(n: int, one: str, many: str | None = None) -> str:
    """``n`` and the word in its number: ``1 noun``, ``2 nouns``, ``3 axes``."""
    return f"{n} {one if n == 1 else many or one + 's'}"


def fail(message: str) -> typer.Exit:
    """Print ``message`` as an error and return the exit to raise (status 1)."""
    from rich.markup import escape

    if len(message) > MAX_MESSAGE:
        message = f"{message[:MAX_MESSAGE]}... ({len(message) - MAX_MESSAGE:,} more characters)"
    # Escaped: a message such as "must be in [0, 1]" is text, not markup.
    err_console.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)
    return typer.Exit(code=1)


def warn(message: str) -> None:
    """Print ``message`` as a warning on standard error (one line)."""
    from rich.markup import escape

    err_console.print(f"[yellow]warning:[/] {escape(message)}", highlight=False, soft_wrap=True)


def os_error_message(exc: OSError) -> str:
    """One line for an operating-system error: the path it concerns and what went wrong."""
    reason = _OS_REASONS.get(exc.errno) or (exc.strerror or str(exc)).lower()
    paths = [str(name) for name in (exc.filename, exc.filename2) if name is not None]
    return f"{' -> '.join(paths)}: {reason}" if paths else reason


def handle_errors(command: F) -> F:
    """Turn bad input into one line and exit status 1: a :class:`CoconceptsError` (not a bug), or
    an operating-system error (a missing file, a full disk, a read-only folder) naming the path.

    A :class:`CoconceptsWarning` is printed as one line ``warning: ...`` on standard error.
    """

    @functools.wraps(command)
    def wrapper(*args, **kwargs):
        with warnings.catch_warnings():
            warnings.simplefilter("default", CoconceptsWarning)
            shown = warnings.showwarning

            def show(message, category, filename, lineno, file=None, line=None):
                if issubclass(category, CoconceptsWarning):
                    warn(str(message))
                else:
                    shown(message, category, filename, lineno, file, line)

            warnings.showwarning = show
            try:
                return command(*args, **kwargs)
            except CoconceptsError as exc:
                raise fail(str(exc)) from None
            except OSError as exc:
                raise fail(os_error_message(exc)) from None

    return wrapper  # type: ignore[return-value]


class LineProgress:
    """Progress as lines on standard error, for a log file or a pipe (no terminal to draw a bar in).

    The same calls as rich's ``Progress`` that the commands use; a line when a task starts, at
    most every ``every`` seconds while it advances, and when it is done.
    """

    def __init__(self, every: float = 10.0) -> None:
        import time

        self._clock, self._every = time.monotonic, every
        self._tasks: dict[int, dict] = {}

    def __enter__(self) -> LineProgress:
        return self

    def __exit__(self, *exc) -> None:
        return None

    def add_task(self, description: str, total: int | None = None, **_) -> int:
        key = len(self._tasks)
        self._tasks[key] = {"description": description, "total": total, "done": 0, "start": self._clock(), "said": -1.0}
        return key

    def update(self, key: int, *, completed=None, total=None, advance=None, description=None, **_) -> None:
        task = self._tasks[key]
        task["total"] = total if total is not None else task["total"]
        task["description"] = description or task["description"]
        done = task["done"] + (advance or 0) if completed is None else completed
        now = self._clock()
        finished = task["total"] is not None and done >= task["total"] and task["done"] < task["total"]
        # Said when it starts too: a stage that takes a while before its first step (compiling) is named.
        starting = task["said"] < 0
        if starting or (done != task["done"] and (finished or now - task["said"] >= self._every)):
            of = f"/{task['total']}" if task["total"] is not None else ""
            err_console.print(f"{task['description']}: {done}{of} ({now - task['start']:.0f} s)", highlight=False)
            task["said"] = now
        task["done"] = done


def check_output_file(path: Path | None, option: str) -> None:
    """Refuse, before any work starts, an output file that cannot be written.

    A folder, a path through a file (``FILE/x``), a folder that cannot be written into: each is
    one line naming the path and the option. A named pipe or a character device
    (``/dev/stdout``) is fine: it is written into directly; a symbolic link is written through.
    """
    from ..data.atomic import is_stream

    if path is None or is_stream(path):
        return
    target = Path(os.path.realpath(path)) if os.path.islink(path) else Path(path)
    if target.is_dir():
        raise fail(f"{path}: is a folder, not a file ({option} names the file to write)")
    _check_can_write_into(target.parent, path, option)


def check_output_folder(path: Path, option: str) -> None:
    """Refuse, before any work starts, an output folder that cannot be made or written into."""
    target = Path(os.path.realpath(path)) if os.path.islink(path) else Path(path)
    if target.exists() and not target.is_dir():
        raise fail(f"{path}: exists and is not a folder ({option} names a folder to write into)")
    if target.exists():
        _check_can_write_into(target, path, option)
    # Runs are written beside the folder first (a temporary sibling), then moved into it.
    _check_can_write_into(Path(os.path.abspath(target)).parent, path, option)


def _check_can_write_into(folder: Path, path: Path, option: str) -> None:
    existing = next((p for p in (folder, *folder.parents) if p.exists() or p.is_symlink()), Path("."))
    if not existing.is_dir():
        raise fail(f"{path}: {existing} is a file, not a folder ({option})")
    if not os.access(existing, os.W_OK | os.X_OK):
        read_only = bool(os.statvfs(existing).f_flag & os.ST_RDONLY)
        reason = "read-only file system" if read_only else "permission denied"
        raise fail(f"{path}: cannot write into {existing} ({reason})")


def load_model_given(model_path: Path, table_path: Path):
    """The model of ``predict MODEL TABLE`` (one that answers only), saying so when the two look swapped."""
    from ..concepts.fitted import load_fitted
    from ..data.model_file import read_model_file
    from ..errors import ModelFileError

    try:
        return load_fitted(model_path)
    except ModelFileError as exc:
        refused = exc
    try:
        with open(table_path, "rb") as handle:
            looks_like_json = handle.read(1024).lstrip().startswith(b"{")
        if looks_like_json:
            read_model_file(table_path)
    except (OSError, ModelFileError):
        looks_like_json = False
    if not looks_like_json:
        raise refused
    raise ModelFileError(
        f"{model_path} is not a model but {table_path} is: the two look swapped "
        f"(the model comes first: predict {table_path} {model_path})"
    )


def require_rows(table, what: str) -> None:
    """Refuse a table with a header but no rows, naming the file."""
    from ..errors import DataError

    if len(table) == 0:
        raise DataError(f"holds a header but no rows: no objects to {what}", file=table.source)


def progress_bar():
    """Progress on standard error, so that standard output stays clean for data: a bar on a
    terminal, lines otherwise (:class:`LineProgress`)."""
    if not err_console.is_terminal:
        return LineProgress()
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    return Progress(
        TextColumn("[progress.description]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=err_console,
        transient=False,
    )


def print_wide(renderable, *, console: Console = console) -> None:
    """Print on ``console`` (stdout); into a file or a pipe at the renderable's full width, not 80 columns.

    Rich wraps to 80 columns when stdout is not a terminal, which folds a wide table's every
    cell over several lines in a file (``coconcepts evaluate ... > table.txt``); a file has
    no width to respect.
    """
    if console.is_terminal:
        console.print(renderable)
        return
    # Measured against a width no table reaches, or rich caps the measure at its 80 columns.
    width = max(console.measure(renderable, options=console.options.update_width(100_000)).maximum, 80)
    Console(width=width, file=console.file, highlight=False).print(renderable)


def print_frame(frame, title: str, first: str, *, console: Console = console) -> None:
    """Print a DataFrame as a rich table, its index as the first column named ``first``."""
    from rich.table import Table

    table = Table(title=title, title_justify="left")
    table.add_column(first)
    for column in frame.columns:
        table.add_column(str(column), overflow="fold")
    for index, row in frame.iterrows():
        table.add_row(str(index), *[_cell(v) for v in row])
    print_wide(table, console=console)


def _cell(value) -> str:
    if isinstance(value, float) or type(value).__name__.startswith("float"):
        return f"{value:.3f}"
    return str(value)


def check_test_objects(value: str | None) -> None:
    """Refuse, before any work starts, a ``--test-objects`` that names no make-up of the test objects."""
    from ..world.catalogue import TEST_MAKEUPS

    if value is not None and value not in TEST_MAKEUPS:
        raise fail(f"--test-objects must be {' or '.join(TEST_MAKEUPS)}, not {value!r}")
