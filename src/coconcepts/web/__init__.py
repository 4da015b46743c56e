"""The games in a browser: ``coconcepts serve`` (a page over :mod:`coconcepts.game`).

:func:`create_app` builds the Starlette app from a classroom and a shelf of objects; :func:`run`
serves it with uvicorn until Ctrl-C, on a socket :func:`bind` made; a page served beyond this
computer (not :func:`is_loopback`) needs a :func:`new_token`. Templates and the style sheet ship
inside the package.
"""

from .app import create_app
from .guard import new_token
from .server import bind, is_loopback, run

__all__ = ["bind", "create_app", "is_loopback", "new_token", "run"]
