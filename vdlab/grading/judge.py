"""The judge of sealed grading: every check of one student's run, done outside their kernel.

While nbgrader runs a submission, the student's kernel is sealed (vdlab/sandbox/seal.py,
vdlab/grading/sealed_kernel.py): vdlab's references and ready-made answers do not exist
in it, and its ``check``, ``check_answer`` and ``use_or_reference`` ask this judge over
a Unix socket instead (vdlab/exercises/_remote.py). The judge runs in the grader's own
process, where the references are; it calls the student's function in the kernel when
the checker needs a value, and keeps each grade cell's verdict (the ``graded=`` id the
grade cell's hidden test passes) where the student's code cannot reach it. The points
come from these verdicts, not from what the kernel's cells asserted: a patched
``check`` or a cleared record in the kernel changes nothing here.

The hidden tests' samples come from a seed drawn afresh for every run, so they cannot
be worked out from the released notebook.
"""

from __future__ import annotations

import os
import secrets
import socket
import threading
from pathlib import Path

from vdlab import exercises
from vdlab.exercises import program
from vdlab.exercises._remote import Channel, Remote, decode

__all__ = ["Judge"]

SLACK = 10.0  # [s] the judge waits this much past the student's time limit for a reply


class Judge:
    """A judge listening at ``address`` (a socket in ``directory``) until ``stop()``.

    ``verdicts`` maps each grade cell's id to {"passed": bool, "message": str}: the last
    verdict a check that named that grade cell got.
    """

    def __init__(self, directory: Path) -> None:
        self.address = str(Path(directory) / "judge.sock")
        self.verdicts: dict[str, dict] = {}
        self.requests = 0
        self.failure = ""  # why the sealed kernel could not start, if it could not
        exercises.use_hidden_seed(secrets.randbelow(2**31))
        self._server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._server.bind(self.address)
        os.chmod(self.address, 0o600)
        self._server.listen(8)
        self._stopped = threading.Event()
        self._thread = threading.Thread(target=self._serve, name="vdlab judge", daemon=True)

    def start(self) -> Judge:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stopped.set()
        try:  # wake the accept() up
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
                s.connect(self.address)
        except OSError:
            pass
        self._thread.join(timeout=30)
        self._server.close()

    def __enter__(self) -> Judge:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    def _serve(self) -> None:
        while not self._stopped.is_set():
            try:
                connection, _ = self._server.accept()
            except OSError:
                return
            if self._stopped.is_set():
                connection.close()
                return
            channel = Channel(connection, timeout=60)
            try:
                self._handle(channel)
            except Exception:  # a broken or hostile connection: that request gets no verdict
                pass
            finally:
                channel.close()

    def _handle(self, channel: Channel) -> None:
        request = channel.receive()
        self.requests += 1
        verdict = judge(request, channel)
        channel.send({"verdict": verdict})  # (a kernel interrupted meanwhile: no verdict)
        graded = request.get("graded")
        if isinstance(graded, str):
            self.verdicts[graded] = verdict


def judge(request: dict, channel: Channel) -> dict:
    """The verdict on one request of the student's kernel, worked out here."""
    try:
        if "answer" in request:
            values = [decode(v) for v in request.get("values", [])]
            result = exercises.check_answer(str(request["answer"]), *values)
        elif "program" in request:
            passed, message = program.judge(program.PROGRAMS[str(request["program"])],
                                            dict(request["description"]))
            return {"passed": bool(passed), "message": str(message)}
        else:
            name = str(request["check"])
            if "function" in request:
                student = Remote(channel, request["function"], exercises.TIME_LIMIT, SLACK)
            else:
                student = decode(request.get("thing", {"none": True}))
            result = exercises.check(name, student, hidden=bool(request.get("hidden")))
            if request.get("use"):
                exercises.note_use(name, result, student)
    except (ValueError, KeyError, TypeError) as error:  # an unknown name, a malformed request
        return {"passed": False, "message": str(error)}
    return {"passed": bool(result.passed), "message": str(result.message)}
