"""CSV files written block by block: bounded memory, no per-value Python call.

A block of rows is a numpy table ``(rows, columns)``; it is formatted by one
%-operation of a repeated row format over the block's values (``np.savetxt`` formats
row by row in Python, several times slower), then written. Memory holds one block.
"""

from __future__ import annotations

import csv
import io

import numpy as np

#: Rows per block.
BLOCK_ROWS = 8192


def header_line(names) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(list(names))
    return buf.getvalue()


def write_blocks(fh, names, n_rows: int, block, fmt, text_columns=None,
                 rows: int = BLOCK_ROWS) -> None:
    """Write a CSV to the text stream ``fh``: the header ``names``, then ``n_rows`` rows.

    ``block(slice)`` returns the float table ``(rows, len(fmt) - len(text_columns))`` of
    those rows; ``fmt`` is one %-format per column (``"%d"`` writes a float's integer part); ``text_columns`` ``{column: (labels, codes(slice))}`` inserts text
    columns (e.g. the phase name) at their positions, ``labels[codes]``.
    """
    fh.write(header_line(names))
    text_columns = dict(text_columns or {})
    row = ",".join(fmt) + "\n"
    for k0 in range(0, n_rows, rows):
        sl = slice(k0, min(n_rows, k0 + rows))
        table = np.asarray(block(sl))
        m = table.shape[0]
        if not text_columns:
            values = table.ravel().tolist()
        else:
            cols = [c.tolist() for c in table.T]
            for pos in sorted(text_columns):
                labels, codes = text_columns[pos]
                cols.insert(pos, np.asarray(labels, dtype=object)[codes(sl)].tolist())
            values = [v for r in zip(*cols) for v in r]
        fh.write((row * m) % tuple(values))
