"""The REST server and web page (FastAPI). Importing this needs the ``server`` extra
(fastapi, uvicorn, python-multipart); the rest of the package does not."""

from .app import MAX_BODY_BYTES, MAX_PLAN_COMMANDS, SHUTDOWN_S, ServerConfig, create_app
from ..service import ModelWorker

__all__ = ["create_app", "ServerConfig", "ModelWorker", "MAX_BODY_BYTES", "MAX_PLAN_COMMANDS", "SHUTDOWN_S"]
