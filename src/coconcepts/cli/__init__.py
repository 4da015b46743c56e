"""The ``coconcepts`` command line: thin, it parses, calls one library function, and prints.

Every command is a plain function of its module, registered here by name in the order of the
data's way through the house (simulate, extract, fit, predict, evaluate, play). The command
modules import only typer and rich's console at import time; each command imports the library
when it runs, so that ``coconcepts --help`` starts in a fraction of a second.
"""

from __future__ import annotations

import gc
import inspect

import typer
from typer.core import TyperCommand, TyperGroup

from . import datasets, demo, evaluate, game, learn, lessons, model, perception, reproduce, robots, world

__all__ = ["app", "main"]


def _no_type_after_flags(params: list) -> list:
    """Show no value type after a flag (``--json``, ``--help``) in the help: Typer 0.29's rich help
    writes ``<bool>`` there, as if the flag took a value."""
    for param in params:
        if getattr(param, "is_flag", False) and param.metavar is None:
            param.metavar = ""
    return params


def flowing(help_text: str | None) -> str | None:
    """A command's docstring as its help shows it: each paragraph one line, for rich to wrap.

    Typer 0.29's rich help keeps the docstring's line breaks after the first paragraph, so a
    paragraph wrapped at 96 columns in the source came out ragged at 80 (a full line, then two
    words). A paragraph that starts with ``\\b`` (click's "keep as written") or whose lines
    are a list (``- ``) is kept as it is.

    Examples
    --------
    >>> flowing("First line.\\n\\nOne paragraph\\nin two lines.\\n\\n- a\\n- b")
    'First line.\\n\\nOne paragraph in two lines.\\n\\n- a\\n- b'
    """
    if not help_text:
        return help_text
    paragraphs = inspect.cleandoc(help_text).split("\n\n")
    kept = [
        part if part.startswith("\b") or part.lstrip().startswith("- ") else " ".join(part.split("\n"))
        for part in paragraphs
    ]
    return "\n\n".join(kept)


class _Command(TyperCommand):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.help = flowing(self.help)

    def get_params(self, ctx):
        return _no_type_after_flags(super().get_params(ctx))


class _Group(TyperGroup):
    def get_params(self, ctx):
        return _no_type_after_flags(super().get_params(ctx))


app = typer.Typer(
    cls=_Group,
    name="coconcepts",
    help="Co-learn nouns and adjectives from what a robot sees, hears and feels.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _version(value: bool) -> None:
    if value:
        from importlib.metadata import version

        typer.echo(f"coconcepts {version('coconcepts')}")
        raise typer.Exit()


@app.callback()
def _main(
    show_version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Co-learn nouns and adjectives from what a robot sees, hears and feels."""


COMMANDS = (
    ("demo", demo.demo),
    ("reproduce", reproduce.reproduce),
    ("simulate", world.simulate),
    ("extract", perception.extract),
    ("import-ros", robots.import_ros),
    ("import-yarp", robots.import_yarp),
    ("convert-cy101", datasets.convert_cy101),
    ("split", datasets.split),
    ("fit", model.fit),
    ("predict", model.predict),
    ("show", model.show),
    ("evaluate", evaluate.evaluate),
    ("guess", game.guess),
    ("play", game.play),
    ("ask", learn.ask),
    ("serve", learn.serve),
    ("lessons", lessons.lessons),
)
for _name, _command in COMMANDS:
    app.command(_name, cls=_Command)(_command)


def main() -> None:
    """Entry point of the ``coconcepts`` console script."""
    try:
        app()
    finally:
        # The command is done: what is left is the interpreter's teardown, whose cyclic
        # collections would walk every object of numpy, scipy, pandas and scikit-learn (0.5 s
        # of a 'fit', as long as reading its table). Frozen, they are left to the process's end.
        gc.freeze()
