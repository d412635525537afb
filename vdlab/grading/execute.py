"""How a submission's cells run when graded: nbgrader's Execute, with outputs kept to a
size that can be graded.

A huge output (a 270 MB line, a figure of many megabytes) is kept in memory by
nbclient, written into the graded notebook and rendered into the feedback page,
which can take longer than the submission's limit. Here each cell keeps at most
``MAX_TEXT`` characters of text and ``MAX_DATA`` characters of each rich output
(a PNG's base64), as the output arrives; the rest is replaced by a note.
(nbgrader's LimitOutput, which still runs after this, cuts lines, not characters,
and only once the whole output has been received.)

Not done here: a loop that catches the interrupt (``except KeyboardInterrupt``)
still holds the kernel, so every later cell times out (tests/test_grading_execute.py
has the failing test). Restarting the kernel from nbclient's timeout handler
(``km.restart_kernel`` with the old client, or a new client, with or without new
ports) and running the cells above again worked in about 1 run of 5 here: the new
client's ``wait_for_ready`` hangs.

autograde's configuration puts ``GuardedExecute`` where nbgrader's list of
autograde preprocessors has ``Execute`` (one_student.py).
"""

# vdlab extra: grading
from __future__ import annotations

from nbformat import NotebookNode
from nbgrader.preprocessors import Execute
from traitlets import Integer

MAX_TEXT = 100_000  # [characters] of printed text kept per cell (about 1500 lines)
MAX_DATA = 2_000_000  # [characters] of one rich output (a PNG of about 1.5 MB)

TRUNCATED = "\n... [vdlab.grading: output truncated after {:,} characters] ...\n"


class GuardedExecute(Execute):
    """nbgrader's Execute that keeps each cell's output to a size that can be graded."""

    max_text = Integer(MAX_TEXT, help="characters of text output kept per cell").tag(
        config=True)
    max_data = Integer(MAX_DATA, help="characters kept of one rich output").tag(config=True)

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
