"""LIGGGHTS text dumps (``dump custom`` of particles, ``dump local`` of contacts) as tables.

A file holds one or more snapshots, each ``ITEM: TIMESTEP``, the step, ``ITEM: NUMBER OF
ATOMS`` (or ``ENTRIES``), the count, the box, then ``ITEM: ATOMS`` (or ``ENTRIES``) with the
column names and one row per particle (or contact). Parsing works on text, so it is tested on
strings.
"""

from __future__ import annotations

import io
from pathlib import Path

import pandas as pd


class DumpError(ValueError):
    """A dump that cannot be read."""


def parse_dumps(text: str, required=(), *, source: str = "dump") -> list[tuple[int, pd.DataFrame]]:
    """Every snapshot in ``text`` as (time step, table), checking the ``required`` columns."""
    lines = text.splitlines()
    starts = [i for i, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    if not starts:
        raise DumpError(f"{source}: not a LIGGGHTS dump (no ITEM: TIMESTEP)")
    snapshots = []
    for start in starts:
        try:
            step = int(lines[start + 1])
            count = int(lines[start + 3])
            header = next(i for i in range(start, len(lines))
                          if lines[i].startswith(("ITEM: ATOMS", "ITEM: ENTRIES")))
        except (ValueError, IndexError, StopIteration):
            raise DumpError(f"{source}: snapshot at line {start + 1} is malformed") from None
        columns = lines[header].split()[2:]
        missing = [c for c in required if c not in columns]
        if missing:
            raise DumpError(f"{source}: columns {missing} missing from the dump")
        body = "\n".join(lines[header + 1: header + 1 + count])
        table = (pd.read_csv(io.StringIO(body), sep=r"\s+", names=columns, header=None)
                 if count else pd.DataFrame(columns=columns))
        if len(table) != count:
            raise DumpError(f"{source}: header says {count} rows at step {step}, found {len(table)}")
        snapshots.append((step, table))
    return snapshots


def read_dumps(path: str | Path, required=()) -> list[tuple[int, pd.DataFrame]]:
    with open(path, encoding="utf-8") as fh:
        return parse_dumps(fh.read(), required, source=str(path))


def middle_dump(path: str | Path, required=()) -> tuple[int, pd.DataFrame]:
    """The snapshot of a run's dump nearest the run's middle, and its time step."""
    snapshots = read_dumps(path, required)
    last = snapshots[-1][0]
    return min(snapshots, key=lambda s: abs(s[0] - last / 2))
