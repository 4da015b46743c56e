"""The page: the three games and teaching, over :mod:`coconcepts.game`, as a Starlette app.

Thin like the terminal: every answer is the game modules', every lesson the
:class:`~coconcepts.game.classroom.Classroom`'s (one lock: concurrent players never corrupt the
model or the lessons file). Plain HTML forms, no script; nothing is fetched from the internet.
Twenty questions keeps its state in the page's address (the answers so far), so the server
holds no sessions. A request that cannot be answered gets a 4xx page saying why.
"""

from __future__ import annotations

from pathlib import Path
from urllib.parse import quote, unquote

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException
from starlette.middleware import Middleware
from starlette.middleware.trustedhost import TrustedHostMiddleware
from starlette.requests import Request
from starlette.responses import HTMLResponse, RedirectResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles
from starlette.templating import Jinja2Templates

from ..errors import CoconceptsError
from ..game.ask import rank_objects
from ..game.describe import describe
from ..game.guess import check_adjectives, judge_fit, rank_nouns
from ..game.questions import TwentyQuestions
from .forms import MAX_BODY, TEACHER_COOKIE, lesson_from_form, lesson_number, parse_answers, read_form
from .guard import Guard
from .pictures import cloud_svg, prototype_labels, relevance_svg

__all__ = ["create_app"]

HERE = Path(__file__).parent
LOOPBACK = ["127.0.0.1", "localhost", "::1", "[::1]"]


