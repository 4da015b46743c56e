"""Serving the page: uvicorn in this process, stopped cleanly by Ctrl-C (SIGINT) or SIGTERM.

The address is bound here, before anything is printed, so that a busy port or a bad address is
one clean error (:class:`~coconcepts.errors.DataError`) rather than uvicorn's own log line after
"playing at". Connections that send nothing, or send their request's head too slowly, are
closed after ``head_timeout`` seconds (uvicorn closes an idle connection only between requests);
a slow body is the app's :class:`~coconcepts.web.guard.Guard`'s to time out.
"""

from __future__ import annotations

import errno
import ipaddress
import socket

from ..errors import DataError

__all__ = ["LOOPBACK_HOSTS", "bind", "is_loopback", "make_server", "run"]

#: Names of this computer's own loopback address.
LOOPBACK_HOSTS = ("127.0.0.1", "localhost", "::1")
#: Connections at once (each idle or slow one is closed after the head timeout).
MAX_CONNECTIONS = 1024


def is_loopback(host: str) -> bool:
    """Whether ``host`` is this computer only (``127.0.0.0/8``, ``::1``, ``localhost``)."""
    if host.strip("[]") == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def bind(host: str, port: int) -> socket.socket:
    """A listening socket on ``host``:``port``; a clean :class:`DataError` if it cannot be had."""
    if not 0 <= port < 65536:
        raise DataError(f"--port must be from 0 (any free port) to 65535, not {port}")
    try:
        family, kind, proto, _, address = socket.getaddrinfo(
            host.strip("[]"), port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE
        )[0]
    except (socket.gaierror, UnicodeError) as exc:
        raise DataError(f"cannot listen on {host!r}: not an address of this computer ({exc})") from None
    sock = socket.socket(family, kind, proto)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind(address)
        sock.listen(128)
    except OSError as exc:
        sock.close()
        reason = "the port is in use" if exc.errno == errno.EADDRINUSE else (exc.strerror or str(exc)).lower()
        raise DataError(f"cannot listen on {host}:{port}: {reason}") from None
    sock.set_inheritable(True)
    return sock


def _protocol(head_timeout: float):
    """uvicorn's HTTP/1.1 protocol, closing a connection whose request head takes too long."""
    import h11
    from uvicorn.protocols.http.h11_impl import H11Protocol

    class TimelyH11Protocol(H11Protocol):
        _head_timer = None

        def connection_made(self, transport) -> None:
            super().connection_made(transport)
            self._arm()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            # h11 stays IDLE on our peer's side until a whole request head has arrived.
            if self.conn.their_state is h11.IDLE:
                if self._head_timer is None:
                    self._arm()
            else:
                self._disarm()

        def on_response_complete(self) -> None:
            super().on_response_complete()
            self._disarm()  # uvicorn's keep-alive timeout takes over until the next byte

        def connection_lost(self, exc) -> None:
            self._disarm()
            super().connection_lost(exc)

        def _arm(self) -> None:
            self._head_timer = self.loop.call_later(head_timeout, self._too_slow)

        def _disarm(self) -> None:
            if self._head_timer is not None:
                self._head_timer.cancel()
                self._head_timer = None

        def _too_slow(self) -> None:
            self._head_timer = None
            if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
                self.transport.close()

    return TimelyH11Protocol


def make_server(app, *, head_timeout: float = 10.0):
    """The uvicorn server ``coconcepts serve`` runs (the tests serve the same one)."""
    import uvicorn

    config = uvicorn.Config(app, log_level="warning", access_log=False, http=_protocol(head_timeout),
                            timeout_graceful_shutdown=10, timeout_keep_alive=5, limit_concurrency=MAX_CONNECTIONS,
                            lifespan="off")
    return uvicorn.Server(config)


def run(app, sock: socket.socket, *, head_timeout: float = 10.0) -> None:
    """Serve ``app`` on the bound ``sock`` until interrupted; the lesson being learned is finished first.

    uvicorn handles SIGINT and SIGTERM: it stops taking requests, lets the running ones finish
    (a lesson's writes are atomic either way), then raises the signal again, which for Ctrl-C is
    the ``KeyboardInterrupt`` taken here as the end of serving.
    """
    try:
        make_server(app, head_timeout=head_timeout).run(sockets=[sock])
    except KeyboardInterrupt:
        pass
    finally:
        sock.close()
