"""The web app: one page where a person types the task, demonstrates it, answers the
questions and watches the robot learn; a JSON API under ``/api`` behind it.

The dialogue is replayed from the stored answers on every request (it is deterministic
and takes milliseconds), so the server holds no dialogue state of its own: a restart,
or a second tab, sees exactly what was answered.
"""

from __future__ import annotations

import io
import json
import logging
from collections import OrderedDict
from collections.abc import Sequence
from contextlib import asynccontextmanager
from importlib import resources
from pathlib import Path
from typing import Annotated

import numpy as np
from fastapi import FastAPI, Query, Request
from fastapi import Path as FastAPIPath
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute
from fastapi.responses import HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.datastructures import Headers
from starlette.middleware.trustedhost import TrustedHostMiddleware
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send
from pydantic import BaseModel, ConfigDict, Field, StringConstraints, model_validator

from dialoguestl import stl
from dialoguestl.dialogue import (
    AnswerError,
    Question,
    ReplayUser,
    Result,
    Session,
    SessionError,
    Unanswered,
    parse_answer,
)
from dialoguestl.dialogue.session import check_demos
from dialoguestl.domain import DemoError, Domain, DomainError, load_domain
from dialoguestl.nl import language_for
from dialoguestl.nl.normalize import InputError
from dialoguestl.web.store import Store, StoredSession
from dialoguestl.web.training import Busy, Trainer

MAX_SENTENCE = 500
MAX_STEPS = 500
MAX_DEMOS = 20
MAX_BODY = 1_000_000  # bytes: 20 demonstrations of 500 steps fit many times over
MAX_ID = 2**63 - 1  # SQLite's largest row id
LOCAL_HOSTS = ("127.0.0.1", "localhost", "[::1]")  # the host names a server on this machine only answers to
KEPT_OUTCOMES = 256  # dialogue outcomes kept in memory, the latest first
WIDGETS = {"order": "yesno", "label": "yesno", "time": "number", "argument": "choice", "paraphrase": "text",
           "reading": "choice"}

log = logging.getLogger("dialoguestl.web")

Token = Annotated[str, StringConstraints(min_length=1, max_length=60)]
Word = Annotated[str, StringConstraints(min_length=1, max_length=60)]
Settings = Annotated[dict[Word, Word], Field(default_factory=dict, max_length=20)]


class Problem(Exception):
    """Bad input, said in one line for the person; ``status`` is the HTTP status and
    ``extra`` more fields of the reply (the open question, the session as it is now)."""

    def __init__(self, message: str, status: int = 422, **extra) -> None:
        super().__init__(message)
        self.status = status
        self.extra = extra


class Stale(Problem):
    """An answer to a question that is no longer the open one; carries the open one."""

    def __init__(self, message: str, question: dict | None) -> None:
        super().__init__(message, 409, question=question)


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Demo(Strict):
    actions: Annotated[list[Token], Field(max_length=MAX_STEPS)]
    positive: bool = True


class NewSession(Strict):
    sentence: Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=MAX_SENTENCE)]
    demos: Annotated[list[Demo], Field(min_length=1, max_length=MAX_DEMOS)]
    settings: Settings


class Answer(Strict):
    answer: Annotated[str, StringConstraints(max_length=MAX_SENTENCE)]
    question: int = Field(ge=1, le=10_000)  # the number of the question it answers, as the view gave it


class Step(Strict):
    settings: Settings
    actions: Annotated[list[Token], Field(max_length=MAX_STEPS)]
    key: Token | None = None
    action: Token | None = None

    @model_validator(mode="after")
    def one_of_key_and_action(self) -> Step:
        if (self.key is None) == (self.action is None):
            raise ValueError("give a key or an action, not both or neither")
        return self


class Trace(Strict):
    settings: Settings
    actions: Annotated[list[Token], Field(max_length=MAX_STEPS)]


class PolicyRequest(Strict):
    steps: int = Field(50_000, ge=1_000, le=200_000)
    seed: int = Field(0, ge=0, le=2**31 - 1)