def create_app(classroom, shelf, *, allowed_hosts=None, token: str | None = None, threshold: float = 0.9,
               body_timeout: float = 10.0) -> Starlette:
    """The page's app for a classroom (the model, learning) and a shelf (the objects).

    Parameters
    ----------
    classroom : Classroom
    shelf : Shelf
    allowed_hosts : list of str, optional
        The names the page answers to (the ``Host`` header): this computer's loopback names by
        default, any name when a ``token`` is given (the token is the protection then).
    token : str, optional
        The secret every request must carry (:mod:`coconcepts.web.guard`); for a page served
        beyond this computer.
    threshold : float
        Twenty questions names the noun once this sure.
    body_timeout : float
        Seconds a request's body may take to arrive.
    """
    templates = Jinja2Templates(directory=str(HERE / "templates"))
    pictures: dict[str, str | None] = {}

    def page(request: Request, template: str, status: int = 200, **context) -> HTMLResponse:
        teacher = unquote(request.cookies.get(TEACHER_COOKIE, ""))[:60]
        context = {"model": classroom.model, "vocabulary": classroom.vocabulary, "shelf": shelf,
                   "teacher": teacher} | context
        return templates.TemplateResponse(request, template, context, status_code=status)

    def picture(object_id: str) -> str | None:
        if object_id not in pictures:
            try:
                cloud = shelf.cloud(object_id)
            except CoconceptsError:
                cloud = None
            pictures[object_id] = None if cloud is None else cloud_svg(cloud, title=object_id)
        return pictures[object_id]

    def known_object(object_id: str) -> str:
        try:
            return shelf.check(object_id)
        except CoconceptsError as exc:
            raise HTTPException(404, str(exc)) from None

    async def home(request: Request) -> HTMLResponse:
        model = classroom.model
        frame = shelf.frame()
        nouns, adjectives = model.predict_nouns(frame), model.predict_adjectives(frame)
        rows = []
        for i in frame.index:
            poles = [axis.pick(adjectives.loc[i, axis.first], adjectives.loc[i, axis.second])
                     for axis in model.vocabulary_.axes]
            rows.append({"id": i, "noun": nouns.loc[i].idxmax(), "confidence": float(nouns.loc[i].max()),
                         "poles": [(p, float(adjectives.loc[i, p])) for p in poles], "picture": picture(i) is not None})
        return page(request, "home.html", rows=rows, lessons=len(classroom.lessons))

    async def object_page(request: Request) -> HTMLResponse:
        object_id = known_object(request.path_params["object_id"])
        model = classroom.model
        others = shelf.frame() if shelf.table is not None else None
        description = describe(model, shelf.features(object_id), others=others)
        nouns = description.nouns.sort_values("s_comb", ascending=False, kind="stable")
        said = classroom.contradictions()
        disputes = [f"lesson {k.id}: {k.lesson.teacher or 'someone'} says {k.lesson.noun}"
                    + (f" ({', '.join(k.lesson.poles.values())})" if k.lesson.poles else "")
                    for k in classroom.kept(in_force=True)
                    if k.id in said and k.lesson.object == shelf.object_of(object_id)]
        return page(request, "object.html", object_id=object_id, description=description, nouns=nouns,
                    picture=picture(object_id), taught=request.query_params.get("taught"), disputes=disputes)

    async def cloud(request: Request) -> Response:
        object_id = known_object(request.path_params["object_id"])
        svg = picture(object_id)
        if svg is None:
            raise HTTPException(404, f"no recording of {object_id!r}, so no point cloud")
        return Response(svg, media_type="image/svg+xml")

    async def prototype(request: Request) -> HTMLResponse:
        name = request.path_params["name"]
        model = classroom.model
        if name not in (*model.vocabulary_.nouns, *model.vocabulary_.adjectives):
            raise HTTPException(404, f"no noun or adjective {name!r} learned (yet)")
        kind, labels, _ = prototype_labels(model, name)
        strings = {group: "" for group in dict.fromkeys(model.modalities_)}
        for label, group in zip(labels, model.modalities_, strict=True):
            strings[group] += str(label)
        return page(request, "prototype.html", name=name, kind=kind, svg=relevance_svg(model, name), strings=strings)

    async def guess(request: Request) -> HTMLResponse:
        text = request.query_params.get("adjectives", "").strip()
        context: dict = {"text": text}
        if text:
            model = classroom.model
            try:
                words = check_adjectives(model, text)
            except CoconceptsError as exc:
                return page(request, "guess.html", status=400, error=str(exc), **context)
            context |= {"scores": rank_nouns(model, words), "fit": judge_fit(model, words), "words": words,
                        "poles": {model.vocabulary_.axis_of(w).name: w for w in words}}
        return page(request, "guess.html", **context)

    async def questions(request: Request) -> HTMLResponse:
        model = classroom.model
        try:
            answers = parse_answers(request.query_params.getlist("a"))
            game = TwentyQuestions(model, threshold=threshold)
            for word, reply in answers:
                game = game.answer(word, reply)
        except CoconceptsError as exc:
            raise HTTPException(400, str(exc)) from None
        state = [f"{word}:{'maybe' if r is None else ('yes' if r else 'no')}" for word, r in answers]
        poles = {model.vocabulary_.axis_of(a.pole).name: a.pole for a in game.answers if a.pole is not None}
        return page(request, "questions.html", game=game, question=game.next_question(), state=state,
                    ranking=game.ranking(), poles=poles)

    async def ask(request: Request) -> HTMLResponse:
        try:
            skipped = [shelf.check(s) for s in request.query_params.getlist("skip")]
        except CoconceptsError as exc:
            raise HTTPException(400, str(exc)) from None
        disputed = classroom.disputed()  # asked again, first: a third person settles it
        asked = {lesson.object for lesson in classroom.lessons} - disputed | set(skipped)
        needs = rank_objects(classroom.model, shelf.frame(), exclude=asked, first=disputed - set(skipped))
        return page(request, "ask.html", needs=needs[:10], left=len(needs), skipped=skipped)

    async def teach(request: Request) -> HTMLResponse:
        form = await read_form(request)
        try:
            lesson = lesson_from_form(classroom, shelf, form)
        except LookupError as exc:
            raise HTTPException(404, str(exc.args[0])) from None
        except CoconceptsError as exc:
            raise HTTPException(400, str(exc)) from None
        label = shelf.label(form["object"].strip())
        try:
            taught = await run_in_threadpool(classroom.teach, lesson, label=label)
        except CoconceptsError as exc:  # the model could not be saved: nothing was kept
            raise HTTPException(500, str(exc)) from None
        response = page(request, "taught.html", taught=taught, object_id=form.get("object"))
        response.set_cookie(TEACHER_COOKIE, quote(lesson.teacher), max_age=365 * 86400, samesite="strict",
                            httponly=True)
        return response

    async def lessons(request: Request) -> HTMLResponse:
        kept = classroom.kept()[::-1]
        in_force = sum(k.undone is None for k in kept)
        # The note names a lesson by its number only: no text of the address is shown on the page.
        asked = request.query_params.get("undone", "")
        done = next((k for k in kept if str(k.id) == asked and k.undone is not None), None)
        note = None if done is None else (f"Lesson {done.id} ({done.lesson.object} is a {done.lesson.noun}) undone; "
                                          "I have learned anew.")
        return page(request, "lessons.html", kept=kept, said=classroom.contradictions(), in_force=in_force,
                    undone=len(kept) - in_force, note=note)

    async def undo(request: Request) -> Response:
        form = await read_form(request)
        try:
            number = lesson_number(form)
            undone = await run_in_threadpool(classroom.undo, number)
        except CoconceptsError as exc:
            raise HTTPException(400, str(exc)) from None
        return RedirectResponse(f"/lessons?undone={undone.id}", status_code=303)

    async def error(request: Request, exc: HTTPException) -> HTMLResponse:
        return page(request, "error.html", status=exc.status_code, status_code=exc.status_code, message=exc.detail)

    routes = [
        Route("/", home),
        Route("/object/{object_id:path}", object_page),
        Route("/cloud/{object_id:path}", cloud),
        Route("/prototype/{name}", prototype),
        Route("/guess", guess),
        Route("/questions", questions),
        Route("/ask", ask),
        Route("/teach", teach, methods=["POST"]),
        Route("/lessons", lessons),
        Route("/undo", undo, methods=["POST"]),
        Mount("/static", StaticFiles(directory=str(HERE / "static")), name="static"),
    ]
    hosts = list(allowed_hosts or (["*"] if token is not None else LOOPBACK))
    middleware = [Middleware(TrustedHostMiddleware, allowed_hosts=hosts),
                  Middleware(Guard, limit=MAX_BODY, token=token, body_timeout=body_timeout)]
    return Starlette(routes=routes, middleware=middleware, exception_handlers={HTTPException: error})
