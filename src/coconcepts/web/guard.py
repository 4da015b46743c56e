"""What stands between the network and the page: who may send, how much, how slowly.

One ASGI middleware, :class:`Guard`, applies every rule before the app sees a request:

- **The token** (only when the page is served beyond this computer): every request carries the
  secret the command printed, in the address (``?token=...``) or in the cookie the first such
  request sets; without it a 403. The cookie is ``SameSite=Strict`` and ``HttpOnly``, so another
  site's page can neither send nor read it.
- **Same origin** for every request that can change something (any method but GET and HEAD):
  a browser says where a form came from, in ``Origin`` (``null`` from a sandboxed frame, a file
  or a redirect: refused, since the sender cannot be told), else in ``Sec-Fetch-Site`` (only
  ``same-origin`` and ``none``, a person typing, pass) or ``Referer`` (its host must be this
  page's). A request that says none of these comes from no browser page (curl, a script on this
  computer) and is let through: a cross-site form always says one of them.
- **The body**: read whole here, at most ``limit`` bytes however it is sent (a ``Content-Length``
  over it, or a chunked body as soon as it passes it: 413), within ``body_timeout`` seconds
  (408), so that a slow or endless body never holds a worker or memory.
- **Requests at once**: at most ``max_requests`` are answered at a time (503 for the next), a
  bound on work, not on connections (the server closes idle and slow connections itself).
"""

from __future__ import annotations

import asyncio
import secrets
from http.cookies import SimpleCookie
from urllib.parse import parse_qs, urlsplit

__all__ = ["TOKEN_COOKIE", "Guard", "new_token"]

#: The cookie that carries the token after the first request with it in the address.
TOKEN_COOKIE = "coconcepts_token"
#: Methods that only read: no origin check (a link from another site may open the page).
SAFE_METHODS = frozenset({"GET", "HEAD"})


def new_token() -> str:
    """A fresh secret for the address of a page served beyond this computer (128 random bits)."""
    return secrets.token_urlsafe(16)


class Guard:
    """The rules of the module docstring, around ``app``.

    Parameters
    ----------
    app : ASGI app
    limit : int
        The largest request body taken, in bytes.
    token : str or None
        The secret every request must carry; None when the page is for this computer only.
    body_timeout : float
        Seconds a request's body may take to arrive.
    max_requests : int
        Requests answered at once.
    """

    def __init__(self, app, *, limit: int, token: str | None = None, body_timeout: float = 10.0,
                 max_requests: int = 64) -> None:
        self.app, self.limit, self.token = app, limit, token
        self.body_timeout, self.max_requests = body_timeout, max_requests
        self.busy = 0

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = _headers(scope)
        set_cookie = False
        if self.token is not None:
            given = _token_given(scope, headers)
            if given is None or not secrets.compare_digest(given, self.token):
                return await _plain(send, 403, "this page needs the address with its token, as 'coconcepts serve' "
                                               "printed it")
            set_cookie = TOKEN_COOKIE not in _cookies(headers)
        if scope["method"] not in SAFE_METHODS:
            refusal = _cross_site(headers)
            if refusal:
                return await _plain(send, 403, f"a form from another site may not teach this robot ({refusal})")
        declared = headers.get("content-length", "0").strip() or "0"
        if not declared.isdigit():
            return await _plain(send, 400, "the request's Content-Length is no number")
        if int(declared) > self.limit:
            return await _plain(send, 413, f"a lesson is at most {self.limit} bytes")
        if self.busy >= self.max_requests:
            return await _plain(send, 503, "too many requests at once; try again in a moment")
        self.busy += 1
        try:
            body = b""
            if scope["method"] not in SAFE_METHODS or "transfer-encoding" in headers or int(declared):
                body, status = await self._read_body(receive)
                if status is not None:
                    return await _plain(send, status, _BODY_REFUSALS[status].format(limit=self.limit))
            await self.app(scope, _replay(body, receive), _with_cookie(send, self.token) if set_cookie else send)
        finally:
            self.busy -= 1

    async def _read_body(self, receive) -> tuple[bytes, int | None]:
        """The whole body, or the status refusing it (413 too long, 408 too slow, 400 gone)."""
        chunks, size = [], 0
        loop = asyncio.get_running_loop()
        deadline = loop.time() + self.body_timeout
        while True:
            try:
                message = await asyncio.wait_for(receive(), max(deadline - loop.time(), 0.0))
            except TimeoutError:
                return b"", 408
            if message["type"] == "http.disconnect":
                return b"", 400
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.limit:
                return b"", 413
            chunks.append(chunk)
            if not message.get("more_body", False):
                return b"".join(chunks), None


_BODY_REFUSALS = {
    413: "a lesson is at most {limit} bytes",
    408: "the request's body came too slowly",
    400: "the request's body was cut off",
}


def _headers(scope) -> dict[str, str]:
    return {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}


def _cookies(headers: dict[str, str]) -> dict[str, str]:
    cookie = SimpleCookie()
    try:
        cookie.load(headers.get("cookie", ""))
    except Exception:  # http.cookies raises CookieError on a malformed header: no cookies then
        return {}
    return {key: morsel.value for key, morsel in cookie.items()}


def _token_given(scope, headers: dict[str, str]) -> str | None:
    query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
    if query.get("token"):
        return query["token"][0]
    return _cookies(headers).get(TOKEN_COOKIE)


def _cross_site(headers: dict[str, str]) -> str:
    """Why a request that can change something comes from another site's page ('' if it does not)."""
    host = headers.get("host", "")
    origin = headers.get("origin")
    if origin is not None:
        if origin.strip() == "null":
            return "Origin: null, a sandboxed frame or a file"
        if urlsplit(origin).netloc != host:
            return f"Origin: {origin[:100]}"
        return ""
    site = headers.get("sec-fetch-site")
    if site is not None and site not in ("same-origin", "none"):
        return f"Sec-Fetch-Site: {site[:40]}"
    referer = headers.get("referer")
    if referer is not None and urlsplit(referer).netloc != host:
        return "Referer of another site"
    return ""


def _replay(body: bytes, receive):
    """A ``receive`` that gives the body read already, then waits for the disconnect as before."""
    sent = False

    async def replay():
        nonlocal sent
        if not sent:
            sent = True
            return {"type": "http.request", "body": body, "more_body": False}
        return await receive()

    return replay


def _with_cookie(send, token: str):
    cookie = f"{TOKEN_COOKIE}={token}; Path=/; HttpOnly; SameSite=Strict".encode("latin-1")

    async def sender(message):
        if message["type"] == "http.response.start":
            message = {**message, "headers": [*message.get("headers", []), (b"set-cookie", cookie)]}
        await send(message)

    return sender


async def _plain(send, status: int, text: str) -> None:
    body = text.encode("utf-8")
    headers = [(b"content-type", b"text/plain; charset=utf-8"), (b"content-length", str(len(body)).encode()),
               (b"connection", b"close")]
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": body})
