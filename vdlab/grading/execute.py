"""How a submission's cells run when graded: nbgrader's Execute, with outputs kept to a
size that can be graded, and a kernel that a cell will not give back replaced.

A huge output (a 270 MB line, a figure of many megabytes) is kept in memory by
nbclient, written into the graded notebook and rendered into the feedback page,
which can take longer than the submission's limit. Here each cell keeps at most
``MAX_TEXT`` characters of text and ``MAX_DATA`` characters of each rich output
(a PNG's base64), as the output arrives; the rest is replaced by a note.
(nbgrader's LimitOutput, which still runs after this, cuts lines, not characters,
and only once the whole output has been received.)

A cell that outlives its time limit is interrupted (nbclient). Most cells stop there,
with a KeyboardInterrupt, and the kernel goes on with the next cell. A loop that catches
the interrupt (``except KeyboardInterrupt: pass``, ``except BaseException``) does not:
without more, nbclient gives up on the whole notebook and the student loses every point.
So when a cell is still running ``interrupt_grace`` seconds after its interrupt, its
kernel is killed (its manager's ``shutdown_kernel(now=True)``: SIGKILL to the kernel's
process group), the cell gets an error output that says why (``STOPPED``), a fresh kernel
(a new manager and client, same kernel spec) runs again every cell above it (their
outputs stay those of the first run; the run again only rebuilds the names), and grading
goes on after it. A cell that holds a kernel is never run again. After
``max_fresh_kernels`` such kernels, the cells left are marked not run (``NOT_RUN``).
(Restarting the old kernel and client from nbclient's timeout handler instead hung in
``wait_for_ready`` about 4 runs of 5.)

autograde's configuration puts ``GuardedExecute`` where nbgrader's list of
autograde preprocessors has ``Execute`` (one_student.py).
"""

# vdlab extra: grading
from __future__ import annotations

import asyncio
import copy
from time import monotonic

from jupyter_core.utils import ensure_async, run_sync
from nbclient.exceptions import CellExecutionComplete
from nbformat import NotebookNode
from nbgrader.preprocessors import Execute
from traitlets import Float, Integer

MAX_TEXT = 100_000  # [characters] of printed text kept per cell (about 1500 lines)
MAX_DATA = 2_000_000  # [characters] of one rich output (a PNG of about 1.5 MB)
INTERRUPT_GRACE = 5.0  # [s] a cell may go on after its interrupt before its kernel is killed
MAX_FRESH_KERNELS = 3  # kernels started after the first, one per cell that held one

TRUNCATED = "\n... [vdlab.grading: output truncated after {:,} characters] ...\n"
# the words after "CellTimeoutError: " (one_student.error_text passes them on as they are)
STOPPED = ("the cell was stopped at the per-cell time limit (it kept running after the "
           "interrupt: a bare 'except:', 'except BaseException' or 'except "
           "KeyboardInterrupt' in a loop catches the interrupt, and a long computation in "
           "compiled code does not look for it).")
FRESH = " A fresh kernel ran the cells above again; the cells below were graded in it."
NO_FRESH = " No fresh kernel is left for this notebook: the cells below were not run."
NOT_RUN = ("not run: {count} cells above kept running after the interrupt at the per-cell "
           "time limit (cells {cells}, counted from 1 at the top), and grading starts at "
           "most {fresh} fresh kernels for one notebook.")


class KernelHeld(Exception):
    """A cell was still running ``interrupt_grace`` seconds after its interrupt."""


def _error(text: str) -> NotebookNode:
    return NotebookNode(output_type="error", ename="CellTimeoutError", evalue=text,
                        traceback=[f"CellTimeoutError: {text}"])


