"""A remote model behind the OpenAI chat-completions protocol: vLLM, llama.cpp server, Ollama,
TGI, or another rosgpt-local serve. The guarantee stays on this side.

    from rosgpt_local import Translator
    from rosgpt_local.backends.openai_backend import OpenAIBackend
    tr = Translator(backend=OpenAIBackend("http://gpu-host:8000/v1", api_model="SmolLM2-135M-Instruct"))

Each clause is sent as the same chat messages the local path builds, with the compiled decode
schema as ``response_format`` json_schema (every server above turns it into its own grammar);
the reply then goes through the Translator's own parsing, grounding, conversion and wire
validation, exactly as a local reply does. So a server that ignores the schema cannot put an
action outside the ontology into a command list: its reply fails to parse and the request is a
ModelError naming the server, never a command.

The schema goes as ``{"type": "json_schema", ...}`` (vLLM, llama.cpp's llama-server, Ollama, TGI,
rosgpt-local); a server that refuses that form naming ``response_format`` gets llama-cpp-python's
``{"type": "json_object", "schema": ...}`` instead, once, and keeps it.

Requests time out (``timeout_s``); 429, 502, 503 and 504 and dropped connections are retried
``retries`` times with exponential backoff (honouring Retry-After up to ``MAX_WAIT_S``); other
errors are one ModelError with the server's own message. Standard library only (urllib): one
more dependency is not worth a keep-alive connection for a ~100-byte reply.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import json
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field

from ..errors import InputError, ModelError
from ..registry import PORTABLE_KEYS, registry_translator
from .generation import Generation

__all__ = ["OpenAIBackend", "RemoteSpec"]

RETRY_STATUSES = (429, 502, 503, 504)
MAX_WAIT_S = 10.0


@dataclass
class RemoteSpec:
    """What the Translator and the server read of a model (registry.ModelSpec's duck type)."""

    name: str
    base_url: str
    translator: dict = field(default_factory=dict)  # Translator defaults; none: the base model's
    max_new_tokens: int = 192


class OpenAIBackend:
    """A backend that asks an OpenAI-compatible server, sending our prompt and the decode schema."""

    def __init__(
        self,
        base_url: str,
        api_model: str | None = None,
        *,
        api_key: str | None = None,
        timeout_s: float = 30.0,
        retries: int = 3,
        backoff_s: float = 0.5,
        max_new_tokens: int = 192,
    ):
        if not base_url.startswith(("http://", "https://")):
            raise InputError(f"--base-url must be an http(s) URL such as http://127.0.0.1:5000/v1, got {base_url!r}")
        if timeout_s <= 0 or retries < 0:
            raise InputError(f"timeout must be > 0 and retries >= 0, got {timeout_s} and {retries}")
        self.base_url = base_url.rstrip("/")
        self.api_key, self.timeout_s, self.retries, self.backoff_s = api_key, timeout_s, retries, backoff_s
        self.requests = self.retried = 0  # HTTP requests made, and how many of them were retries
        self._schema_style = "json_schema"  # or "json_object" + schema, for llama-cpp-python's server
        t0 = time.perf_counter()
        model, settings = self._discover(api_model)
        self.spec = RemoteSpec(model, self.base_url, settings, max_new_tokens)
        self.load_seconds = time.perf_counter() - t0

    # -- the backend interface (backends/base.py) -------------------------------------------
    def split_prompt(self, messages: list[dict]) -> tuple[list[dict], list]:
        return messages, []  # no token ids here: the server renders its own chat template

    def compile_constraint(self, schema_json: str) -> dict:
        return {
            "type": "json_schema",
            "json_schema": {"name": "rosgpt_steps", "strict": True, "schema": json.loads(schema_json)},
        }

    def generate(self, prefix: list[dict], suffix: list, constraint: dict | None = None) -> Generation:
        body = {
            "model": self.spec.name,
            "messages": prefix + list(suffix),
            "temperature": 0,
            "max_tokens": self.spec.max_new_tokens,
            "stream": False,
        }
        if constraint is not None:
            body["response_format"] = self._format(constraint)
        try:
            reply = self._call("POST", "/chat/completions", body)
        except _ServerSaid as e:
            # llama-cpp-python's server knows only {"type": "json_object", "schema": ...} (its own
            # extension, which it turns into the same grammar); switch once, and remember.
            if constraint is None or self._schema_style != "json_schema" or "response_format" not in e.said:
                raise
            self._schema_style = "json_object"
            body["response_format"] = self._format(constraint)
            reply = self._call("POST", "/chat/completions", body)
        try:
            choice = reply["choices"][0]
            text = choice["message"]["content"] or ""
        except (KeyError, IndexError, TypeError):
            raise ModelError(f"{self.base_url}: the reply is not a chat completion: {str(reply)[:200]}") from None
        if constraint is not None:
            try:
                json.loads(text)
            except json.JSONDecodeError:
                raise ModelError(
                    f"{self.base_url} ignored the response_format json schema: its reply "
                    f"{text[:120]!r} is not JSON, so no command is returned"
                ) from None
        usage = reply.get("usage") or {}
        return Generation(
            text,
            [],
            int(usage.get("prompt_tokens") or 0),
            choice.get("finish_reason") == "stop",
            counted=int(usage.get("completion_tokens") or 0),
        )

    def _format(self, constraint: dict) -> dict:
        if self._schema_style == "json_object":
            return {"type": "json_object", "schema": constraint["json_schema"]["schema"]}
        return constraint

    # -- HTTP ------------------------------------------------------------------------------------
    def _discover(self, api_model: str | None) -> tuple[str, dict]:
        """The model name (``api_model``, else the server's first) and the Translator settings to
        prompt, split and ground with: those another rosgpt-local serves its model with (its
        /v1/models lists them), else those of the registry model of that name (models/*.yaml: a
        vLLM host serving the tuned weights as ``smollm2-135m-rosgpt``), else the defaults."""
        try:
            data = self._call("GET", "/models", None).get("data") or []
        except ModelError:
            if api_model is None:
                raise
            data = []  # a server without /models: the name given is enough
        if not isinstance(data, list):
            data = []
        entries = [d for d in data if isinstance(d, dict) and d.get("id")]
        entry = next((d for d in entries if d["id"] == api_model), None) if api_model else next(iter(entries), None)
        if api_model:
            name = api_model
        elif entry is None:
            raise ModelError(f"{self.base_url}/models lists no model; give --api-model NAME")
        else:
            name = str(entry["id"])
        theirs = ((entry or {}).get("rosgpt_local") or {}).get("translator")
        if theirs is None:  # vLLM, llama.cpp...: a model served under a registry name gets its settings
            theirs = registry_translator(name) or {}
        return name, {k: v for k, v in theirs.items() if k in PORTABLE_KEYS}  # the server routes languages itself

    def _call(self, method: str, path: str, body: dict | None) -> dict:
        url = self.base_url + path
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        data = None if body is None else json.dumps(body, allow_nan=False).encode()
        last = ""
        for attempt in range(self.retries + 1):
            if attempt:
                self.retried += 1
            self.requests += 1
            wait = self.backoff_s * 2**attempt
            try:
                req = urllib.request.Request(url, data=data, headers=headers, method=method)
                with urllib.request.urlopen(req, timeout=self.timeout_s) as r:
                    raw = r.read()
                try:
                    return json.loads(raw)
                except (json.JSONDecodeError, UnicodeDecodeError):
                    raise ModelError(f"{url}: the server answered something that is not JSON: {raw[:120]!r}") from None
            except urllib.error.HTTPError as e:
                msg = _server_message(e)
                if e.code not in RETRY_STATUSES:
                    raise _ServerSaid(f"{url}: HTTP {e.code}: {msg}", msg) from None
                last = f"HTTP {e.code}: {msg}"
                wait = _retry_after(e, wait)
            except (urllib.error.URLError, ConnectionError, TimeoutError, OSError) as e:
                reason = getattr(e, "reason", e)
                last = f"cannot reach the server ({reason})"
            if attempt < self.retries:
                time.sleep(min(wait, MAX_WAIT_S))
        raise ModelError(f"{url}: {last}, after {self.retries + 1} tries; is the server running at {self.base_url}?")


class _ServerSaid(ModelError):
    """The server refused the request (a status that is not worth retrying); ``said`` is its message."""

    def __init__(self, message: str, said: str):
        super().__init__(message)
        self.said = said


def _server_message(e: urllib.error.HTTPError) -> str:
    try:
        body = json.loads(e.read())
    except Exception:  # noqa: BLE001 - a body that is not JSON: the reason phrase says enough
        return str(e.reason)
    if isinstance(body, dict):
        err = body.get("error")
        if isinstance(err, dict) and err.get("message"):
            return str(err["message"])
        if isinstance(err, str):
            return err
        if body.get("detail"):
            return str(body["detail"])
    return str(body)[:200]


def _retry_after(e: urllib.error.HTTPError, default: float) -> float:
    try:
        return max(0.0, float(e.headers.get("Retry-After", default)))
    except (TypeError, ValueError):
        return default


if TYPE_CHECKING:  # mypy holds it to the engine contract (backends/base.py)
    from .base import Backend

    _contract: type[Backend] = OpenAIBackend
