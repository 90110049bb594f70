"""Questions, users (terminal, scripted, oracle, web replay) and the session loop."""

from dialoguestl.dialogue.questions import Exchange, Question
from dialoguestl.dialogue.session import Result, Session, SessionError
from dialoguestl.dialogue.users import (
    AnswerError,
    OracleUser,
    ReplayUser,
    ScriptedUser,
    TerminalUser,
    Unanswered,
    User,
    parse_answer,
)

__all__ = [
    "AnswerError", "Exchange", "OracleUser", "Question", "ReplayUser", "Result", "ScriptedUser", "Session",
    "SessionError", "TerminalUser", "Unanswered", "User", "parse_answer",
]