class GuardedExecute(Execute):
    """nbgrader's Execute that keeps each cell's output to a size that can be graded, and
    replaces a kernel that a cell still holds after its interrupt."""

    max_text = Integer(MAX_TEXT, help="characters of text output kept per cell").tag(
        config=True)
    max_data = Integer(MAX_DATA, help="characters kept of one rich output").tag(config=True)
    interrupt_grace = Float(INTERRUPT_GRACE, help="seconds a cell may run on after its "
                            "interrupt before its kernel is killed").tag(config=True)
    max_fresh_kernels = Integer(MAX_FRESH_KERNELS, help="fresh kernels one notebook may "
                                "start, one per cell that held a kernel").tag(config=True)

    held: tuple[int, ...] = ()  # the cells (indices) that held a kernel, in order
    _kernel_kwargs: dict = {}  # what nbconvert started the first kernel with
    _finished = False  # whether the running cell has ended (its kernel is idle again)

    def preprocess(self, nb: NotebookNode, resources: dict | None = None,
                   km=None) -> tuple[NotebookNode, dict]:
        self.held = ()  # (per notebook)
        return super().preprocess(nb, resources, km)

    # -- a huge output -----------------------------------------------------------------
    def output(self, outs: list[NotebookNode], msg: dict, display_id: str | None,
               cell_index: int) -> NotebookNode | None:
        out = super().output(outs, msg, display_id, cell_index)
        if out is None:
            return out
        if out.output_type == "stream":
            kept = sum(len(o.text) for o in outs[:-1] if o.output_type == "stream")
            room = self.max_text - kept
            if room <= 0:  # the note is already there
                outs.pop()
                return None
            if len(out.text) > room:
                out.text = out.text[:room] + TRUNCATED.format(self.max_text)
        elif "data" in out:
            for kind, value in list(out.data.items()):
                size = len(value) if isinstance(value, str) else len(str(value))
                if size > self.max_data:
                    del out.data[kind]
                    out.data["text/plain"] = (f"[vdlab.grading: an output of {kind}, {size:,} "
                                              f"characters, over the {self.max_data:,} kept]")
        return out

    # -- a cell that holds the kernel after its interrupt --------------------------------
    def preprocess_cell(self, cell: NotebookNode, resources: dict,
                        index: int) -> tuple[NotebookNode, dict]:
        if len(self.held) > self.max_fresh_kernels:  # no kernel left to run it in
            if cell.cell_type == "code" and cell.source.strip():
                cell.outputs = [_error(NOT_RUN.format(
                    count=len(self.held), cells=", ".join(str(i + 1) for i in sorted(self.held)),
                    fresh=self.max_fresh_kernels))]
            return cell, self.resources
        try:
            return super().preprocess_cell(cell, resources, index)
        except KernelHeld:
            self._replace_kernel(index)
            fresh = len(self.held) <= self.max_fresh_kernels
            cell.outputs.append(_error(STOPPED + (FRESH if fresh else NO_FRESH)))
            return cell, self.resources

    async def async_start_new_kernel(self, **kwargs: object) -> None:
        self._kernel_kwargs = kwargs  # (nbconvert's: the session's name) for a fresh one
        await super().async_start_new_kernel(**kwargs)

    async def async_execute_cell(self, cell: NotebookNode, cell_index: int,
                                 execution_count: int | None = None,
                                 store_history: bool = True) -> NotebookNode:
        self._finished = False
        return await super().async_execute_cell(cell, cell_index, execution_count,
                                                store_history)

    execute_cell = run_sync(async_execute_cell)  # (nbclient's wraps its own, not this one)

    def process_message(self, msg: dict, cell: NotebookNode,
                        cell_index: int) -> NotebookNode | None:
        try:
            return super().process_message(msg, cell, cell_index)
        except CellExecutionComplete:  # the kernel is idle again: the cell has ended
            self._finished = True
            raise

    async def _async_handle_timeout(self, timeout, cell=None):
        reply = await super()._async_handle_timeout(timeout, cell)  # the interrupt
        if cell is None or not self.interrupt_on_timeout:
            return reply
        deadline = monotonic() + self.interrupt_grace
        while not self._finished and monotonic() < deadline:
            await asyncio.sleep(0.05)  # (the output task meanwhile reads what the cell sends)
        if not self._finished:
            raise KernelHeld()
        return reply

    async def _async_replace_kernel(self, index: int) -> None:
        """Kill the kernel that cell ``index`` holds; unless the limit is reached, start a
        fresh one and run the cells above again in it (a cell there that holds it too is
        treated the same way)."""
        self.held += (index,)
        while True:
            await self._async_kill_kernel()
            if len(self.held) > self.max_fresh_kernels:
                return
            self.km = self.create_kernel_manager()  # the same kernel spec, new ports
            await self.async_start_new_kernel(**self._kernel_kwargs)
            await self.async_start_new_kernel_client()
            again = await self._async_run_again(index)
            if again is None:
                return
            self.held += (again,)  # it did not, this time, end in time

    _replace_kernel = run_sync(_async_replace_kernel)

    async def _async_run_again(self, index: int) -> int | None:
        """Run the cells above ``index`` in the fresh kernel, keeping their first outputs.
        Returns the cell that held this kernel too, if one did."""
        for above in range(index):
            cell = self.nb.cells[above]
            if above in self.held or cell.cell_type != "code" or not cell.source.strip():
                continue
            try:  # (nbclient puts the cell it ran into the notebook: put the first one back)
                await self.async_execute_cell(copy.deepcopy(cell), above, store_history=True)
            except KernelHeld:
                return above
            finally:
                self.nb.cells[above] = cell
        return None

    async def _async_kill_kernel(self) -> None:
        """The kernel killed (SIGKILL to its process group, which its manager started it
        in, and waited for) and its client closed."""
        km, kc = self.km, self.kc
        self.km = self.kc = None
        if kc is not None:
            await ensure_async(kc.stop_channels())
        if km is not None:
            await ensure_async(km.shutdown_kernel(now=True))

    async def _async_cleanup_kernel(self) -> None:
        if self.km is not None:  # None: killed, and no fresh one started
            await super()._async_cleanup_kernel()

    _cleanup_kernel = run_sync(_async_cleanup_kernel)  # (as execute_cell)
