"""PASS / FAIL lines for the Python checks under tests/: check(cond, what) prints one line per
assertion, and finish() exits 0 when every one passed, 1 otherwise (CTest reads the status).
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
