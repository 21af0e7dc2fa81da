#!/usr/bin/env python3
"""Runs the bad-input corpus (cases.txt) against the msph executable.

Usage: run_cases.py MSPH [CASES_DIR] [NAME...]

For every case: the exit status is the expected one (2), the process was not killed by a signal
and did not hang (20 s), stderr is exactly one line starting with "msph: " and containing every
listed part, stdout is empty, and no summary.json is left in the output folder. Before the
cases, the control: good.toml passes `check` and a two-step `run` writes summary.json, so the
harness can see a success. Every NAME.toml of the folder must be used by a case.
"""
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile

TIMEOUT_S = 20


def parse_manifest(path):
    cases = []
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            fields = [x.strip() for x in line.split(" | ")]
            if len(fields) not in (4, 5):
                raise SystemExit(f"{path}:{lineno}: expected 4 or 5 fields separated by ' | '")
            name, args, status, parts = fields[:4]
            setup = fields[4] if len(fields) == 5 else ""
            cases.append({"name": name, "args": args, "status": int(status),
                          "parts": [p.strip() for p in parts.split(";;") if p.strip()],
                          "setup": setup, "line": lineno})
    return cases


def try_mount(target, options):
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", target],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return r.returncode == 0


def setup_case(setup, out, mounts):
    """Prepares the output folder; returns a reason string when the case must be skipped."""
    if setup == "":
        return None
    if setup == "out_is_file":
        with open(out, "w") as f:
            f.write("a file where the output folder should be\n")
        return None
    if setup == "dev_full":
        # write_file_atomically writes NAME.tmp and renames it: NAME.tmp -> /dev/full makes the
        # first file of the run, scene.toml, fail as on a full disk
        os.makedirs(out)
        os.symlink("/dev/full", os.path.join(out, "scene.toml.tmp"))
        return None
    if setup == "read_only":
        os.makedirs(out)
        if os.geteuid() != 0:
            os.chmod(out, 0o555)
            return None
        # root ignores permission bits: a read-only tmpfs instead
        if try_mount(out, "ro,size=64k"):
            mounts.append(out)
            return None
        return "running as root and mount is not permitted: no read-only folder to test"
    if setup in ("disk_full", "disk_small", "disk_small_unchecked"):
        os.makedirs(out)
        if not try_mount(out, "size=8k"):
            return "mount is not permitted here: no small file system to fill"
        mounts.append(out)
        if setup == "disk_full":
            fd = os.open(os.path.join(out, "filler"), os.O_WRONLY | os.O_CREAT)
            try:
                while os.write(fd, b"\0" * 4096) > 0:
                    pass
            except OSError:  # ENOSPC: full
                pass
            finally:
                os.close(fd)
        return None
    raise SystemExit(f"unknown setup '{setup}'")


def run_msph(msph, args, cwd, env_extra=None):
    env = dict(os.environ, **(env_extra or {}))
    p = subprocess.Popen([msph] + args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         start_new_session=True, env=env)
    try:
        out, err = p.communicate(timeout=TIMEOUT_S)
        return p.returncode, out.decode("utf-8", "replace"), err.decode("utf-8", "replace"), False
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        return None, out.decode("utf-8", "replace"), err.decode("utf-8", "replace"), True


