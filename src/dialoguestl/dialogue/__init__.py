"""Questions, users (terminal, scripted, oracle) and the session loop."""

from dialoguestl.dialogue.questions import Exchange, Question
from dialoguestl.dialogue.session import Result, Session, SessionError
from dialoguestl.dialogue.users import AnswerError, OracleUser, ScriptedUser, TerminalUser, User, parse_answer

__all__ = [
    "AnswerError", "Exchange", "OracleUser", "Question", "Result", "ScriptedUser", "Session", "SessionError",
    "TerminalUser", "User", "parse_answer",
]
