"""The benchmarks' CSV files read one way: each plot script gives its required columns
and a function that converts one row (raising ValueError for a bad field), and gets the
rows, or exits with the file, line and what is wrong."""
import csv
import os
import sys


def read_rows(path, required, convert, what):
    """The rows of `path` after convert(row); `what` names the fields convert parses."""
    if not os.path.isfile(path):
        sys.exit(f"error: CSV file not found: {path}")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if not reader.fieldnames:
            sys.exit(f"error: {path} is empty (no header row)")
        missing = [c for c in required if c not in reader.fieldnames]
        if missing:
            sys.exit(f"error: {path} lacks column(s): {', '.join(missing)}")
        rows = []
        for r in reader:
            where = f"error: {path}:{reader.line_num}:"
            if None in r.values():
                sys.exit(f"{where} fewer fields than the header")
            try:
                convert(r)
            except ValueError as e:
                sys.exit(f"{where} {e if str(e) else 'non-numeric ' + what}")
            rows.append(r)
    if not rows:
        sys.exit(f"error: {path} has no data rows")
    return rows
