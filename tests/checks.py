"""PASS / FAIL lines for the Python checks under tests/: check(cond, what) prints one line per
assertion, and finish() exits 0 when every one passed, 1 otherwise (CTest reads the status);
table_rows(text) reads back the markdown tables the scripts under test print.
A check script imports it from its own folder: sys.path.insert(0, str(Path(__file__).parent))."""
import sys

_failed = []


def check(cond, what):
    print(("PASS: " if cond else "FAIL: ") + what)
    if not cond:
        _failed.append(what)


def finish():
    if _failed:
        print(f"FAILED: {len(_failed)} check(s)")
    sys.exit(1 if _failed else 0)


def table_rows(text):
    """The cells of every markdown table row in text (stripped), separator rows left out."""
    rows = []
    for line in text.splitlines():
        if not line.startswith("|") or line.startswith("|---"):
            continue
        rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows
