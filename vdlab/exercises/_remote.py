"""Checking across two processes: the student's function stays in the grading kernel,
the reference and the verdict stay with the judge.

Sealed grading (vdlab/grading/judge.py) runs every check in the grader's own process,
where vdlab's reference exists, and the student's notebook in a kernel where it does
not (vdlab/sandbox/seal.py). The checker needs to call the student's function hundreds
of times, at inputs it chooses as it goes (the term-by-term search for a mistake), so
the two talk over a Unix socket, one JSON line per message:

    kernel -> judge   {"check": name, "hidden": ..., "graded": ..., "function": info}
    judge  -> kernel  {"call": [args], "kwargs": {...}, "limit": s, "what": "Your ..."}
    kernel -> judge   {"result": value} | {"error": exception} | {"stopped": ...}
    ...               (as many calls as the check needs; a road the judge passes in is
                       called back: {"callback": k, "args": [...]} -> {"return": value})
    judge  -> kernel  {"verdict": {"passed": true, "message": "..."}}

Values cross as plain data (numbers, arrays, text, the type's name for anything else),
never pickled, so nothing the student's code sends can run in the judge. On the judge's
side the student's function is a ``Remote``: a callable with the student's signature,
name and module, so the checker's code runs unchanged.
"""

from __future__ import annotations

import builtins
import inspect
import json
import socket
from collections.abc import Callable

import numpy as np

from vdlab.sandbox import student_code
from vdlab.sandbox.timelimit import StudentCodeTimeout

__all__ = ["Channel", "Remote", "RemoteError", "ask", "decode", "encode", "function_info"]

MAX_ENTRIES = 100_000  # an array or list longer than this crosses as its type's name only
MAX_TEXT = 2000  # characters of a text value or an error message


class RemoteError(Exception):
    """An exception of the student's code whose type is not one of Python's built-ins."""


# --------------------------------------------------------------------------------------
# Values as plain data
# --------------------------------------------------------------------------------------


def encode(value: object, callbacks: dict | None = None) -> dict:
    """``value`` as JSON-able data; callables (the judge's roads) become callback numbers."""
    if value is Ellipsis:
        return {"ellipsis": True}
    if value is None:
        return {"none": True}
    if isinstance(value, bool | np.bool_):
        return {"bool": bool(value)}
    if isinstance(value, int | float | np.integer | np.floating):
        try:
            return {"float": float(value)}
        except OverflowError:
            return {"other": type(value).__name__, "repr": repr(value)[:200]}
    if isinstance(value, complex | np.complexfloating):
        return {"complex": [value.real, value.imag]}
    if isinstance(value, str):
        return {"str": value[:MAX_TEXT]}
    if isinstance(value, np.ndarray) and value.size <= MAX_ENTRIES:
        data = {"shape": list(value.shape), "readonly": not value.flags.writeable}
        if value.dtype.kind in "biuf":
            return {**data, "array": value.astype(float).ravel().tolist(), "kind": value.dtype.kind}
        if value.dtype.kind == "c":
            return {**data, "complex_array": [value.real.ravel().tolist(),
                                              value.imag.ravel().tolist()]}
        return {**data, "object_array": [encode(v, callbacks) for v in value.ravel()]}
    if isinstance(value, list | tuple) and len(value) <= MAX_ENTRIES:
        return {type(value).__name__ if type(value) in (list, tuple) else "list":
                [encode(v, callbacks) for v in value]}
    if callable(value) and callbacks is not None:
        number = len(callbacks)
        callbacks[number] = value
        return {"callback": number}
    return {"other": type(value).__name__, "repr": repr(value)[:200]}


def _opaque(type_name: str, text: str) -> object:
    """A stand-in for a value of another type: its type's name and repr survive."""
    kind = type(type_name, (), {"__repr__": lambda self: text})
    return kind()


def decode(data: dict, callback: Callable | None = None) -> object:
    """The value ``encode`` described (``callback(k)`` makes callback number k callable)."""
    if "ellipsis" in data:
        return ...
    if "none" in data:
        return None
    if "bool" in data:
        return bool(data["bool"])
    if "float" in data:
        return float(data["float"])
    if "complex" in data:
        return complex(*data["complex"])
    if "str" in data:
        return str(data["str"])
    if "shape" in data:
        shape = tuple(int(n) for n in data["shape"])
        if "array" in data:
            kinds = {"b": bool, "i": int, "u": int, "f": float}
            array = np.array(data["array"], dtype=float).astype(kinds.get(data.get("kind"), float))
        elif "complex_array" in data:
            re, im = data["complex_array"]
            array = np.array(re, dtype=float) + 1j * np.array(im, dtype=float)
        else:
            array = np.empty(len(data["object_array"]), dtype=object)
            array[:] = [decode(v, callback) for v in data["object_array"]]
        array = array.reshape(shape)
        if data.get("readonly"):
            array.setflags(write=False)
        return array
    if "list" in data:
        return [decode(v, callback) for v in data["list"]]
    if "tuple" in data:
        return tuple(decode(v, callback) for v in data["tuple"])
    if "callback" in data and callback is not None:
        return callback(int(data["callback"]))
    return _opaque(str(data.get("other", "object")), str(data.get("repr", "")))


def _describe_error(error: BaseException) -> dict:
    return {"type": type(error).__name__, "text": str(error)[:MAX_TEXT],
            "name": getattr(error, "name", None) if isinstance(error, NameError) else None,
            "line": student_code.student_line(error)}


def _rebuilt_error(data: dict) -> BaseException:
    """An exception like the student's: the same built-in type and words, and the line."""
    kind = getattr(builtins, str(data.get("type")), None)
    error: BaseException
    try:
        if kind is NameError:
            error = NameError(data["text"], name=data.get("name"))
        elif isinstance(kind, type) and issubclass(kind, BaseException):
            error = kind(data["text"])
        else:
            raise TypeError
    except TypeError:  # (a type that wants other arguments, or not a built-in)
        error = type(str(data.get("type", "Error")), (RemoteError,), {})(data["text"])
    error.vdlab_line = data.get("line") or ""
    return error


# --------------------------------------------------------------------------------------
# The connection: one request at a time, newline-delimited JSON
# --------------------------------------------------------------------------------------


class Channel:
    """One side of a connection: send and receive one message (a JSON object) at a time."""

    def __init__(self, sock: socket.socket, timeout: float | None = None) -> None:
        self.sock = sock
        self.sock.settimeout(timeout)
        self.file = sock.makefile("rwb")

    def send(self, message: dict) -> None:
        self.file.write(json.dumps(message, allow_nan=True).encode() + b"\n")
        self.file.flush()

    def receive(self) -> dict:
        line = self.file.readline()
        if not line:
            raise ConnectionError("the other side closed the connection")
        message = json.loads(line)
        if not isinstance(message, dict):
            raise ConnectionError("a message that is not a JSON object")
        return message

    def close(self) -> None:
        for thing in (self.file, self.sock):
            try:
                thing.close()
            except OSError:
                pass


# --------------------------------------------------------------------------------------
# The judge's side: the student's function as a Remote
# --------------------------------------------------------------------------------------


def _signature(parameters: list | None) -> inspect.Signature:
    if parameters is None:  # the student's callable had no signature Python could read
        return inspect.Signature([
            inspect.Parameter("args", inspect.Parameter.VAR_POSITIONAL),
            inspect.Parameter("kwargs", inspect.Parameter.VAR_KEYWORD)])
    out = []
    for name, kind, has_default in parameters:
        default = None if has_default else inspect.Parameter.empty
        out.append(inspect.Parameter(str(name), inspect._ParameterKind(int(kind)),
                                     default=default))
    return inspect.Signature(out)


class Remote:
    """The student's function, which lives in the grading kernel, called from the judge.

    A call sends the inputs, waits for the result and gives it back (or raises an
    exception like the one the student's code raised); the student's code runs under the
    kernel's time limit (``limit``, ``what``). Name, module and signature are the
    student's, so the checker's messages read as for a local function.
    """

    def __init__(self, channel: Channel, info: dict, limit: float, slack: float,
                 target: str | None = None) -> None:
        self.channel, self.limit, self.slack, self.target = channel, limit, slack, target
        self.__name__ = self.__qualname__ = str(info.get("name") or "function")
        self.__module__ = str(info.get("module") or "")
        self.__signature__ = _signature(info.get("signature"))
        self.vdlab_placeholder = bool(info.get("placeholder"))
        self.what = f"Your {self.__name__}"
        # the student's upstream functions it calls by name (Exercise.rests_on), also there
        self.vdlab_upstream = {str(n): Remote(channel, {"name": n}, limit, slack, target=str(n))
                               for n in info.get("upstream", [])}

    def __call__(self, *args, **kwargs):
        return self.run(args, kwargs, self.limit, self.what)

    def run(self, args: tuple, kwargs: dict, limit: float, what: str):
        """One call in the kernel: its value, or what student_code.run_student raises."""
        callbacks: dict = {}
        self.channel.send({"target": self.target,
                           "call": [encode(a, callbacks) for a in args],
                           "kwargs": {k: encode(v, callbacks) for k, v in kwargs.items()},
                           "limit": max(limit, 0.0), "what": what})
        self.channel.sock.settimeout(max(limit, 0.0) + self.slack)
        try:
            while True:
                reply = self.channel.receive()
                if "callback" in reply:
                    self._call_back(callbacks, reply)
                    continue
                break
        except TimeoutError:
            raise student_code.StudentCodeError(
                f"{what} did not finish within its time limit of {limit:g} s.", what,
                StudentCodeTimeout(what, limit, limit + self.slack)) from None
        if "result" in reply:
            return decode(reply["result"])
        if "stopped" in reply:
            stop = reply["stopped"]
            original: BaseException = (
                StudentCodeTimeout(what, float(stop.get("limit", limit)),
                                   float(stop.get("elapsed", limit)))
                if stop.get("timeout") else _rebuilt_error(stop["error"]))
            raise student_code.StudentCodeError(str(stop.get("text", "")), what, original)
        raise _rebuilt_error(reply.get("error", {"type": "RemoteError", "text": "?"}))

    def _call_back(self, callbacks: dict, request: dict) -> None:
        """The student's code called a function the judge passed in (a road)."""
        try:
            function = callbacks[int(request["callback"])]
            value = function(*[decode(a) for a in request.get("args", [])])
            self.channel.send({"return": encode(value)})
        except Exception as error:  # the student's code gets it, as from a local call
            self.channel.send({"raise": f"{type(error).__name__}: {error}"[:MAX_TEXT]})


# --------------------------------------------------------------------------------------
# The kernel's side: ask the judge, and run the student's function when it calls
# --------------------------------------------------------------------------------------


def function_info(func: object, upstream: tuple[str, ...] = ()) -> dict:
    """What the judge may know of the student's function: name, module, signature, and
    the names of the student's upstream functions it calls (``upstream``)."""
    inner = getattr(func, "func", func)  # functools.partial: the function inside
    try:
        parameters = [[p.name, int(p.kind), p.default is not p.empty]
                      for p in inspect.signature(func).parameters.values()]
    except (TypeError, ValueError):
        parameters = None
    return {"name": getattr(func, "__name__", type(func).__name__),
            "module": getattr(inner, "__module__", "") or "",
            "signature": parameters, "placeholder": student_code.has_placeholder(func),
            "upstream": list(upstream)}


def _proxy(channel: Channel, number: int) -> Callable:
    def judges_function(*args):
        channel.send({"callback": number, "args": [encode(a) for a in args]})
        reply = channel.receive()
        if "raise" in reply:
            raise RuntimeError(reply["raise"])
        return decode(reply["return"])
    return judges_function


def _serve_call(channel: Channel, func: Callable, request: dict) -> dict:
    args = [decode(a, lambda k: _proxy(channel, k)) for a in request.get("call", [])]
    kwargs = {k: decode(v, lambda k: _proxy(channel, k))
              for k, v in request.get("kwargs", {}).items()}
    what = str(request.get("what", "Your function"))
    try:
        value = student_code.run_student(func, *args, limit=float(request["limit"]),
                                         what=what, **kwargs)
    except student_code.StudentCodeError as error:
        original = error.original
        timeout = isinstance(original, StudentCodeTimeout) and original.what == what
        return {"stopped": {"text": str(error)[:MAX_TEXT], "timeout": timeout,
                            "limit": getattr(original, "limit", None),
                            "elapsed": getattr(original, "elapsed", None),
                            "error": _describe_error(original)}}
    except Exception as error:
        return {"error": _describe_error(error)}
    return {"result": encode(value)}


def ask(address: str, request: dict, func: object = None,
        upstream: dict[str, Callable] | None = None) -> dict:
    """Send one request to the judge at ``address``; run ``func`` (or the upstream
    function the call names) whenever the judge calls; the judge's verdict at the end:
    {"passed": bool, "message": str}."""
    upstream = upstream or {}
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
        sock.connect(address)
        channel = Channel(sock)
        try:
            channel.send(request)
            while True:
                message = channel.receive()
                if "verdict" in message:
                    return message["verdict"]
                target = upstream.get(message["target"]) if message.get("target") else func
                channel.send(_serve_call(channel, target, message) if callable(target) else
                             {"error": {"type": "TypeError", "text": "not callable"}})
        finally:
            channel.close()