class BodyLimit:
    """Refuses a request body past ``limit`` bytes before it is parsed: at the first read
    when its Content-Length says so, else as soon as the chunks read add up to more. The
    refusal is an HTTPException, so it is answered in the API's words."""

    def __init__(self, app: ASGIApp, limit: int) -> None:
        self.app = app
        self.limit = limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        declared = Headers(scope=scope).get("content-length", "")
        too_large = declared.isdigit() and int(declared) > self.limit
        received = 0

        async def limited() -> Message:
            nonlocal received
            if too_large:
                raise StarletteHTTPException(413)
            message = await receive()
            received += len(message.get("body", b""))
            if received > self.limit:
                raise StarletteHTTPException(413)
            return message

        await self.app(scope, limited, send)


class HeadAsGet:
    """Answers ``HEAD`` as ``GET`` without the body (RFC 9110), for every route: the API's
    routes declare GET only, and FastAPI does not add HEAD to them."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] != "HEAD":
            return await self.app(scope, receive, send)

        async def headers_only(message: Message) -> None:
            if message["type"] == "http.response.body":
                message = {**message, "body": b""}
            await send(message)

        await self.app({**scope, "method": "GET"}, receive, headers_only)


def default_db() -> Path:
    return Path.home() / ".local" / "share" / "dialoguestl" / "sessions.sqlite3"


def create_app(db: str | Path | None = None, domain: Domain | None = None, language=None,
               hosts: Sequence[str] = LOCAL_HOSTS) -> FastAPI:
    """The app over one domain (the paper's world unless given) and one SQLite file,
    answering requests addressed to ``hosts`` only (a page elsewhere that points its own
    host name at this machine, DNS rebinding, is refused)."""
    domain = domain or load_domain("paper")
    store = Store(db or default_db())
    trainer = Trainer(store, domain)
    outcomes: OrderedDict[tuple[int, str], Result | Question | Exception] = OrderedDict()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        app.state.language = language or language_for(domain)  # loads the models once, before the first request
        yield

    app = FastAPI(title="DialogueSTL", lifespan=lifespan)
    app.add_middleware(BodyLimit, limit=MAX_BODY)
    app.add_middleware(HeadAsGet)
    app.add_middleware(TrustedHostMiddleware, allowed_hosts=list(hosts))
    app.state.store, app.state.trainer, app.state.domain, app.state.outcomes = store, trainer, domain, outcomes
    static = resources.files("dialoguestl.web").joinpath("static")
    app.mount("/static", StaticFiles(directory=str(static)), name="static")

    @app.exception_handler(Problem)
    async def problem(_: Request, error: Problem):
        return JSONResponse({"error": str(error), **error.extra}, status_code=error.status)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, error: StarletteHTTPException):
        return JSONResponse({"error": _http_message(request, error)}, status_code=error.status_code,
                            headers=getattr(error, "headers", None))

    @app.exception_handler(RequestValidationError)
    async def invalid(_: Request, error: RequestValidationError):
        return JSONResponse({"error": _validation_message(error)}, status_code=422)

    @app.exception_handler(Exception)
    async def unexpected(_: Request, error: Exception):
        log.error("unexpected error", exc_info=error)
        return JSONResponse({"error": f"internal error ({type(error).__name__}); the server log has the details"},
                            status_code=500)

    # --- the page and the world --------------------------------------------------------

    @app.get("/", response_class=HTMLResponse)
    def page() -> str:
        return static.joinpath("index.html").read_text()

    @app.get("/api/world")
    def world() -> dict:
        return {"name": domain.name, "untimed": domain.untimed,
                "settings": {k: list(v) for k, v in domain.settings.items()},
                "start": domain.settings_of(domain.initial_state()),
                "actions": list(domain.actions), "keys": {k: list(v) for k, v in domain.keys.items()},
                "limits": {"sentence": MAX_SENTENCE, "steps": MAX_STEPS, "demos": MAX_DEMOS}}

    @app.post("/api/world/step")
    def step(body: Step) -> dict:
        trace = _replay(domain, body.actions, body.settings, "the demonstration")
        if len(body.actions) >= MAX_STEPS:
            raise Problem(f"a demonstration has at most {MAX_STEPS} steps")
        try:
            action = domain.resolve_key(trace[-1], body.key) if body.key else body.action
            state = domain.step(trace[-1], action)
        except DemoError as error:
            raise Problem(f"step {len(body.actions) + 1}: {error}") from None
        return {"actions": [*body.actions, action], "state": domain.describe(state)}

    @app.post("/api/world/picture")
    def picture(body: Trace) -> Response:
        trace = _replay(domain, body.actions, body.settings, "the demonstration")
        buffer = io.BytesIO()
        domain.picture(trace, current=True).save(buffer, format="PNG")  # the robot where it is now
        return Response(buffer.getvalue(), media_type="image/png")

    # --- sessions -----------------------------------------------------------------------

    @app.get("/api/sessions")
    def sessions(limit: Annotated[int, Query(ge=1, le=100)] = 50,
                 before: Annotated[int | None, Query(ge=1, le=MAX_ID)] = None) -> list[dict]:
        """The newest sessions first, ``limit`` of them, older than session ``before`` if given."""
        return store.list(limit, before)

    @app.post("/api/sessions", status_code=201)
    def create(body: NewSession) -> dict:
        settings = dict(body.settings)
        positives = [d.actions for d in body.demos if d.positive]
        if not positives:
            raise Problem("mark at least one demonstration as positive: a demonstration of the task done right")
        try:
            check_demos(domain, positives, [d.actions for d in body.demos if not d.positive], settings)
        except DomainError as error:
            raise Problem(f"start state: {error}") from None
        except DemoError as error:
            raise Problem(str(error)) from None
        stored = store.create(domain.name, body.sentence, settings, [d.model_dump() for d in body.demos])
        return _view(stored, _outcome(stored))

    @app.get("/api/sessions/{number}")
    def show(number: int) -> dict:
        stored = _session(number)
        return _view(stored, _outcome(stored))

    @app.post("/api/sessions/{number}/answers")
    def answer(number: int, body: Answer) -> dict:
        stored = _session(number)
        question = _outcome(stored)
        if not isinstance(question, Question):  # finished meanwhile (in another tab?): here is how it ended
            view = _view(stored, question)
            ended = (f"it is done: {view['result']['formula']}" if view["status"] == "done"
                     else f"it failed: {view['error']}")
            raise Problem(f"this session has no open question; {ended}", 409, session=view)
        open_number = len(stored.answers) + 1
        if body.question != open_number:
            raise Stale(f"question {body.question} is not the open one: the dialogue now asks question "
                        f"{open_number}, {question.text!r}", _question(question, open_number))
        try:
            value = parse_answer(question, body.answer)
        except AnswerError as error:
            raise Problem(f"{question.text} — {error}") from None
        # kept before anything else can go wrong, and only if nobody answered this question meanwhile
        if not store.add_answer(stored, {"kind": question.kind, "question": question.text, "answer": value}):
            current = _session(number)
            now = _outcome(current)
            raise Stale(f"question {open_number} was answered meanwhile (in another tab?)",
                        _question(now, len(current.answers) + 1) if isinstance(now, Question) else None)
        return _view(stored, _outcome(stored))

    @app.delete("/api/sessions/{number}/answers/{answer_number}")
    def take_back(number: int, answer_number: Annotated[int, FastAPIPath(ge=1, le=10_000)]) -> dict:
        stored = _session(number)
        if not stored.answers:
            raise Problem("this session has no answer to take back", 409)
        if answer_number != len(stored.answers):
            raise Problem(f"answer {answer_number} is not the last one: the session has {len(stored.answers)} "
                          f"answer(s) now (in another tab?)", 409)
        if not store.take_back(stored):
            raise Problem("the answers changed meanwhile (in another tab?); reload the session", 409)
        return _view(stored, _outcome(stored))

    @app.get("/api/sessions/{number}/export")
    def export(number: int) -> JSONResponse:
        stored = _session(number)
        policy = store.policy(number)
        data = {**stored.__dict__, "policy": policy.__dict__ if policy else None}
        return JSONResponse(data, headers={"Content-Disposition": f'attachment; filename="dialoguestl-{number}.json"'})

    # --- policies -----------------------------------------------------------------------

    @app.post("/api/sessions/{number}/policy", status_code=202)
    def learn(number: int, body: PolicyRequest) -> dict:
        stored = _session(number)
        outcome = _outcome(stored)
        if isinstance(outcome, Question):
            raise Problem("this session has no formula yet; answer its questions first", 409)
        if isinstance(outcome, Exception):
            raise Problem(f"this session found no formula ({outcome}); take back an answer, or edit the task and "
                          "start again", 409)
        _view(stored, outcome)  # its result stored
        try:
            trainer.start(number, stl.parse(stored.result["formula"]), stored.settings, body.steps, body.seed)
        except Busy as error:
            raise Problem(str(error), 409) from None
        return _policy(number)

    @app.get("/api/sessions/{number}/policy")
    def policy(number: int) -> dict:
        _session(number)
        found = _policy(number)
        if found is None:
            raise Problem(f"session {number} has no policy yet (POST /api/sessions/{number}/policy trains one)", 404)
        return found

    @app.delete("/api/sessions/{number}/policy")
    def cancel(number: int) -> dict:
        _session(number)
        if not trainer.cancel(number):
            raise Problem("no policy is training for this session", 409)
        return _policy(number)

    # --- the dialogue, replayed ---------------------------------------------------------

    def _session(number: int) -> StoredSession:
        stored = store.get(number) if 1 <= number <= MAX_ID else None
        if stored is None:
            raise Problem(f"there is no session {number}", 404)
        if stored.domain != domain.name:
            raise Problem(f"session {number} was made in the {stored.domain!r} world; this server runs "
                          f"{domain.name!r} (dialoguestl serve --world {stored.domain})", 409)
        return stored

    def _outcome(stored: StoredSession) -> Result | Question | Exception:
        """The dialogue replayed with the answers given: its result, the first open
        question, or why it cannot go on. A session changes only by its answers, so the
        outcome of each list of answers is computed once and kept (the latest few)."""
        key = (stored.id, json.dumps(stored.answers))
        if key in outcomes:
            outcomes.move_to_end(key)
            return outcomes[key]
        positives = [d["actions"] for d in stored.demos if d["positive"]]
        negatives = [d["actions"] for d in stored.demos if not d["positive"]]
        user = ReplayUser([(a["question"], a["answer"]) for a in stored.answers])
        try:
            outcome = Session(domain, stored.sentence, positives, user, negatives, stored.settings,
                              app.state.language).run()
        except Unanswered as open_question:
            outcome = open_question.question
        except (SessionError, AnswerError, DemoError, DomainError, InputError) as error:
            outcome = error
        except Exception as error:  # a defect; the session must still open, so that an answer can be taken back
            log.error("replaying session %s failed", stored.id, exc_info=error)
            outcome = SessionError(f"internal error ({type(error).__name__}) while replaying the answers; "
                                   "the server log has the details")
        outcomes[key] = outcome
        while len(outcomes) > KEPT_OUTCOMES:
            outcomes.popitem(last=False)
        return outcome

    def _view(stored: StoredSession, outcome: Result | Question | Exception) -> dict:
        """What the page shows; the session's status and result are stored when they change."""
        before = (stored.status, stored.result, stored.error)
        if isinstance(outcome, Question):
            stored.status, stored.result, stored.error = "asking", None, None
        elif isinstance(outcome, Exception):
            stored.status, stored.result, stored.error = "failed", None, str(outcome)
        else:
            stored.status, stored.result, stored.error = "done", _result(domain, stored, outcome), None
        if (stored.status, stored.result, stored.error) != before:
            store.save_outcome(stored)
        return {
            "id": stored.id, "created": stored.created, "sentence": stored.sentence, "settings": stored.settings,
            "demos": stored.demos, "status": stored.status, "error": stored.error,
            "exchanges": [{**a, "answer": _shown(a["answer"])} for a in stored.answers],
            "question": _question(outcome, len(stored.answers) + 1) if isinstance(outcome, Question) else None,
            "result": stored.result, "policy": _policy(stored.id),
        }

    def _policy(number: int) -> dict | None:
        policy = store.policy(number)
        if policy is None:
            return None
        return {"status": policy.status, "steps": policy.steps, "done_steps": policy.done_steps,
                "phase": policy.phase, "result": policy.result, "error": policy.error}

    return app


def _replay(domain: Domain, actions: list[str], settings: dict, what: str) -> list:
    try:
        return domain.replay(actions, settings)
    except DomainError as error:
        raise Problem(f"start state: {error}") from None
    except DemoError as error:
        raise Problem(f"{what}: {error}") from None


def _question(question: Question, number: int) -> dict:
    return {
        "number": number, "kind": question.kind, "text": question.text, "widget": WIDGETS[question.kind],
        "choices": [{"value": str(v), "label": name} for v, name in zip(question.choices, question.choice_names)],
        "demo": list(question.demo) if question.kind == "label" else None,
    }


def _shown(answer) -> str:
    if isinstance(answer, bool):
        return "yes" if answer else "no"
    return str(answer)


def _result(domain: Domain, stored: StoredSession, result) -> dict:
    """The formula, its English, what was ruled out, and each atom's robustness over time
    on each demonstration."""
    formula = result.formula
    demos = []
    for demo in stored.demos:
        trace = domain.replay(demo["actions"], stored.settings)
        signals = domain.signals(trace, formula)
        rho = stl.robustness(formula, signals)
        demos.append({
            "positive": demo["positive"], "satisfied": bool(stl.satisfies(formula, signals)),
            "robustness": _finite(float(rho[0])),
            "series": {atom: [_finite(float(v)) for v in values] for atom, values in signals.items()},
        })
    phrases = domain.phrases(formula)
    return {
        "formula": str(formula), "english": result.english, "enumerated": result.enumerated,
        "interactions": result.interactions, "seconds": round(result.seconds, 4),
        "ruled_out": [{"candidate": c, "by": why} for c, why in result.ruled_out],
        "notes": result.notes,
        "atoms": [{"atom": str(a), "english": phrases[str(a)].holds if str(a) in phrases else str(a)}
                  for a in stl.atoms(formula)],
        "demos": demos,
    }


def _finite(value: float) -> float | None:
    return value if np.isfinite(value) else None


def _http_message(request: Request, error: StarletteHTTPException) -> str:
    """Starlette's own refusals in the API's words."""
    where = f"{request.method} {request.url.path}"
    if error.status_code == 404:
        return f"there is nothing at {where}"
    if error.status_code == 405:
        allowed = ", ".join(sorted({method for route in request.app.routes if isinstance(route, APIRoute)
                                    and route.path_regex.match(request.url.path) for method in route.methods}))
        return f"{request.method} is not allowed on {request.url.path}" + (f" (allowed: {allowed})" if allowed else "")
    if error.status_code == 413:
        return f"the request body is larger than {MAX_BODY:,} bytes"
    if error.status_code == 400:
        cause = error.__cause__
        if isinstance(cause, UnicodeDecodeError):
            return f"the request body is not UTF-8 text (byte {cause.start})"
        if isinstance(cause, RecursionError):
            return "the request body nests too deeply to read"
        return "the request body cannot be read as JSON"
    return f"{where}: {error.detail}"


def _validation_message(error: RequestValidationError) -> str:
    """The first problem, as 'where: what' (``demos.0.actions: at most 500 steps``)."""
    first = error.errors()[0]
    where = ".".join(str(part) for part in first["loc"] if part != "body") or "the request"
    context = first.get("ctx") or {}
    if first["type"] == "string_too_long":
        return f"{where}: at most {context['max_length']} characters, not {len(first['input'])}"
    if first["type"] == "too_long":
        unit = {"actions": "steps", "demos": "demonstrations"}.get(str(first["loc"][-1]), "entries")
        return f"{where}: at most {context['max_length']} {unit}, not {context.get('actual_length')}"
    if first["type"] == "json_invalid":
        return f"the request body is not valid JSON ({context.get('error', 'unreadable')})"
    return f"{where}: {first['msg'][0].lower()}{first['msg'][1:]}"
