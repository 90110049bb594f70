"""The web app: FastAPI over the dialogue and the policy learner, sessions in SQLite."""

from dialoguestl.web.app import create_app

__all__ = ["create_app"]