def check_case(msph, case_dir, case, scratch):
    """Returns (list of failures, skip reason or None)."""
    name = case["name"]
    tmp = os.path.join(scratch, name)
    os.makedirs(tmp)
    out = os.path.join(tmp, "out")
    subst = {"{case}": os.path.join(case_dir, name + ".toml"), "{good}": os.path.join(case_dir, "good.toml"),
             "{out}": out, "{tmp}": tmp}

    def fill(s):
        for k, v in subst.items():
            s = s.replace(k, v)
        return s

    if "{case}" in case["args"] and not os.path.isfile(subst["{case}"]):
        return [f"the scene file {subst['{case}']} does not exist"], None
    mounts = []
    try:
        skip = setup_case(case["setup"], out, mounts)
        if skip:
            return [], skip
        args = [fill(a) for a in shlex.split(case["args"])]
        # *_unchecked: without the snapshot writer's free-space check, so that the disk fills
        # while HDF5 writes the file (core/output/snapshot_writer.cpp)
        env_extra = {"MSPH_TEST_SKIP_ROOM_CHECK": "1"} if case["setup"].endswith("_unchecked") else None
        rc, stdout, stderr, hung = run_msph(msph, args, tmp, env_extra)
        fails = []
        if hung:
            fails.append(f"did not finish within {TIMEOUT_S} s")
        elif rc < 0:
            fails.append(f"killed by signal {-rc} ({signal.Signals(-rc).name})")
        elif rc != case["status"]:
            fails.append(f"exit status {rc}, expected {case['status']}")
        if stderr.count("\n") != 1 or not stderr.endswith("\n"):
            fails.append(f"stderr has {stderr.count(chr(10))} line(s), expected exactly one")
        if not stderr.startswith("msph: "):
            fails.append("stderr does not start with 'msph: '")
        for part in case["parts"]:
            if fill(part) not in stderr:
                fails.append(f"stderr lacks '{fill(part)}'")
        if stdout:
            fails.append(f"stdout is not empty: {stdout[:200]!r}")
        for root, _, files in os.walk(tmp):
            if "summary.json" in files:
                fails.append(f"a summary.json was left in {root}")
        if fails:
            fails.append(f"command: msph {shlex.join(args)}")
            fails.append(f"stderr: {stderr[:2000]!r}")
        return fails, None
    finally:
        for m in reversed(mounts):
            subprocess.run(["umount", m], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if os.path.isdir(out) and not os.path.islink(out):
            os.chmod(out, 0o755)


def control(msph, case_dir, scratch):
    """good.toml is valid and runs: the checks above can tell success from failure."""
    good = os.path.join(case_dir, "good.toml")
    fails = []
    rc, stdout, stderr, hung = run_msph(msph, ["check", good], scratch)
    if rc != 0 or "is valid" not in stdout:
        fails.append(f"control: msph check good.toml gave {rc}: {stderr!r}")
    out = os.path.join(scratch, "control_out")
    rc, stdout, stderr, hung = run_msph(msph, ["run", good, "--out", out, "--max-steps", "2", "--quiet"], scratch)
    if rc != 0 or not os.path.isfile(os.path.join(out, "summary.json")) or stderr:
        fails.append(f"control: msph run good.toml gave {rc}, stderr {stderr!r}")
    return fails


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    msph = os.path.abspath(sys.argv[1])
    case_dir = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))
    only = set(sys.argv[3:])
    cases = parse_manifest(os.path.join(case_dir, "cases.txt"))

    failures = []
    names = [c["name"] for c in cases]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        failures.append(f"duplicate case names: {', '.join(dupes)}")
    scene_files = {f[:-5] for f in os.listdir(case_dir) if f.endswith(".toml")} - {"good"}
    unused = sorted(scene_files - {c["name"] for c in cases if "{case}" in c["args"]})
    if unused:
        failures.append(f"scene files no case runs: {', '.join(unused)}")
    if len(cases) < 30:
        failures.append(f"only {len(cases)} cases; the corpus should hold at least 30")

    scratch = tempfile.mkdtemp(prefix="msph_bad_input_")
    skipped = []
    try:
        failures += control(msph, case_dir, scratch)
        ran = 0
        for case in cases:
            if only and case["name"] not in only:
                continue
            fails, skip = check_case(msph, case_dir, case, scratch)
            ran += 1
            if skip:
                skipped.append(f"{case['name']}: {skip}")
                print(f"SKIP {case['name']}: {skip}")
            elif fails:
                failures.append(f"{case['name']} (cases.txt:{case['line']}):\n    " + "\n    ".join(fails))
                print(f"FAIL {case['name']}")
            else:
                print(f"ok   {case['name']}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    print(f"{ran} cases, {len(failures)} failures, {len(skipped)} skipped")
    for f in failures:
        print("FAILURE: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
