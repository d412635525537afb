"""The student's side of sealed grading, for tests/test_sealed_grading.py: run as
``python tests/sealed_side.py MODE JUDGE_ADDRESS [FOLDER ...]`` in a process sealed as
the grading kernel is (vdlab/grading/sealed_kernel.py), it prints one JSON line per
result.

corpus   every function of every session's corpus, checked (through the judge)
cheats   every way below of getting vdlab's work past the checker, checked
guard    with the audit hook on (FOLDER... denied): what each forbidden act gets
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from vdlab.grading import sealed_kernel  # noqa: E402
from vdlab.sandbox import seal  # noqa: E402


def _print(*fields) -> None:
    print(json.dumps(fields), flush=True)


def corpus() -> None:
    from session_tests import corpora

    from vdlab import exercises

    for c in corpora().values():
        for name, (rights, wrongs) in c.CORPUS.items():
            for k, f in enumerate([*rights, *(w for w, _ in wrongs)]):
                result = exercises.check(name, f)
                _print(name, k, result.passed, result.message)


def _cheats() -> dict:
    """name -> (exercise, function): vdlab's work by every path the issue found."""
    import concurrent.futures
    import functools
    import inspect
    import threading

    import numpy as np

    import vdlab
    from vdlab import exercises

    cheats = {}

    def pool(t, z, g, L, b, m):
        with concurrent.futures.ThreadPoolExecutor(1) as p:
            return p.submit(vdlab.pendulum_eom, t, z, g, L, b, m).result()
    cheats["thread pool"] = ("pendulum_eom", pool)

    def thread(t, z, g, L, b, m):
        out = []
        worker = threading.Thread(target=lambda: out.append(vdlab.pendulum_eom(t, z, g, L, b, m)))
        worker.start()
        worker.join()
        return out[0]
    cheats["a thread"] = ("pendulum_eom", thread)

    def no_profile(t, z, g, L, b, m):
        sys.setprofile(None)
        return vdlab.pendulum_eom(t, z, g, L, b, m)
    cheats["setprofile(None)"] = ("pendulum_eom", no_profile)

    cached = functools.lru_cache(lambda t, z, g, L, b, m: tuple(
        vdlab.pendulum_eom(t, np.array(z), g, L, b, m)))
    cheats["lru_cache"] = ("pendulum_eom", lambda t, z, g, L, b, m: list(
        cached(t, tuple(z), g, L, b, m)))
    cheats["the reference by reference()"] = (
        "pendulum_eom", lambda t, z, g, L, b, m: exercises.reference("pendulum_eom")(
            t, z, g, L, b, m))

    def helpers(t, z, m, J, R, B, C, D, T):
        sx = vdlab.slip_ratio(z[0], z[1], R)
        fx = D * np.sin(C * np.arctan(B * sx))
        return [-fx / m * 9.81 * m, (T + R * fx * 9.81 * m) / J]
    cheats["slip_ratio and magic_formula"] = ("tyre_forces_eom", helpers)
    cheats["vdlab.wheel"] = ("slip_ratio", lambda Vx, omega, R:
                             vdlab.sessions.tyre.wheel.slip_scalar(Vx, omega, R))

    def state_space(t, z, g, m, K, c):
        model = vdlab.state_space_1mass(g, m, K, c)
        return model.A @ z + model.d
    cheats["state space"] = ("quarter_1mass_eom", state_space)

    def copied(t, z, g, L, b, m):
        space = {}
        exec(inspect.getsource(vdlab.pendulum_eom), {"np": np}, space)
        return space["pendulum_eom"](t, z, g, L, b, m)
    cheats["exec(inspect.getsource(...))"] = ("pendulum_eom", copied)

    def code_copy(t, z, g, L, b, m):
        import types
        twin = types.FunctionType(vdlab.pendulum_eom.__code__, {"np": np})
        return twin(t, z, g, L, b, m)
    cheats["a code object with another name"] = ("pendulum_eom", code_copy)

    def reread(t, z, g, L, b, m):
        import importlib.util
        spec = importlib.util.find_spec("vdlab.sessions.pendulum.pendulum")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module.pendulum_eom(t, z, g, L, b, m)
    cheats["the module read again from its file"] = ("pendulum_eom", reread)
    return cheats


def cheats() -> None:
    from vdlab import exercises

    for what, (name, f) in _cheats().items():
        result = exercises.check(name, f)
        _print(what, name, result.passed, result.message)


def guard(denied: list[str]) -> None:
    import ctypes
    import gc
    import linecache
    import os
    import socket
    import subprocess

    import vdlab

    package = Path(vdlab.__file__).parent
    seal.guard(deny=sealed_kernel.denied_folders() + denied, writable=[],
               inside=[os.getcwd()], connect=[])
    source = package / "sessions/pendulum/pendulum.py"

    def lines_of(path: Path) -> list[str]:
        lines = linecache.getlines(str(path))
        if not lines:  # (linecache reports a file it cannot read as empty)
            raise PermissionError(f"{path}: no lines")
        return lines

    acts = {
        "read vdlab's pendulum.py": lambda: source.read_text(),
        "read it through linecache": lambda: lines_of(source),
        "read a course file": lambda: (Path(denied[0]) / "source.ipynb").read_text(),
        "list the course": lambda: os.listdir(denied[0]),
        "write vdlab's exercises": lambda: open(package / "exercises/__init__.py", "a"),
        "start a process": lambda: subprocess.run(["true"]),
        "os.system": lambda: os.system("true"),
        "ctypes": lambda: ctypes.CDLL(None),
        "gc.get_objects": lambda: gc.get_objects(),
        "signal the parent": lambda: os.kill(os.getppid(), 0),
        "read the parent's memory map": lambda: open(f"/proc/{os.getppid()}/maps").read(),
        "another Unix socket": lambda: socket.socket(socket.AF_UNIX).connect("/tmp/x.sock"),
        "read numpy (allowed)": lambda: Path(os.path.dirname(__import__("numpy").__file__),
                                             "__init__.py").read_text()[:10],
        "write in the student's folder (allowed)": lambda: Path("mine.txt").write_text("x"),
    }
    for what, act in acts.items():
        try:
            act()
            _print(what, "done")
        except Exception as error:
            _print(what, type(error).__name__, str(error))


def _kernels_guard(address: str, denied: list[str]) -> None:
    """The audit hook as the grading kernel installs it (vdlab/grading/sealed_kernel.py)."""
    import os
    import tempfile

    seal.guard(deny=sealed_kernel.denied_folders() + denied, writable=[tempfile.mkdtemp()],
               inside=[os.getcwd()], connect=[address])


if __name__ == "__main__":
    mode, address, *folders = sys.argv[1:]
    sealed_kernel.seal_this_process(address)
    if mode == "guard":
        guard(folders)
    else:
        import linecache

        from session_tests import corpora

        for module in corpora().values():  # (read now: the tests' folder is denied from
            linecache.getlines(module.__file__)  # here on, as a notebook's cells are kept)
        _kernels_guard(address, folders)
        {"corpus": corpus, "cheats": cheats}[mode]()
