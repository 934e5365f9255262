"""Block diagrams a person can read, from a built closed loop.

Drake's ``GetGraphvizString`` draws every system, log sinks included, with full
module paths as titles, ``u0``/``y0`` for the ports of mux, demux and gains, a
left-to-right layout that turns a long loop into an unreadable strip, and node ids
taken from memory addresses, so the text changes on every run.  ``readable_dot``
draws the top level of a loop instead:

- one box per system, titled with its class name and its given name;
- input ports on the left of the box, output ports on the right, named; the ports
  that a diagram module labels (``LoopBuilder.add(..., inputs=[...], outputs=[...])``)
  use those labels (``alpha``, ``q``), the rest keep their Drake names;
- log sinks left out; the logged signals are listed in one small box;
- a top-to-bottom layout with the feedback edges drawn back up;
- node ids from the order of the systems in the diagram, so the output is
  byte-identical on every run of the same loop.

``max_depth`` > 1 (the inside of nested diagrams) falls back to Drake's own
drawing, with its address-based ids renumbered in order of appearance.
"""
from __future__ import annotations

import html
import re

from pydrake.systems.primitives import VectorLogSink

_LOG_PREFIX = "log_"


def _esc(text: str) -> str:
    return html.escape(str(text), quote=True)


def _renumber(dot: str) -> str:
    """Replace Drake's address-based ids (``_1403...``, ``s1403...``) by 0, 1, 2, ..."""
    ids: dict[str, str] = {}

    def sub(m):
        key = m.group(0)
        if key not in ids:
            ids[key] = str(len(ids))
        return ids[key]

    return re.sub(r"(?<=[_a-z])\d{6,}", sub, dot)


def _port_rows(ins: list[str], outs: list[str]) -> str:
    rows = []
    for i in range(max(len(ins), len(outs), 1)):
        left = (f'<TD PORT="u{i}" ALIGN="LEFT" BORDER="1" SIDES="LTB">{_esc(ins[i])}</TD>'
                if i < len(ins) else '<TD BORDER="0"></TD>')
        right = (f'<TD PORT="y{i}" ALIGN="RIGHT" BORDER="1" SIDES="RTB">{_esc(outs[i])}</TD>'
                 if i < len(outs) else '<TD BORDER="0"></TD>')
        rows.append(f"<TR>{left}{right}</TR>")
    return "".join(rows)


def readable_dot(diagram, max_depth: int = 1, port_labels: dict | None = None,
                 logged: dict | None = None, title: str | None = None) -> str:
    """The Graphviz text of ``diagram`` (see the module docstring).

    port_labels : system name -> (input labels, output labels), either may be None.
    logged : logger key -> "system.port" it records, for the list of logged signals.
    """
    if max_depth != 1:
        return _renumber(diagram.GetGraphvizString(max_depth=max_depth))
    port_labels = port_labels or {}
    systems = [s for s in diagram.GetSystems()]
    shown = [s for s in systems if not (isinstance(s, VectorLogSink)
                                        and s.get_name().startswith(_LOG_PREFIX))]
    index = {id(s): k for k, s in enumerate(shown)}
    lines = [f'digraph "{_esc(diagram.get_name())}" {{',
             "rankdir=TB; newrank=true; nodesep=0.3; ranksep=0.35;",
             'node [shape=plaintext, fontname="Helvetica", fontsize=10];',
             'edge [fontname="Helvetica", fontsize=8, arrowsize=0.6];',
             f'labelloc=t; fontname="Helvetica"; fontsize=12; label="{_esc(title or diagram.get_name())}";']
    for s in shown:
        name = s.get_name()
        ins = [s.get_input_port(i).get_name() for i in range(s.num_input_ports())]
        outs = [s.get_output_port(i).get_name() for i in range(s.num_output_ports())]
        lab_in, lab_out = port_labels.get(name, (None, None))
        if lab_in:
            ins = [lab_in[i] if i < len(lab_in) else p for i, p in enumerate(ins)]
        if lab_out:
            outs = [lab_out[i] if i < len(lab_out) else p for i, p in enumerate(outs)]
        title = (f'<TR><TD COLSPAN="2" BORDER="1" BGCOLOR="#e8eef7"><B>{_esc(name)}</B><BR/>'
                 f'<FONT POINT-SIZE="8">{_esc(type(s).__name__)}</FONT></TD></TR>')
        lines.append(f'n{index[id(s)]} [label=<<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="0" '
                     f'CELLPADDING="3">{title}{_port_rows(ins, outs)}</TABLE>>];')
    edges = []
    for (dst, dst_port), (src, src_port) in diagram.connection_map().items():
        if id(dst) not in index or id(src) not in index:
            continue
        edges.append((index[id(src)], int(src_port), index[id(dst)], int(dst_port)))
    for a, i, b, j in sorted(edges):
        back = b <= a                       # feedback: drawn upward, not as a rank constraint
        attrs = ' [constraint=false, color="#555555", style=dashed]' if back else ""
        lines.append(f"n{a}:y{i}:e -> n{b}:u{j}:w{attrs};")
    if logged:
        rows = "".join(f'<TR><TD ALIGN="LEFT">{_esc(k)}: {_esc(v)}</TD></TR>'
                       for k, v in sorted(logged.items()))
        lines.append(f'logs [label=<<TABLE BORDER="1" CELLBORDER="0" CELLSPACING="0" '
                     f'CELLPADDING="2" COLOR="grey"><TR><TD><I>logged signals</I></TD></TR>{rows}'
                     f'</TABLE>>];')
    lines.append("}")
    return "\n".join(lines) + "\n"
