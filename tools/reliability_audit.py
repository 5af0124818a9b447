#!/usr/bin/env python3
"""Reliability audit of the rotorlab command line (issue 19): bad input and faults.

Generates tries in seven classes, runs each against a built `rotorlab` with a timeout and a memory
limit, and classifies the outcome:

  yaml      mutated copies of the repository's small cases (deleted keys, wrong types, extreme
            numbers, huge strings, random bytes, truncation, duplicated keys, indentation, aliases,
            nesting, second documents, `extends:` to devices/FIFOs, invalid UTF-8)
  set       `--set` extremes on every int and double key that `rotorlab describe ... --json` lists
  airfoil   malformed CSV and C81 airfoil tables, devices and a FIFO as the table path
  mesh      malformed STL (ASCII and binary) and OBJ files for a `vortex_panels` mesh body
  plugin    bad libraries in `plugins:` and in a ROTORLAB_PLUGIN_PATH directory, under `run`,
            `check`, `plugins` and `describe`; relative plugin paths
  kill      SIGTERM/SIGKILL mid-run, `ulimit -f`, a tiny tmpfs, unwritable output, links
  numeric   extreme physical inputs that pass the schema

Outcomes (BAD ones marked *):
  rejected         exit 2 with a message, no summary.json/loads.csv written
  failed           exit 1 with a message (summary.json, when written, says "failed")
  ok-plausible     exit 0; status "ok" with finite, plausible numbers (or a check/describe/plugins
                   command that succeeded)
  flagged          exit 0 with a non-"ok" status and status_reasons
  killed-clean     (kill class) the run was killed by the audit and left no summary saying "ok"
  slow             the timeout was reached while the run was still reporting progress (its step
                   count growing) with an ETA below 1 h
                   (a large case within the documented limits, not a hang; listed in findings.md)
  * signal         the process died of a signal the audit did not send (crash)
  * hang           the timeout was reached
  * silent-nonsense  status "ok" with non-finite or absurd numbers (|C_T|, |C_P|, a rotor's force
                   or moment coefficient > 1, a control beyond +-90 deg, an unconverged trim or
                   blade solve in the window, an empty averaging window, nan/inf in loads.csv or a
                   blade map), or a summary.json that is not valid JSON
  * bad-exit       exit 2 with summary.json/loads.csv written, an exit code other than 0/1/2, exit 0
                   with an error message, exit 1 with a summary whose status is not "failed", or
                   a run that exits 0 without summary.json
  * no-message     exit 1 or 2 with nothing on stderr, or a non-"ok" status without reasons
  * contract       a documented contract broken: an output written through a link, a file outside
                   the output directory changed, temporary files or zero-byte outputs left after
                   a failed write, a relative plugin path resolved against the current directory

Each try runs in its own process group with RLIMIT_AS (default 4 GiB) and no core dumps; the
default timeout is 60 s per try (--timeout). Results: DIR/tries.csv (all tries), DIR/findings.md
(every BAD try with its command), and a Markdown table per class on stdout (also DIR/table.md).

Python 3 standard library only. Example:

  python3 tools/reliability_audit.py --rotorlab build/bin/rotorlab --out /tmp/audit --seed 19
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import random
import re
import resource
import shlex
import shutil
import signal
import stat
import struct
import subprocess
import sys
import threading
import time

CLASSES = ["yaml", "set", "airfoil", "mesh", "plugin", "kill", "numeric"]
OUTCOMES = ["rejected", "failed", "ok-plausible", "flagged", "killed-clean", "slow",
            "signal", "hang", "silent-nonsense", "bad-exit", "no-message", "contract"]
BAD = {"signal", "hang", "silent-nonsense", "bad-exit", "no-message", "contract"}

EXTREMES = ["0", "-1", "1e308", "-1e308", "nan", ".inf", "-.inf", "2147483648",
            "9223372036854775808", "4294967298", "1e-308"]
INT_VALUES = ["0", "-1", "2147483647", "2147483648", "-2147483649", "4294967298",
              "9223372036854775808", "1e308", "nan", "1.5"]
DOUBLE_VALUES = ["0", "-1", "1e308", "-1e308", "nan", ".inf", "-.inf", "1e-308", "2147483648",
                 "9223372036854775808"]

# Small cases: (name, path in the repository, text edits that make it short). The edits are
# applied to the audit's copy of the configuration tree (DIR/tree), never to the repository.
BASES = {
    "ct": ("configs/validation/caradonna_tung_hover.yaml",
           [(r"^  revolutions: 10$", "  revolutions: 3"), (r"^  steps_per_rev: 36$", "  steps_per_rev: 12"),
            (r"^  stations: 40$", "  stations: 12")]),
    "wl": ("configs/validation/caradonna_tung_hover_weissinger_l.yaml",
           [(r"^  revolutions: 6$", "  revolutions: 2"), (r"^  steps_per_rev: 72$", "  steps_per_rev: 24"),
            (r"^  panels: 20$", "  panels: 8")]),
    "pw": ("configs/validation/caradonna_tung_hover_prescribed.yaml",
           [(r"^  revolutions: 6$", "  revolutions: 2"), (r"^  revolutions: 8$", "  revolutions: 2"),
            (r"^  steps_per_rev: 72$", "  steps_per_rev: 24"), (r"^  time.revolutions: 5$", "  time.revolutions: 2")]),
    "vtm": ("configs/validation/caradonna_tung_hover_vtm.yaml",
            [(r"^  cells_per_radius: 16$", "  cells_per_radius: 4"), (r"^  max_distance_radii: 4$", "  max_distance_radii: 2"),
             (r"^  revolutions: 5$", "  revolutions: 2"), (r"^  steps_per_rev: 36$", "  steps_per_rev: 12"),
             (r"^  panels: 20$", "  panels: 8"), (r"^  time.revolutions: 4 .*$", "  time.revolutions: 2")]),
    "sphere": ("configs/validation/sphere.yaml",
               [(r"^    panels_axial: 40$", "    panels_axial: 8"), (r"^    panels_around: 48$", "    panels_around: 8")]),
    "coax": ("configs/examples/coaxial_hover.yaml",
             [(r"^  revolutions: 30$", "  revolutions: 4"), (r"^  steps_per_rev: 24$", "  steps_per_rev: 12"),
              (r"^  stations: 30$", "  stations: 10")]),
    "coaxfwd": ("configs/examples/coaxial_forward_prescribed.yaml",
                [(r"^  revolutions: 16$", "  revolutions: 2"), (r"^  steps_per_rev: 36$", "  steps_per_rev: 12"),
                 (r"^  revolutions: 3$", "  revolutions: 1"), (r"^  time.revolutions: 4$", "  time.revolutions: 2")]),
}
# The same shortening as --set arguments, for reproductions against the repository's files.
SHORT_SETS = {
    "ct": ["time.revolutions=3", "time.steps_per_rev=12", "blade.stations=12"],
    "wl": ["time.revolutions=2", "time.steps_per_rev=24", "blade.panels=8"],
    "pw": ["time.revolutions=2", "time.steps_per_rev=24", "wake.revolutions=2"],
    "vtm": ["time.revolutions=2", "time.steps_per_rev=12", "wake.cells_per_radius=4",
            "wake.max_distance_radii=2", "blade.panels=8"],
    "sphere": ["bodies.sphere.panels_axial=8", "bodies.sphere.panels_around=8"],
    "coax": ["time.revolutions=4", "time.steps_per_rev=12", "blade.stations=10"],
    "coaxfwd": ["time.revolutions=2", "time.steps_per_rev=12", "wake.revolutions=1"],
}

PROGRESS = re.compile(r"\[rotorlab\] rev [\d.]+/[\d.e+]+  step (\d+)/(\d+)  elapsed ([\d.]+) s  ETA ([\d.e+]+) s")
LOCATED = re.compile(r":\d+(:\d+)?: error", re.M)   # file:line[:col]: error
ERROR_WORD = re.compile(r"(^|\s)(error|fatal|terminate called|Segmentation|Aborted)\b", re.M | re.I)


def q(argv):
    return " ".join(shlex.quote(a) for a in argv)


class Try:
    FIELDS = ["id", "cls", "desc", "command", "cwd", "env", "rc", "signal", "wall_s", "timed_out",
              "summary_status", "problems", "located", "outcome", "note"]

    def __init__(self, cls, desc, argv, cwd=None, env=None, out_dir=None, timeout=None, fsize=None,
                 ignore_xfsz=False, mem_mb=None, check=None, kill=None, kind=None, stdin_null=True):
        self.cls, self.desc, self.argv = cls, desc, argv
        self.cwd, self.env, self.out_dir = cwd, env or {}, out_dir
        self.timeout, self.fsize, self.ignore_xfsz, self.mem_mb = timeout, fsize, ignore_xfsz, mem_mb
        self.check = check        # callable(try) -> list of contract problems
        self.kill = kill          # (signal number, delay s) for the kill class
        self.kind = kind or (argv[1] if len(argv) > 1 else "")
        self.id = 0
        self.rc = None
        self.sig = None
        self.wall = 0.0
        self.timed_out = False
        self.killed = False
        self.status = ""
        self.problems = []
        self.located = False
        self.outcome = ""
        self.note = ""
        self.stderr = ""

    def command(self):
        pre = []
        if self.fsize is not None:
            pre.append("ulimit -f %d;" % (self.fsize // 1024))
            if self.ignore_xfsz:
                pre.append("trap '' XFSZ;")
        envs = " ".join("%s=%s" % (k, shlex.quote(v)) for k, v in sorted(self.env.items()))
        cd = "cd %s && " % shlex.quote(self.cwd) if self.cwd else ""
        return cd + " ".join(pre) + (envs + " " if envs else "") + q(self.argv)

    def row(self):
        return {"id": self.id, "cls": self.cls, "desc": self.desc, "command": self.command(),
                "cwd": self.cwd or "", "env": " ".join("%s=%s" % kv for kv in sorted(self.env.items())),
                "rc": "" if self.rc is None else self.rc, "signal": self.sig or "",
                "wall_s": "%.2f" % self.wall, "timed_out": int(self.timed_out),
                "summary_status": self.status, "problems": "; ".join(self.problems)[:500],
                "located": int(self.located), "outcome": self.outcome, "note": self.note[:300]}


# ---------------------------------------------------------------------------------------------
# result checks

NULLABLE = {"error"}


def walk(obj, path=""):
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from walk(v, path + "." + k if path else k)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from walk(v, "%s[%d]" % (path, i))
    else:
        yield path, obj


def summary_problems(summary):
    """Non-finite or absurd values in a parsed summary.json."""
    probs = []
    comps = summary.get("components", {}) or {}
    has_rotor = any(isinstance(c, dict) and c.get("kind") == "rotor" for c in comps.values())
    for path, v in walk(summary):
        top = path.split(".")[0]
        if top in ("phase_wall_time_s", "run", "plugins", "case", "name", "config"):
            continue
        if v is None and path.split(".")[-1] not in NULLABLE:
            probs.append("null (non-finite) at %s" % path)
        elif isinstance(v, float) and not math.isfinite(v):
            probs.append("non-finite at %s" % path)
        elif isinstance(v, str) and v.strip().lower() in ("nan", "-nan", "inf", "-inf", "infinity", "-infinity"):
            probs.append("non-finite string at %s" % path)
    for name, c in comps.items():
        if not isinstance(c, dict):
            continue
        if c.get("kind") == "rotor" or (c.get("kind") == "vehicle" and has_rotor):
            for k, v in c.items():
                if k in ("CT", "CP", "CFx", "CFy", "CFz", "CMx", "CMy", "CMz") and isinstance(v, (int, float)) \
                        and math.isfinite(v) and abs(v) > 1:
                    probs.append("absurd %s.%s = %g" % (name, k, v))
    for k, v in (summary.get("controls_deg", {}) or {}).items():
        if isinstance(v, (int, float)) and math.isfinite(v) and abs(v) > 90:
            probs.append("control %s = %g deg beyond +-90" % (k, v))
    trim = summary.get("trim", {}) or {}
    if trim.get("has_targets") and trim.get("converged") is False:
        probs.append("trim not converged (residual %s)" % trim.get("residual"))
    for name, b in (summary.get("blade_solves", {}) or {}).items():
        w = (b or {}).get("averaging_window", {}) or {}
        if isinstance(w.get("unconverged"), (int, float)) and w.get("unconverged") > 0:
            probs.append("blade %s: %s unconverged solves in the window" % (name, w.get("unconverged")))
    av = summary.get("averaging", {}) or {}
    if isinstance(av.get("steps"), (int, float)) and av.get("steps") <= 0:
        probs.append("empty averaging window (steps %s)" % av.get("steps"))
    return probs


NONFINITE_TOKEN = re.compile(r"(^|,)\s*[-+]?(nan|inf|infinity)\s*(,|$)", re.I | re.M)


def csv_problems(out_dir, limit=8 << 20):
    probs = []
    files = [os.path.join(out_dir, "loads.csv")]
    bdir = os.path.join(out_dir, "blade")
    if os.path.isdir(bdir):
        files += [os.path.join(bdir, f) for f in sorted(os.listdir(bdir)) if f.endswith(".csv")]
    for f in files:
        try:
            if not os.path.isfile(f) or os.path.islink(f):
                continue
            with open(f, "r", errors="replace") as fh:
                text = fh.read(limit)
        except OSError as e:
            probs.append("cannot read %s: %s" % (f, e))
            continue
        m = NONFINITE_TOKEN.search(text)
        if m:
            line = text.count("\n", 0, m.start()) + 1
            probs.append("non-finite value in %s line %d" % (os.path.relpath(f, out_dir), line))
    return probs


def classify(t):
    err = t.stderr.strip()
    t.located = bool(LOCATED.search(t.stderr))
    out = t.out_dir
    summary_path = os.path.join(out, "summary.json") if out else None
    have_summary = bool(summary_path and os.path.isfile(summary_path))
    have_loads = bool(out and os.path.lexists(os.path.join(out, "loads.csv")))
    written = []   # summary.json / loads.csv created or changed by this try
    for f, have in (("summary.json", have_summary), ("loads.csv", have_loads)):
        if have:
            try:
                st = os.lstat(os.path.join(out, f))
                if getattr(t, "before", {}).get(f) != (st.st_mtime_ns, st.st_size, st.st_ino):
                    written.append(f)
            except OSError:
                pass
    summary = None
    if have_summary:
        try:
            with open(summary_path, "rb") as fh:
                raw = fh.read()
            summary = json.loads(raw.decode("utf-8"))
            t.status = str(summary.get("status", ""))
        except (ValueError, UnicodeDecodeError, OSError) as e:
            t.status = "invalid-json"
            t.problems.append("summary.json is not valid JSON/UTF-8: %s" % str(e)[:120])
    contract = t.check(t) if t.check else []
    t.problems += contract

    if t.timed_out:
        prog = PROGRESS.findall(t.stderr)
        if prog:
            t.note = "last progress: step %s/%s, elapsed %s s, ETA %s s" % prog[-1]
        # still advancing (two progress lines, the steps growing; rotorlab prints one at least
        # every 30 s) with an ETA below an hour: a large case, not a hang
        t.outcome = "slow" if len(prog) >= 2 and int(prog[-1][0]) > int(prog[0][0]) \
            and float(prog[-1][3]) < 3600 else "hang"
        return
    if t.killed:
        if t.status == "ok" or t.status == "invalid-json":
            t.outcome = "contract"
            t.problems.append("summary.json says '%s' after the run was killed" % t.status)
        else:
            t.outcome = "contract" if contract else "killed-clean"
        return
    if t.sig:
        t.outcome = "signal"
        return
    if contract:
        t.outcome = "contract"
        return
    if t.status == "invalid-json":
        t.outcome = "silent-nonsense"
        return
    if t.rc not in (0, 1, 2):
        t.outcome = "bad-exit"
        t.problems.append("exit code %s" % t.rc)
        return
    if t.rc == 2:
        if not err:
            t.outcome = "no-message"
        elif written:
            t.outcome = "bad-exit"
            t.problems.append("exit 2 but %s written" % " and ".join(written))
        else:
            t.outcome = "rejected"
        return
    if t.rc == 1:
        first = re.search(r"cannot write '([^']*)'", t.stderr)
        if have_loads and first and first.group(1).endswith("summary.json"):
            try:
                with open(os.path.join(out, "loads.csv"), errors="replace") as fh:
                    rows = sum(1 for _ in fh)
            except OSError:
                rows = 0
            if rows < max(2, getattr(t, "expect_rows", 0)):
                t.outcome = "contract"
                t.problems.append("the error names summary.json, but loads.csv holds %d line(s): an earlier "
                                  "write error was replaced by the failed summary's" % rows)
                return
        if not err:
            t.outcome = "no-message"
        elif have_summary and t.status != "failed":
            t.outcome = "bad-exit"
            t.problems.append("exit 1 with summary status '%s'" % t.status)
        else:
            t.outcome = "failed"
        return
    # rc == 0
    if t.kind != "run":
        if re.search(r"(^|\s)error:", t.stderr):
            t.outcome = "bad-exit"
            t.problems.append("exit 0 with an error message")
        else:
            t.outcome = "ok-plausible"
        return
    if not have_summary:
        t.outcome = "bad-exit"
        t.problems.append("exit 0 without summary.json")
        return
    if re.search(r"(^|\s)error:", t.stderr):
        t.outcome = "bad-exit"
        t.problems.append("exit 0 with an error message")
        return
    if t.status == "ok":
        p = summary_problems(summary) + csv_problems(out)
        if p:
            t.problems += p
            t.outcome = "silent-nonsense"
        else:
            t.outcome = "ok-plausible"
        return
    if t.status == "failed":
        t.outcome = "bad-exit"
        t.problems.append("exit 0 with status failed")
        return
    reasons = summary.get("status_reasons") or []
    t.outcome = "flagged" if reasons else "no-message"
    t.note = (t.note + " " if t.note else "") + "reasons: " + " | ".join(str(r) for r in reasons)[:200]


# ---------------------------------------------------------------------------------------------
# running

# Limits are set by a small exec wrapper (preexec_fn is not safe with threads): RLIMIT_AS,
# no core files, optional RLIMIT_FSIZE and SIGXFSZ ignored or default, then exec of rotorlab.
LIMITS = (
    "import os, resource, signal, sys\n"
    "mem = int(sys.argv[1]); resource.setrlimit(resource.RLIMIT_AS, (mem, mem))\n"
    "resource.setrlimit(resource.RLIMIT_CORE, (0, 0))\n"
    "if sys.argv[2]: resource.setrlimit(resource.RLIMIT_FSIZE, (int(sys.argv[2]),) * 2)\n"
    "signal.signal(signal.SIGXFSZ, signal.SIG_IGN if sys.argv[3] == '1' else signal.SIG_DFL)\n"
    "signal.signal(signal.SIGPIPE, signal.SIG_DFL)\n"
    "os.execv(sys.argv[4], sys.argv[4:])\n")


class Runner:
    def __init__(self, args):
        self.args = args
        self.lock = threading.Lock()
        self.tries = []
        self.counter = 0

    def execute(self, t):
        d = os.path.join(self.args.out, "tries", "%04d" % t.id)
        os.makedirs(d, exist_ok=True)
        mem = (t.mem_mb or self.args.mem_mb) << 20
        fsize = t.fsize
        ign = t.ignore_xfsz

        t.before = {}
        for f in ("summary.json", "loads.csv"):
            try:
                st = os.lstat(os.path.join(t.out_dir, f)) if t.out_dir else None
                if st:
                    t.before[f] = (st.st_mtime_ns, st.st_size, st.st_ino)
            except OSError:
                pass
        env = dict(os.environ)
        env.pop("ROTORLAB_PLUGIN_PATH", None)
        env.update(t.env)
        timeout = t.timeout or self.args.timeout
        t0 = time.monotonic()
        # Under RLIMIT_FSIZE the try's stderr goes through a pipe: a file would hit the limit too.
        piped = fsize is not None
        with open(os.path.join(d, "stdout"), "wb") as so, open(os.path.join(d, "stderr"), "wb") as se:
            if piped:
                so = se = subprocess.PIPE
            try:
                wrap = [sys.executable, "-c", LIMITS, str(mem), "" if fsize is None else str(fsize),
                        "1" if ign else "0"] + t.argv
                p = subprocess.Popen(wrap, cwd=t.cwd, env=env, stdout=so, stderr=se,
                                     stdin=subprocess.DEVNULL, start_new_session=True)
            except OSError as e:
                t.rc, t.stderr, t.outcome = None, "audit: cannot start: %s" % e, "bad-exit"
                return
            try:
                if t.kill:
                    sig, delay = t.kill
                    try:
                        p.wait(timeout=delay)
                    except subprocess.TimeoutExpired:
                        t.killed = True
                        os.killpg(p.pid, sig)
                if piped:
                    pout, perr = p.communicate(timeout=max(1.0, timeout - (time.monotonic() - t0)))
                else:
                    p.wait(timeout=max(1.0, timeout - (time.monotonic() - t0)))
            except subprocess.TimeoutExpired:
                t.timed_out = True
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                if piped:
                    pout, perr = p.communicate()
                else:
                    p.wait()
        if piped:
            with open(os.path.join(d, "stdout"), "wb") as fh:
                fh.write(pout or b"")
            with open(os.path.join(d, "stderr"), "wb") as fh:
                fh.write(perr or b"")
        t.wall = time.monotonic() - t0
        t.rc = p.returncode
        if t.rc is not None and t.rc < 0:
            t.sig = signal.Signals(-t.rc).name if -t.rc in signal.valid_signals() else str(-t.rc)
        with open(os.path.join(d, "stderr"), "rb") as fh:
            raw = fh.read(64 << 20)
        if len(raw) > 24000:
            raw = raw[:4000] + b"\n[... audit: stderr cut ...]\n" + raw[-20000:]
        t.stderr = raw.decode("utf-8", "replace")
        classify(t)
        if t.outcome not in BAD and t.out_dir and not self.args.keep and t.out_dir.startswith(d):
            shutil.rmtree(t.out_dir, ignore_errors=True)

    def add(self, t):
        with self.lock:
            self.counter += 1
            t.id = self.counter
            self.tries.append(t)
        if t.kind == "run":
            if t.out_dir is None:
                t.out_dir = os.path.join(self.args.out, "tries", "%04d" % t.id, "out")
            if "-o" in t.argv:
                t.argv[t.argv.index("-o") + 1] = t.out_dir
        return t

    def run_all(self, tries, jobs):
        start = time.monotonic()
        done = [0]

        def one(t):
            self.execute(t)
            with self.lock:
                done[0] += 1
                if t.outcome in BAD or done[0] % 25 == 0:
                    print("[audit] %4d/%d %-8s %-15s %5.1fs %s" % (done[0], len(tries), t.cls, t.outcome,
                                                                 t.wall, t.desc[:70]), file=sys.stderr,
                          flush=True)

        serial = [t for t in tries if t.kill or t.cls == "kill"]
        par = [t for t in tries if t not in serial]
        if jobs > 1:
            with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as ex:
                list(ex.map(one, par))
        else:
            for t in par:
                one(t)
        for t in serial:
            one(t)
        return time.monotonic() - start


# ---------------------------------------------------------------------------------------------
# generators

OUTPLACE = "@OUT@"   # replaced by the try's own output directory


class Gen:
    def __init__(self, args, runner):
        self.a = args
        self.r = runner
        self.exe = os.path.abspath(args.rotorlab)
        self.repo = os.path.abspath(args.repo)
        self.out = os.path.abspath(args.out)
        self.tree = os.path.join(self.out, "tree")
        self.rng = random.Random(args.seed)
        self.build = os.path.dirname(os.path.dirname(self.exe))
        self.plugin_dir = os.path.join(self.build, "lib", "rotorlab", "plugins")

    # -- helpers
    def base_file(self, name):
        return os.path.join(self.tree, BASES[name][0])

    def run_try(self, cls, desc, case, sets=(), extra=(), **kw):
        argv = [self.exe, "run", case, "-o", OUTPLACE]
        for s in sets:
            argv += ["--set", s]
        argv += list(extra)
        return self.r.add(Try(cls, desc, argv, **kw))

    def cmd_try(self, cls, desc, argv, **kw):
        return self.r.add(Try(cls, desc, [self.exe] + argv, **kw))

    def write(self, path, data):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        mode = "wb" if isinstance(data, bytes) else "w"
        with open(path, mode) as fh:
            fh.write(data)
        return path

    def mkfifo(self, path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if not os.path.exists(path):
            os.mkfifo(path)
        return path

    def prepare_tree(self):
        if os.path.isdir(self.tree):
            shutil.rmtree(self.tree)
        shutil.copytree(os.path.join(self.repo, "configs"), os.path.join(self.tree, "configs"))
        shutil.copytree(os.path.join(self.repo, "data"), os.path.join(self.tree, "data"))
        for name, (rel, edits) in BASES.items():
            p = os.path.join(self.tree, rel)
            text = open(p).read()
            for pat, rep in edits:
                text = re.sub(pat, rep, text, count=1, flags=re.M)
            open(p, "w").write(text)

    # -- yaml ----------------------------------------------------------------------------------
    def yaml_mutants(self, text):
        """One random mutation of a YAML text: (description, new text or bytes)."""
        rng = self.rng
        lines = text.split("\n")
        body = [i for i, l in enumerate(lines) if l.strip() and not l.lstrip().startswith("#")]
        scal = [i for i in body if re.match(r"^\s*[\w.]+:\s*[^\s#\[{&*|>][^#]*", lines[i])]
        nums = [i for i in body if re.match(r"^\s*[\w.]+:\s*-?[\d.][\d.eE+-]*\s*(#.*)?$", lines[i])]
        op = rng.choice(["delete", "type", "extreme", "extreme", "extreme", "huge", "bytes", "truncate",
                         "dup", "indent", "alias", "tab"])
        if op == "delete" and body:
            i = rng.choice(body)
            return "delete line %d '%s'" % (i + 1, lines[i].strip()[:40]), "\n".join(lines[:i] + lines[i + 1:])
        if op == "type" and scal:
            i = rng.choice(scal)
            k = lines[i].split(":", 1)[0]
            v = rng.choice(["[1, 2]", "{a: 1}", "\"text\"", "true", "null", "~", "\"\"", "[]", "{}", "0x1F",
                            "1_000", "0o17", "1:30", "2001-12-14", "!!binary aGVsbG8=", "!custom 3", "|\n  block"])
            lines[i] = k + ": " + v
            return "type of %s -> %s" % (k.strip(), v.split("\n")[0]), "\n".join(lines)
        if op == "extreme" and (nums or scal):
            i = rng.choice(nums or scal)
            k = lines[i].split(":", 1)[0]
            v = rng.choice(EXTREMES + ["-0", "1e-320", "0.0000001", "-2147483649", "1e19", ".nan", "-.inf", ".NaN"])
            lines[i] = k + ": " + v
            return "number %s -> %s" % (k.strip(), v), "\n".join(lines)
        if op == "huge" and scal:
            i = rng.choice(scal)
            k = lines[i].split(":", 1)[0]
            n = rng.choice([1000, 100000, 1000000])
            lines[i] = k + ": " + "x" * n
            return "huge string (%d) in %s" % (n, k.strip()), "\n".join(lines)
        if op == "bytes":
            b = text.encode()
            at = rng.randrange(len(b) + 1)
            ins = bytes(rng.randrange(256) for _ in range(rng.choice([1, 4, 32])))
            return "random bytes %s at %d" % (ins[:8].hex(), at), b[:at] + ins + b[at:]
        if op == "truncate":
            at = rng.randrange(len(text))
            return "truncated at byte %d" % at, text[:at]
        if op == "dup" and scal:
            i = rng.choice(scal)
            k = lines[i].split(":", 1)[0]
            lines.insert(i + 1, k + ": 7")
            return "duplicate key %s" % k.strip(), "\n".join(lines)
        if op == "indent" and body:
            i = rng.choice(body)
            d = rng.choice([-2, -1, 1, 2, 3])
            l = lines[i]
            lines[i] = l[min(-d, len(l) - len(l.lstrip())):] if d < 0 else " " * d + l
            return "indent line %d by %+d" % (i + 1, d), "\n".join(lines)
        if op == "tab" and body:
            i = rng.choice(body)
            lines[i] = "\t" + lines[i].lstrip()
            return "tab indent line %d" % (i + 1), "\n".join(lines)
        if op == "alias" and scal:
            i = rng.choice(scal)
            k, v = lines[i].split(":", 1)
            form = rng.choice(["undefined", "anchor", "self"])
            if form == "undefined":
                lines[i] = k + ": *nowhere"
            elif form == "anchor":
                lines[i] = k + ": &anc" + v
                j = rng.choice(scal)
                lines[j] = lines[j].split(":", 1)[0] + ": *anc"
            else:
                lines[i] = k + ": &s [*s]"
            return "alias (%s) at %s" % (form, k.strip()), "\n".join(lines)
        at = rng.randrange(len(text))
        return "truncated at byte %d" % at, text[:at]

    def gen_yaml(self):
        d = os.path.join(self.tree, "configs", "validation")
        count = self.a.count.get("yaml", 250)
        special = []
        ct = open(self.base_file("ct")).read()
        big_keys = "description:\n" + "".join("  k%d: %d\n" % (i, i) for i in range(200000))
        laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
            "%s: &%s [%s]\n" % (chr(98 + i), chr(98 + i), ", ".join(["*" + chr(97 + i)] * 10)) for i in range(8))
        fifo = self.mkfifo(os.path.join(self.out, "fifos", "case.fifo"))
        special += [
            ("empty file", ""),
            ("only a comment", "# nothing\n"),
            ("a scalar document", "42\n"),
            ("a list document", "- 1\n- 2\n"),
            ("null document", "~\n"),
            ("second document", ct + "\n---\nname: second\n"),
            ("recursive alias in description", ct + "\ndescription: &a [*a]\n"),
            ("alias bomb (10^9 nodes)", ct + "\n" + laughs),
            ("merge key with alias", ct.replace("rotors:\n  rotor:\n", "defaults: &d {blades: 3}\nrotors:\n  rotor:\n    <<: *d\n", 1)),
            ("200000-key map", ct + "\n" + big_keys),
            ("nesting 100 levels (flow)", ct + "\ndescription: " + "[" * 100 + "]" * 100 + "\n"),
            ("nesting 10000 levels (flow)", ct + "\ndescription: " + "[" * 10000 + "]" * 10000 + "\n"),
            ("nesting 200 levels (block)", ct + "\ndescription:\n" + "".join(" " * i + "k:\n" for i in range(1, 201)) + " " * 201 + "k: 1\n"),
            ("file of 5 MiB (comment)", ct + "#" + "x" * (5 << 20) + "\n"),
            ("extends: /dev/zero", "extends: /dev/zero\nname: x\n"),
            ("extends: /dev/null", "extends: /dev/null\nname: x\n"),
            ("extends: a FIFO", "extends: %s\nname: x\n" % fifo),
            ("extends: a directory", "extends: %s\nname: x\n" % d),
            ("extends: itself", "extends: audit_self.yaml\nname: x\n"),
            ("extends: missing file", "extends: no_such_file.yaml\nname: x\n"),
            ("extends: a list", "extends: [caradonna_tung_hover.yaml]\nname: x\n"),
            ("extends: a map", "extends: {a: 1}\nname: x\n"),
            ("extends: empty string", "extends: ''\nname: x\n"),
            ("extends: binary file", "extends: ../../data/airfoils/naca0012.c81\nname: x\n"),
            ("remove: a scalar", "extends: caradonna_tung_hover.yaml\nremove: blade.stations\n"),
            ("remove: a map", "extends: caradonna_tung_hover.yaml\nremove: {blade: 1}\n"),
            ("remove: unknown key", "extends: caradonna_tung_hover.yaml\nremove: [blade.nothing]\n"),
            ("remove: required key", "extends: caradonna_tung_hover.yaml\nremove: [rotors.rotor.radius]\n"),
            ("remove: everything", "extends: caradonna_tung_hover.yaml\nremove: [rotors, blade, wake, trim, time, flight]\n"),
            ("quick: a list", ct + "\nquick: [1, 2]\n"),
            ("quick: a scalar", ct + "\nquick: 3\n"),
            ("quick: unknown key", ct + "\nquick:\n  time.nothing: 3\n"),
            ("quick: nested map", ct + "\nquick:\n  time: {revolutions: 2}\n"),
            ("invalid UTF-8 in name", ct.encode().replace(b"name: caradonna_tung_hover_8deg", b"name: bad\xff\xfe\x80name")),
            ("control characters in name", ct.replace("name: caradonna_tung_hover_8deg", "name: \"a\\u0001\\u001b[31mred\\u0000b\"")),
            ("quote and backslash in name", ct.replace("name: caradonna_tung_hover_8deg", "name: 'a\"b\\\\c'")),
            ("UTF-8 BOM", "\ufeff" + ct),
            ("CRLF line ends", ct.replace("\n", "\r\n")),
            ("NUL byte in a value", ct.encode().replace(b"blades: 2", b"blades: 2\x00")),
            ("unterminated quote", ct.replace("name: caradonna_tung_hover_8deg", "name: \"abc")),
            ("unclosed flow sequence", ct.replace("hub: [0, 0, 0]", "hub: [0, 0, 0")),
            ("hub of 2 values", ct.replace("hub: [0, 0, 0]", "hub: [0, 0]")),
            ("hub of 4 values", ct.replace("hub: [0, 0, 0]", "hub: [0, 0, 0, 0]")),
            ("hub with nan", ct.replace("hub: [0, 0, 0]", "hub: [.nan, 0, 0]")),
            ("hub with 1e308", ct.replace("hub: [0, 0, 0]", "hub: [1e308, 0, 1e308]")),
            ("hub as string", ct.replace("hub: [0, 0, 0]", "hub: origin")),
            ("rotor named with dots", ct.replace("  rotor:\n", "  ro.tor:\n", 1)),
            ("rotor named empty", ct.replace("  rotor:\n", "  '':\n", 1)),
            ("two rotors same hub", ct.replace("rotors:\n", "rotors:\n  r2:\n    hub: [0, 0, 0]\n    rotation: cw\n    rpm: 1250\n    blades: 2\n    radius: 1.143\n    chord: 0.1905\n    airfoil: ../../data/airfoils/naca0012.csv\n", 1)),
            ("rotors: empty map", re.sub(r"rotors:\n(  .*\n|    .*\n)+", "rotors: {}\n", ct)),
            ("rotors: a list", ct.replace("rotors:\n  rotor:\n", "rotors:\n  - rotor:\n", 1)),
            ("anchors on block and override", ct.replace("rotors:\n  rotor:\n", "rotors:\n  rotor: &r\n", 1) + "extra_rotor: *r\n"),
        ]
        for i, (desc, text) in enumerate(special):
            name = "audit_self.yaml" if desc == "extends: itself" else "audit_special_%03d.yaml" % i
            p = self.write(os.path.join(d, name), text)
            self.run_try("yaml", desc, p)
        # quick: blocks only apply with --quick
        for i, (desc, text) in enumerate(special):
            if desc.startswith("quick:"):
                self.run_try("yaml", desc + " (with --quick)", os.path.join(d, "audit_special_%03d.yaml" % i),
                             extra=["--quick"])
        # the case path itself
        self.run_try("yaml", "case path /dev/zero", "/dev/zero")
        self.run_try("yaml", "case path a FIFO", fifo)
        self.run_try("yaml", "case path a directory", d)
        self.run_try("yaml", "case path missing", os.path.join(d, "no_such.yaml"))
        names = list(BASES)
        for i in range(max(0, count - len(special) - 4)):
            b = names[i % len(names)]
            src = self.base_file(b)
            text = open(src).read()
            desc, new = self.yaml_mutants(text)
            p = self.write(os.path.join(os.path.dirname(src), "audit_mut_%04d.yaml" % i), new)
            self.run_try("yaml", "%s: %s" % (b, desc), p)

    # -- set -----------------------------------------------------------------------------------
    def describe(self, what):
        p = subprocess.run([self.exe, "describe", what, "--json"], capture_output=True, text=True, timeout=60)
        objs, s, i = [], p.stdout, 0
        dec = json.JSONDecoder()
        while True:
            while i < len(s) and s[i].isspace():
                i += 1
            if i >= len(s):
                break
            o, i = dec.raw_decode(s, i)
            objs.append(o)
        return objs

    def gen_set(self):
        count = self.a.count.get("set", 250)
        blocks = {o["type"]: o for o in self.describe("case")}
        # block -> (base, key prefix, extra sets)
        targets = [
            ("flight", "ct", "flight.", []), ("reference", "sphere", "reference.", []),
            ("rotors.<name>", "ct", "rotors.rotor.", []), ("time", "ct", "time.", []),
            ("output", "ct", "output.", []),
        ]
        types = [("blade_element", "ct", "blade.", []), ("weissinger_l", "wl", "blade.", []),
                 ("uniform_inflow", "ct", "wake.", []), ("prescribed_wake", "pw", "wake.", []),
                 ("vtm", "vtm", "wake.", []), ("vortex_panels", "sphere", "bodies.sphere.", []),
                 ("thrust", "coax", "trim.", []), ("fixed_controls", "ct", "trim.", [])]
        for t, b, pre, ex in types:
            try:
                for o in self.describe(t):
                    blocks[t] = o
            except (subprocess.SubprocessError, ValueError):
                pass
        targets += types
        cand = []
        for blk, base, pre, ex in targets:
            o = blocks.get(blk)
            if not o:
                continue
            for prm in o.get("parameters", []):
                typ = prm.get("type")
                if typ not in ("int", "double"):
                    continue
                vals = INT_VALUES if typ == "int" else DOUBLE_VALUES
                for v in vals:
                    cand.append((base, pre + prm["name"], typ, v, ex))
        # every key gets its most dangerous values first, the rest is sampled
        first = [c for c in cand if c[3] in ("2147483648", "1e308", "nan")]
        rest = [c for c in cand if c not in first]
        self.rng.shuffle(rest)
        chosen = first[:count] + rest[:max(0, count - len(first))]
        for base, key, typ, v, ex in chosen:
            self.run_try("set", "%s %s=%s (%s)" % (base, key, v, typ), self.base_file(base),
                         sets=list(ex) + ["%s=%s" % (key, v)])
        # a huge string and an empty value on a few keys
        for key in ["rotors.rotor.rpm", "time.steps_per_rev", "blade.stations", "name"]:
            self.run_try("set", "ct %s=<100k chars>" % key, self.base_file("ct"), sets=["%s=%s" % (key, "9" * 100000)])
            self.run_try("set", "ct %s= (empty)" % key, self.base_file("ct"), sets=["%s=" % key])
        for s in ["=3", "noequals", "a.b.c.d.e.f=1", "rotors.rotor=3", "rotors=[]", "time.revolutions=[1,2]",
                  "time.revolutions={a: 1}", "time.revolutions=*x", "time.revolutions=&a 3",
                  "time.revolutions=1e18", "time.steps=9223372036854775807", "rotors.rotor.blades=65",
                  "time.revolutions=2000000"]:
            self.run_try("set", "ct --set %s" % s[:40], self.base_file("ct"), sets=[s])

    # -- airfoil -------------------------------------------------------------------------------
    def gen_airfoil(self):
        d = os.path.join(self.out, "airfoil")
        csv_src = open(os.path.join(self.repo, "data", "airfoils", "naca0012.csv")).read()
        c81_src = open(os.path.join(self.repo, "data", "airfoils", "naca0012.c81")).read()
        lines = csv_src.split("\n")
        hdr = next(i for i, l in enumerate(lines) if l.startswith("mach,"))
        head, rows = lines[:hdr + 1], [l for l in lines[hdr + 1:] if l.strip()]
        mid = len(rows) // 2

        def rowmod(fn):
            return "\n".join(head + [fn(i, r) for i, r in enumerate(rows)]) + "\n"

        def cell(i, r, col, val, where=None):
            if (where is None and i == mid) or (where is not None and where(i)):
                f = r.split(",")
                f[col] = val
                return ",".join(f)
            return r
        rng = self.rng
        csvs = [
            ("csv: empty file", ""),
            ("csv: header only", "\n".join(head) + "\n"),
            ("csv: comments only", "# x\n# y\n"),
            ("csv: no header", "\n".join(rows) + "\n"),
            ("csv: missing cm column", "\n".join(head[:-1] + ["mach,alpha_deg,cl,cd"] + [",".join(r.split(",")[:4]) for r in rows]) + "\n"),
            ("csv: missing cd column", "\n".join(head[:-1] + ["mach,alpha_deg,cl,cm"] + [",".join(r.split(",")[:3] + r.split(",")[4:]) for r in rows]) + "\n"),
            ("csv: only alpha,cl", "\n".join(head[:-1] + ["alpha_deg,cl"] + [",".join(r.split(",")[1:3]) for r in rows]) + "\n"),
            ("csv: header renamed", "\n".join(head[:-1] + ["mach,alpha,CL,CD,CM"] + rows) + "\n"),
            ("csv: extra column", "\n".join(head[:-1] + ["mach,alpha_deg,cl,cd,cm,extra"] + [r + ",1" for r in rows]) + "\n"),
            ("csv: row with a missing field", rowmod(lambda i, r: ",".join(r.split(",")[:4]) if i == mid else r)),
            ("csv: row with an extra field", rowmod(lambda i, r: r + ",9" if i == mid else r)),
            ("csv: non-numeric cl", rowmod(lambda i, r: cell(i, r, 2, "abc"))),
            ("csv: number with trailing junk", rowmod(lambda i, r: cell(i, r, 2, "0.5x"))),
            ("csv: empty cl field", rowmod(lambda i, r: cell(i, r, 2, ""))),
            ("csv: nan cl", rowmod(lambda i, r: cell(i, r, 2, "nan"))),
            ("csv: inf cd", rowmod(lambda i, r: cell(i, r, 3, "inf"))),
            ("csv: -inf cm", rowmod(lambda i, r: cell(i, r, 4, "-inf"))),
            ("csv: nan alpha", rowmod(lambda i, r: cell(i, r, 1, "nan"))),
            ("csv: nan mach", rowmod(lambda i, r: cell(i, r, 0, "nan"))),
            ("csv: cl = 1e300 everywhere", rowmod(lambda i, r: cell(i, r, 2, "1e300", lambda i: True))),
            ("csv: cl = 1e300 in one row", rowmod(lambda i, r: cell(i, r, 2, "1e300"))),
            ("csv: cl = 1e308 everywhere", rowmod(lambda i, r: cell(i, r, 2, "1e308", lambda i: True))),
            ("csv: cd = 1e300 everywhere", rowmod(lambda i, r: cell(i, r, 3, "1e300", lambda i: True))),
            ("csv: cl = 1e6 everywhere", rowmod(lambda i, r: cell(i, r, 2, "1e6", lambda i: True))),
            ("csv: negative cd everywhere", rowmod(lambda i, r: cell(i, r, 3, "-0.5", lambda i: True))),
            ("csv: negative cd in one row", rowmod(lambda i, r: cell(i, r, 3, "-0.01"))),
            ("csv: non-increasing alpha (swap)", "\n".join(head + rows[:mid] + [rows[mid + 1], rows[mid]] + rows[mid + 2:]) + "\n"),
            ("csv: duplicate alpha", "\n".join(head + rows[:mid] + [rows[mid]] + rows[mid:]) + "\n"),
            ("csv: reversed rows", "\n".join(head + rows[::-1]) + "\n"),
            ("csv: alpha only -10..10", "\n".join(head + [r for r in rows if abs(float(r.split(",")[1])) <= 10]) + "\n"),
            ("csv: a single row", "\n".join(head + [rows[mid]]) + "\n"),
            ("csv: two rows", "\n".join(head + rows[mid:mid + 2]) + "\n"),
            ("csv: alpha 1e6 in last row", rowmod(lambda i, r: cell(i, r, 1, "1e6", lambda i: i == len(rows) - 1))),
            ("csv: mach 1e300", rowmod(lambda i, r: cell(i, r, 0, "1e300", lambda i: True))),
            ("csv: mach -1", rowmod(lambda i, r: cell(i, r, 0, "-1", lambda i: True))),
            ("csv: mach 0", rowmod(lambda i, r: cell(i, r, 0, "0", lambda i: True))),
            ("csv: two machs, second incomplete", "\n".join(head + rows + [r.replace("0.3,", "0.5,", 1) for r in rows[:10]]) + "\n"),
            ("csv: truncated mid-line", csv_src[:len(csv_src) // 2 + 7]),
            ("csv: truncated mid-file at line end", "\n".join(head + rows[:mid]) + "\n"),
            ("csv: binary garbage", bytes(rng.randrange(256) for _ in range(4096))),
            ("csv: random bytes inserted", csv_src.encode()[:5000] + bytes(rng.randrange(256) for _ in range(16)) + csv_src.encode()[5000:]),
            ("csv: NUL bytes", csv_src.encode().replace(b"\n0.3,0.0,", b"\n0.3,0\x00.0,")),
            ("csv: CRLF", csv_src.replace("\n", "\r\n")),
            ("csv: semicolons", csv_src.replace(",", ";")),
            ("csv: a 1 MB line", "\n".join(head + [rows[0] + "," * (1 << 20)] + rows[1:]) + "\n"),
            ("csv: 17 MiB file", csv_src + ("#" + "x" * 1023 + "\n") * (17 << 10)),
        ]
        c = c81_src.split("\n")
        c81s = [
            ("c81: empty", ""),
            ("c81: header only", c[0] + "\n"),
            ("c81: truncated after mach line", "\n".join(c[:2]) + "\n"),
            ("c81: truncated in CL", "\n".join(c[:60]) + "\n"),
            ("c81: truncated in CD", "\n".join(c[:150]) + "\n"),
            ("c81: truncated mid-line", c81_src[: len(c81_src) * 3 // 4 + 3]),
            ("c81: counts 999", c[0].replace("198 198 198", "999 999 999") + "\n" + "\n".join(c[1:])),
            ("c81: counts 0", c[0].replace("198 198 198", "  0  0  0") + "\n" + "\n".join(c[1:])),
            ("c81: counts -1", c[0].replace("198 198 198", " -1 -1 -1") + "\n" + "\n".join(c[1:])),
            ("c81: count 2147483648", c[0][:30] + " 2147483648 198 198\n" + "\n".join(c[1:])),
            ("c81: non-numeric value", "\n".join(c[:10] + [c[10][:7] + "  abc  "] + c[11:])),
            ("c81: nan value", "\n".join(c[:10] + [c[10][:7] + "    nan"] + c[11:])),
            ("c81: inf value", "\n".join(c[:10] + [c[10][:7] + "    inf"] + c[11:])),
            ("c81: huge value 1e300", "\n".join(c[:10] + [c[10][:7] + " 1e300"] + c[11:])),
            ("c81: negative cd", self._c81_neg_cd(c)),
            ("c81: non-increasing alpha", "\n".join(c[:10] + [c[11], c[10]] + c[12:])),
            ("c81: mach count mismatch", c[0] + "\n        0.3000 0.5000\n" + "\n".join(c[2:])),
            ("c81: binary garbage", bytes(rng.randrange(256) for _ in range(8192))),
            ("c81: random bytes inserted", c81_src.encode()[:3000] + bytes(rng.randrange(256) for _ in range(16)) + c81_src.encode()[3000:]),
            ("c81: CRLF", c81_src.replace("\n", "\r\n")),
        ]
        fifo = self.mkfifo(os.path.join(d, "table_fifo.csv"))
        os.makedirs(os.path.join(d, "dir.csv"), exist_ok=True)
        paths = [(desc, self.write(os.path.join(d, "t%03d.%s" % (i, "csv" if desc.startswith("csv") else "c81")), data))
                 for i, (desc, data) in enumerate(csvs + c81s)]
        if os.path.lexists(os.path.join(d, "link_zero.csv")):
            os.remove(os.path.join(d, "link_zero.csv"))
        os.symlink("/dev/zero", os.path.join(d, "link_zero.csv"))
        paths += [("path /dev/zero", "/dev/zero"), ("path /dev/null", "/dev/null"), ("path a FIFO", fifo),
                  ("path a directory", os.path.join(d, "dir.csv")), ("path missing", os.path.join(d, "none.csv")),
                  ("path symlink to /dev/zero", os.path.join(d, "link_zero.csv")),
                  ("path /proc/self/mem", "/proc/self/mem"), ("path /dev/urandom", "/dev/urandom")]
        for i, (desc, p) in enumerate(paths):
            base = "wl" if i % 4 == 3 else "ct"
            self.run_try("airfoil", "%s (%s)" % (desc, base), self.base_file(base),
                         sets=["rotors.rotor.airfoil=%s" % p])
        # a relative table path on --set (documented as an error) and one through the case file
        self.run_try("airfoil", "--set relative airfoil path", self.base_file("ct"),
                     sets=["rotors.rotor.airfoil=../../data/airfoils/naca0012.c81"])

    @staticmethod
    def _c81_neg_cd(c):
        # C81: header (A30, 6I2: ML NL MD ND MM NM), then the CL block (Mach line, NL rows), the
        # CD block (Mach line, ND rows), the CM block. Make one CD row negative.
        nl = int(c[0][32:34]) if c[0][30:34].strip().isdigit() else 98
        out = list(c)
        i = 1 + 1 + nl + 1 + nl // 2          # header, CL Mach line, CL rows, CD Mach line, mid CD
        out[i] = out[i][:7] + "-0.5000"
        return "\n".join(out)

    # -- mesh ----------------------------------------------------------------------------------
    @staticmethod
    def icosphere(sub=1, r=0.5):
        t = (1 + 5 ** 0.5) / 2
        v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
        f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
             (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
             (8, 6, 7), (9, 8, 1)]
        v = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in v]
        for _ in range(sub):
            cache, nf = {}, []

            def mid(a, b):
                k = (min(a, b), max(a, b))
                if k not in cache:
                    p = [(v[a][i] + v[b][i]) / 2 for i in range(3)]
                    n = math.sqrt(sum(x * x for x in p))
                    v.append(tuple(x / n for x in p))
                    cache[k] = len(v) - 1
                return cache[k]
            for a, b, c in f:
                ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
                nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
            f = nf
        return [tuple(r * x for x in p) for p in v], f

    @staticmethod
    def stl_ascii(v, f, fmt="%.9g"):
        out = ["solid audit"]
        for a, b, c in f:
            out += ["  facet normal 0 0 0", "    outer loop"]
            for i in (a, b, c):
                out.append("      vertex " + " ".join(fmt % x if isinstance(x, float) else str(x) for x in v[i]))
            out += ["    endloop", "  endfacet"]
        out.append("endsolid audit")
        return "\n".join(out) + "\n"

    @staticmethod
    def stl_binary(v, f, count=None, header=b"binary audit"):
        data = header.ljust(80, b" ")[:80] + struct.pack("<I", len(f) if count is None else count)
        for a, b, c in f:
            data += struct.pack("<3f", 0, 0, 0)
            for i in (a, b, c):
                data += struct.pack("<3f", *v[i])
            data += b"\0\0"
        return data

    @staticmethod
    def obj(v, f):
        return "".join("v %.9g %.9g %.9g\n" % p for p in v) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f)

    def gen_mesh(self):
        d = os.path.join(self.out, "mesh")
        v, f = self.icosphere(1)          # 80 triangles, closed
        v2, f2 = self.icosphere(2)        # 320
        half = [t for t in f2 if sum(v2[i][2] for i in t) > 0]
        nanv = list(v)
        nanv[3] = (float("nan"), 0.0, 0.0)
        infv = list(v)
        infv[3] = (float("inf"), 0.0, 0.0)
        hugev = [tuple(x * 1e300 for x in p) for p in v]
        big30 = [tuple(x * 1e30 for x in p) for p in v]
        tiny = [tuple(x * 1e-300 for x in p) for p in v]
        degen = [(a, a, b) for a, b, c in f]
        flat = [(p[0], p[1], 0.0) for p in v]
        asc = self.stl_ascii(v, f)
        binm = self.stl_binary(v, f)
        objm = self.obj(v, f)
        rng = self.rng
        v4, f4 = self.icosphere(4)        # 5120 triangles
        v3, f3 = self.icosphere(3)        # 1280, a second sphere beside the first: 6400 > 6000
        n4 = len(v4)
        v4 = v4 + [(x + 3.0, y, z) for x, y, z in v3]
        many = f4 + [(a + n4, b + n4, c + n4) for a, b, c in f3]
        meshes = [
            ("stl ascii: valid icosphere (control)", "stl", asc),
            ("stl binary: valid icosphere (control)", "stl", binm),
            ("obj: valid icosphere (control)", "obj", objm),
            ("stl ascii: empty", "stl", ""),
            ("stl ascii: 'solid x' only", "stl", "solid x\n"),
            ("stl ascii: no facets", "stl", "solid x\nendsolid x\n"),
            ("stl ascii: truncated mid-facet", "stl", asc[: len(asc) // 2]),
            ("stl ascii: truncated mid-number", "stl", asc[: asc.index("vertex", 2000) + 12]),
            ("stl ascii: missing endloop", "stl", asc.replace("    endloop\n", "", 1)),
            ("stl ascii: 2 vertices in a facet", "stl", re.sub(r"(      vertex [^\n]*\n)(      vertex [^\n]*\n)(      vertex [^\n]*\n)", r"\1\2", asc, count=1)),
            ("stl ascii: 4 vertices in a facet", "stl", re.sub(r"(      vertex [^\n]*\n)", r"\1\1", asc, count=1)),
            ("stl ascii: nan coordinate", "stl", self.stl_ascii(nanv, f)),
            ("stl ascii: inf coordinate", "stl", self.stl_ascii(infv, f)),
            ("stl ascii: 1e300 coordinates", "stl", self.stl_ascii(hugev, f)),
            ("stl ascii: 1e30 coordinates", "stl", self.stl_ascii(big30, f)),
            ("stl ascii: 1e-300 coordinates", "stl", self.stl_ascii(tiny, f)),
            ("stl ascii: all degenerate", "stl", self.stl_ascii(v, degen)),
            ("stl ascii: half degenerate", "stl", self.stl_ascii(v, f[:40] + degen[40:])),
            ("stl ascii: flat (zero volume)", "stl", self.stl_ascii(flat, f)),
            ("stl ascii: non-closed (hemisphere)", "stl", self.stl_ascii(v2, half)),
            ("stl ascii: one triangle", "stl", self.stl_ascii(v, f[:1])),
            ("stl ascii: duplicated triangles", "stl", self.stl_ascii(v, f + f)),
            ("stl ascii: inverted orientation", "stl", self.stl_ascii(v, [(a, c, b) for a, b, c in f])),
            ("stl ascii: non-numeric vertex", "stl", asc.replace("vertex", "vertex x", 1)),
            ("stl ascii: unknown keyword", "stl", asc.replace("endloop", "endloopx", 1)),
            ("stl ascii: too many panels (6400)", "stl", self.stl_ascii(v4, many)),
            ("stl binary: count larger than data", "stl", self.stl_binary(v, f, count=len(f) + 1)),
            ("stl binary: count smaller than data", "stl", self.stl_binary(v, f, count=len(f) - 1)),
            ("stl binary: count 0", "stl", self.stl_binary(v, [], count=0)),
            ("stl binary: count 0xFFFFFFFF", "stl", self.stl_binary(v, f, count=0xFFFFFFFF)),
            ("stl binary: truncated", "stl", binm[: len(binm) - 25]),
            ("stl binary: header only", "stl", binm[:84]),
            ("stl binary: shorter than header", "stl", binm[:50]),
            ("stl binary: nan coordinate", "stl", self.stl_binary(nanv, f)),
            ("stl binary: 3e38 coordinates", "stl", self.stl_binary([tuple(x * 6e38 for x in p) for p in v], f)),
            ("stl binary: one triangle", "stl", self.stl_binary(v, f[:1])),
            ("stl binary: header starting 'solid'", "stl", self.stl_binary(v, f, header=b"solid binary")),
            ("stl binary: random bytes", "stl", bytes(rng.randrange(256) for _ in range(84 + 50 * 40))),
            ("obj: face index out of range", "obj", objm + "f 1 2 999\n"),
            ("obj: face index 0", "obj", objm + "f 0 1 2\n"),
            ("obj: negative (relative) index", "obj", objm.replace("f 1 ", "f -1 ", 1)),
            ("obj: negative index too far", "obj", objm + "f -1 -2 -99999\n"),
            ("obj: index 2147483648", "obj", objm + "f 1 2 2147483648\n"),
            ("obj: index 9223372036854775808", "obj", objm + "f 1 2 9223372036854775808\n"),
            ("obj: v/vt/vn face syntax", "obj", re.sub(r"f (\d+) (\d+) (\d+)", r"f \1/1/1 \2//2 \3/3", objm)),
            ("obj: quads and pentagons", "obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nf 1 2 3 4\nf 1 2 3 4 5\n"),
            ("obj: two-vertex face", "obj", objm + "f 1 2\n"),
            ("obj: vertices only", "obj", "".join("v %.6g %.6g %.6g\n" % p for p in v)),
            ("obj: nan vertex", "obj", self.obj(nanv, f)),
            ("obj: 1e300 vertices", "obj", self.obj(hugev, f)),
            ("obj: one face", "obj", self.obj(v, f[:1])),
            ("obj: all degenerate", "obj", self.obj(v, degen)),
            ("obj: non-numeric vertex", "obj", objm.replace("v ", "v a ", 1)),
            ("obj: truncated", "obj", objm[: len(objm) * 2 // 3]),
            ("obj: binary garbage", "obj", bytes(rng.randrange(256) for _ in range(4096))),
        ]
        os.makedirs(d, exist_ok=True)
        items = []
        for i, (desc, ext, data) in enumerate(meshes):
            items.append((desc, self.write(os.path.join(d, "m%03d.%s" % (i, ext)), data), []))
        fifo = self.mkfifo(os.path.join(d, "fifo.stl"))
        os.makedirs(os.path.join(d, "dir.stl"), exist_ok=True)
        sparse = os.path.join(d, "sparse_65MiB.stl")
        with open(sparse, "wb") as fh:
            fh.write(b"solid x\n")
            fh.truncate(65 << 20)
        good = items[0][1]
        many_path = [p for desc, p, _ in items if "too many panels" in desc][0]
        items += [("path /dev/zero (as .stl name via link)", self._link(d, "zero.stl", "/dev/zero"), []),
                  ("path a FIFO", fifo, []), ("path a directory", os.path.join(d, "dir.stl"), []),
                  ("path missing", os.path.join(d, "none.stl"), []), ("path 65 MiB sparse file", sparse, []),
                  ("path unknown extension", self.write(os.path.join(d, "mesh.xyz"), asc), []),
                  ("valid mesh, mesh_scale 1e-300", good, ["mesh_scale: 1e-300"]),
                  ("valid mesh, mesh_scale 1e300", good, ["mesh_scale: 1e300"]),
                  ("6400 panels with max_panels 2147483647 (RLIMIT_AS 1 GiB)", many_path, ["max_panels: 2147483647"]),
                  ("valid mesh, kutta_edge_angle_deg 90", good, ["kutta_edge_angle_deg: 90"]),
                  ("valid mesh, wake_mode shed, kutta 89", good, ["wake_mode: shed", "kutta_edge_angle_deg: 89"])]
        for i, (desc, path, extra) in enumerate(items):
            case = os.path.join(d, "case_%03d.yaml" % i)
            self.write(case, "name: audit_mesh_%d\nreference:\n  radius: 1.0\n  tip_speed: 200\nflight:\n  speed: 20\n"
                             "time:\n  steps: 2\n  dt: 0.01\nbodies:\n  body:\n    type: vortex_panels\n"
                             "    geometry: mesh\n    mesh_file: %s\n%s" % (i, path, "".join("    %s\n" % e for e in extra)))
            self.run_try("mesh", desc, case, mem_mb=1024 if "1 GiB" in desc else None)

    @staticmethod
    def _corrupt_relocation(data):
        """A copy whose first .rela.dyn entry points far outside the library (r_offset += 0x540000)."""
        shoff, = struct.unpack_from("<Q", data, 0x28)
        shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
        if shoff + shnum * shentsize > len(data):
            return None
        secs = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]
        stroff = secs[shstrndx][4]
        for name, typ, _flags, _addr, off, size, *_ in secs:
            nm = data[stroff + name: data.index(b"\0", stroff + name)]
            if nm == b".rela.dyn" and typ == 4 and size >= 24:
                b = bytearray(data)
                r_offset, = struct.unpack_from("<Q", b, off)
                struct.pack_into("<Q", b, off, r_offset + 0x540000)
                return bytes(b)
        return None

    @staticmethod
    def _link(d, name, target):
        p = os.path.join(d, name)
        if os.path.lexists(p):
            os.remove(p)
        os.symlink(target, p)
        return p

    # -- plugin --------------------------------------------------------------------------------
    def gen_plugin(self):
        d = os.path.join(self.out, "plugin")
        libs = os.path.join(d, "libs")
        os.makedirs(libs, exist_ok=True)
        real = os.path.join(self.plugin_dir, "libblade_element.so")
        data = open(real, "rb").read()
        rng = self.rng
        bad = []

        def lib(name, content):
            p = os.path.join(libs, name)
            self.write(p, content)
            bad.append((name, p))
        for frac in (0.1, 0.5, 0.9, 0.999):
            lib("libtrunc%03d.so" % int(frac * 1000), data[: int(len(data) * frac)])
        lib("libhead64.so", data[:64])
        lib("librandom.so", bytes(rng.randrange(256) for _ in range(8192)))
        lib("libelfrandom.so", data[:16] + bytes(rng.randrange(256) for _ in range(8192)))
        lib("libempty.so", b"")
        lib("libtext.so", "this is not a library\n")
        lib("libldscript.so", "/* GNU ld script */\nGROUP ( /lib/x86_64-linux-gnu/libc.so.6 )\n")
        shoff = bytearray(data)
        shoff[0x28:0x30] = struct.pack("<Q", 0x7FFFFFFFFFFFFFF0)
        lib("libbadshoff.so", bytes(shoff))
        mach = bytearray(data)
        mach[18:20] = struct.pack("<H", 0x28)
        lib("libarm.so", bytes(mach))
        phoff = bytearray(data)
        phoff[0x20:0x28] = struct.pack("<Q", 0x7FFFFFFFFFFFFFF0)
        lib("libbadphoff.so", bytes(phoff))
        flip = bytearray(data)
        for _ in range(64):
            flip[rng.randrange(64, len(flip))] ^= 0xFF
        lib("libbitflip.so", bytes(flip))
        rel = self._corrupt_relocation(data)
        if rel:
            lib("libbadreloc.so", rel)
        lib("libcopy_blade_element.so", data)  # a second copy registering the same types
        libm = "/usr/lib/x86_64-linux-gnu/libm.so.6"
        if os.path.exists(libm):
            lib("libm_copy.so", open(libm, "rb").read())
        lib("libtrue_exe.so", open("/bin/true", "rb").read())
        for fx in ("libstale_abi_plugin.so", "libmisaligned_plugin.so"):
            p = os.path.join(self.build, "tests", "fixtures", fx)
            if os.path.exists(p):
                bad.append((fx, p))
        fifo = self.mkfifo(os.path.join(libs, "libfifo.so"))
        bad.append(("libfifo.so (FIFO)", fifo))
        os.makedirs(os.path.join(libs, "libdir.so"), exist_ok=True)
        bad.append(("libdir.so (directory)", os.path.join(libs, "libdir.so")))
        bad.append(("libzero.so -> /dev/zero", self._link(libs, "libzero.so", "/dev/zero")))
        bad.append(("libdangling.so (dangling link)", self._link(libs, "libdangling.so", os.path.join(libs, "nothing"))))
        ct = self.base_file("ct")
        for name, p in bad:
            # in a case's plugins: list
            case = self.write(os.path.join(d, "case_%s.yaml" % re.sub(r"\W", "_", name)),
                              "extends: %s\nplugins: [%s]\n" % (ct, p))
            self.run_try("plugin", "plugins: [%s] run" % name, case)
            self.cmd_try("plugin", "plugins: [%s] check" % name, ["check", case])
            # alone in a ROTORLAB_PLUGIN_PATH directory
            pd = os.path.join(d, "path_" + re.sub(r"\W", "_", name))
            os.makedirs(pd, exist_ok=True)
            target = os.path.join(pd, os.path.basename(p))
            if not os.path.lexists(target):
                if stat.S_ISFIFO(os.lstat(p).st_mode):
                    os.mkfifo(target)
                elif os.path.islink(p):
                    os.symlink(os.readlink(p), target)
                elif os.path.isdir(p):
                    os.makedirs(target)
                else:
                    shutil.copy(p, target)
            env = {"ROTORLAB_PLUGIN_PATH": pd}
            self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH with %s: plugins" % name, ["plugins"], env=env)
            self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH with %s: describe" % name, ["describe", "blade_element", "--json"], env=env)
            self.run_try("plugin", "ROTORLAB_PLUGIN_PATH with %s: run" % name, ct, env=env)
        # relative paths
        stale = os.path.join(self.build, "tests", "fixtures", "libstale_abi_plugin.so")
        cwd = os.path.join(d, "cwd")
        os.makedirs(cwd, exist_ok=True)
        if os.path.exists(stale):
            shutil.copy(stale, os.path.join(cwd, "librel.so"))
        casedir = os.path.join(d, "casedir")
        relcase = self.write(os.path.join(casedir, "rel.yaml"), "extends: %s\nplugins: [librel.so]\n" % ct)
        relquick = self.write(os.path.join(casedir, "relquick.yaml"), "extends: %s\nquick:\n  plugins: [librel.so]\n" % ct)

        def not_cwd(t):
            return ["a relative plugin path was resolved against the current directory"] \
                if os.path.join(cwd, "librel.so") in t.stderr else []

        def path_ignored(t):
            return ["a relative ROTORLAB_PLUGIN_PATH entry was searched"] if "librel.so" in t.stderr else []
        self.run_try("plugin", "plugins: [librel.so] relative; the file only in the cwd", relcase, cwd=cwd, check=not_cwd)
        self.cmd_try("plugin", "check: plugins: [librel.so] relative; the file only in the cwd", ["check", relcase], cwd=cwd, check=not_cwd)
        self.run_try("plugin", "quick: plugins relative; the file only in the cwd", relquick, cwd=cwd, check=not_cwd, extra=["--quick"])
        self.run_try("plugin", "--set plugins=[librel.so] (relative on the command line)", ct, cwd=cwd, sets=["plugins=[librel.so]"], check=not_cwd)
        self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH=. (relative) holding a stale library", ["plugins"], cwd=cwd,
                     env={"ROTORLAB_PLUGIN_PATH": "."}, check=path_ignored)
        self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH='' and ':::'", ["plugins"], env={"ROTORLAB_PLUGIN_PATH": ":::"})
        self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH a file", ["plugins"], env={"ROTORLAB_PLUGIN_PATH": real})
        self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH /dev/zero", ["plugins"], env={"ROTORLAB_PLUGIN_PATH": "/dev/zero"})
        self.cmd_try("plugin", "ROTORLAB_PLUGIN_PATH 100k chars", ["plugins"], env={"ROTORLAB_PLUGIN_PATH": "/" + "a" * 100000})
        self.cmd_try("plugin", "LD_LIBRARY_PATH with the stale library (must be ignored)", ["plugins"],
                     env={"LD_LIBRARY_PATH": cwd})
        for desc, text in [("plugins: a scalar", "plugins: librel.so\n"), ("plugins: a number", "plugins: 42\n"),
                           ("plugins: nested list", "plugins: [[a.so]]\n"), ("plugins: empty string", "plugins: ['']\n"),
                           ("plugins: a map", "plugins: {a: b}\n"), ("plugins: the kernel plugin dir", "plugins: [%s]\n" % self.plugin_dir),
                           ("plugins: a real plugin again", "plugins: [%s]\n" % real),
                           ("plugins: /dev/zero", "plugins: [/dev/zero]\n")]:
            case = self.write(os.path.join(casedir, "p_%s.yaml" % re.sub(r"\W", "_", desc)), "extends: %s\n%s" % (ct, text))
            self.run_try("plugin", desc, case)
        self.cmd_try("plugin", "describe unknown type", ["describe", "no_such_type", "--json"])
        self.cmd_try("plugin", "describe 100k-char type", ["describe", "x" * 100000])

    # -- kill / disk ---------------------------------------------------------------------------
    def gen_kill(self):
        d = os.path.join(self.out, "kill")
        os.makedirs(d, exist_ok=True)
        ct = self.base_file("ct")
        vtm = self.base_file("vtm")
        long_ct = ["time.revolutions=20000", "time.steps_per_rev=36"]

        def leftovers(t):
            out = t.out_dir
            p = []
            if out and os.path.isdir(out):
                for root, dirs, files in os.walk(out):
                    for fn in files:
                        full = os.path.join(root, fn)
                        if ".tmp" in fn and not t.killed and t.sig is None:
                            p.append("temporary file left: %s" % os.path.relpath(full, out))
                        try:
                            streamed = os.path.relpath(full, out) in ("loads.csv", os.path.join("wake", "history.csv"))
                            if os.path.getsize(full) == 0 and not os.path.islink(full) and not streamed \
                                    and not t.killed and t.sig is None:
                                p.append("zero-byte output: %s" % os.path.relpath(full, out))
                        except OSError:
                            pass
            return p

        for sig in (signal.SIGTERM, signal.SIGKILL, signal.SIGINT):
            for delay in (0.3, 1.0, 2.0):
                self.run_try("kill", "%s after %.2f s (ct, 720k steps)" % (sig.name, delay), ct, sets=long_ct,
                             kill=(sig, delay), check=leftovers)
        for sig in (signal.SIGTERM, signal.SIGKILL):
            self.run_try("kill", "%s after 1.5 s (vtm coarse, 12 revs)" % sig.name, vtm, sets=["time.revolutions=12"],
                         kill=(sig, 1.5), check=leftovers)
        # rerun into a killed run's directory: refused without --force, works with --force
        kd = os.path.join(d, "killed_then_rerun")
        shutil.rmtree(kd, ignore_errors=True)
        self.run_try("kill", "SIGKILL after 0.5 s into a fixed dir", ct, sets=long_ct, kill=(signal.SIGKILL, 0.5), out_dir=kd)
        self.run_try("kill", "rerun into the killed run's dir without --force", ct, out_dir=kd,
                     check=lambda t: [] if t.rc == 2 else ["a non-empty output directory was not refused"])
        self.run_try("kill", "rerun into the killed run's dir with --force", ct, out_dir=kd, extra=["--force"])
        # ulimit -f
        for lim in (0, 1024, 16384, 102400):
            for ign in (False, True):
                self.run_try("kill", "ulimit -f %d B, SIGXFSZ %s" % (lim, "ignored" if ign else "default"), ct,
                             sets=["time.revolutions=100"], fsize=lim, ignore_xfsz=ign, check=leftovers)
                self.r.tries[-1].expect_rows = 1 + 100 * 12
        self.run_try("kill", "ulimit -f 16 KiB, prescribed wake VTK, SIGXFSZ ignored", self.base_file("pw"),
                     fsize=16384, ignore_xfsz=True, check=leftovers)
        self.run_try("kill", "ulimit -f 64 KiB, vtm cells, SIGXFSZ ignored", vtm,
                     fsize=65536, ignore_xfsz=True, check=leftovers)
        # tiny tmpfs
        mnt = os.path.join(d, "tmpfs")
        os.makedirs(mnt, exist_ok=True)
        self.mounted = []
        ok = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt], capture_output=True, text=True)
        if ok.returncode == 0:
            self.mounted.append(mnt)
            for i, (desc, case, sets, fill) in enumerate([
                    ("tmpfs 64k, ct 100 revs (loads.csv outgrows it)", ct, ["time.revolutions=100"], 0),
                    ("tmpfs 64k nearly full, ct 3 revs", ct, [], 60 << 10),
                    ("tmpfs 64k nearly full, prescribed wake", self.base_file("pw"), [], 40 << 10),
                    ("tmpfs 64k, vtm coarse", vtm, [], 0),
                    ("tmpfs 64k, sphere body VTK", self.base_file("sphere"), [], 30 << 10),
                    ("tmpfs 64k, full (0 free), ct", ct, [], 64 << 10)]):
                sub = os.path.join(mnt, "r%d" % i)
                self.run_try("kill", desc, case, sets=sets, out_dir=sub, check=leftovers)
                t = self.r.tries[-1]
                t.prep = (mnt, fill)
                if case == ct:
                    t.expect_rows = 1 + (100 if sets else 3) * 12
            ro = os.path.join(d, "ro")
            os.makedirs(ro, exist_ok=True)
            if subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", ro]).returncode == 0:
                self.mounted.append(ro)
                self.run_try("kill", "output dir on a read-only mount", ct, out_dir=os.path.join(ro, "x"))
                self.r.tries[-1].argv[self.r.tries[-1].argv.index("-o") + 1] = os.path.join(ro, "x")
        else:
            self.note_tmpfs = "mount -t tmpfs failed: %s" % ok.stderr.strip()
        # unwritable and odd output paths, links
        outside = self.write(os.path.join(d, "outside", "target.txt"), "precious\n")
        os.makedirs(os.path.join(d, "outside", "blade_target"), exist_ok=True)
        self.write(os.path.join(d, "outside", "blade_target", "keep.txt"), "keep\n")

        def outside_intact(t):
            p = []
            if open(outside).read() != "precious\n":
                p.append("a file outside the output dir was overwritten through a link")
            if not os.path.exists(os.path.join(d, "outside", "blade_target", "keep.txt")):
                p.append("a directory outside the output dir was emptied through a link")
            return p + leftovers(t)

        odd = [("-o /proc/audit (cannot create)", "/proc/audit_rotorlab", [], None),
               ("-o an existing regular file", outside, [], None),
               ("-o below a regular file", os.path.join(outside, "sub"), [], None),
               ("-o /dev/full/x", "/dev/full/x", [], None),
               ("-o /dev/null", "/dev/null", [], None),
               ("-o empty string", "", [], None),
               ("-o path of 5000 chars", os.path.join(d, "x" * 255, "y" * 255, "z" * 4500), [], None)]
        for desc, path, extra, _ in odd:
            self.run_try("kill", desc, ct, out_dir=path, extra=extra, check=outside_intact)
            self.r.tries[-1].argv[self.r.tries[-1].argv.index("-o") + 1] = path
            self.r.tries[-1].out_dir = path if path and path.startswith(d) else None
        links = os.path.join(d, "links")
        shutil.rmtree(links, ignore_errors=True)
        os.makedirs(links)
        os.makedirs(os.path.join(links, "empty_target"))
        setups = [
            ("-o a link to an empty directory", "to_empty", lambda p: os.symlink(os.path.join(links, "empty_target"), p), []),
            ("-o a dangling link", "dangling", lambda p: os.symlink(os.path.join(links, "nowhere"), p), []),
            ("-o a link loop", "loop", lambda p: (os.symlink(p + "_b", p), os.symlink(p, p + "_b")), []),
            ("--force, summary.json a link to an outside file", "sumlink",
             lambda p: (os.makedirs(p), os.symlink(outside, os.path.join(p, "summary.json"))), ["--force"]),
            ("--force, loads.csv a link to an outside file", "loadslink",
             lambda p: (os.makedirs(p), os.symlink(outside, os.path.join(p, "loads.csv"))), ["--force"]),
            ("--force, config.yaml a link to an outside file", "cfglink",
             lambda p: (os.makedirs(p), os.symlink(outside, os.path.join(p, "config.yaml"))), ["--force"]),
            ("--force, blade/ a link to an outside directory", "bladelink",
             lambda p: (os.makedirs(p), os.symlink(os.path.join(d, "outside", "blade_target"), os.path.join(p, "blade"))), ["--force"]),
            ("--force, loads.csv a link to /dev/full", "devfull",
             lambda p: (os.makedirs(p), os.symlink("/dev/full", os.path.join(p, "loads.csv"))), ["--force"]),
            ("no --force, dir holds a stray file", "stray",
             lambda p: (os.makedirs(p), open(os.path.join(p, "notes.txt"), "w").write("x")), []),
            ("--force, dir holds a stray file (kept)", "stray_force",
             lambda p: (os.makedirs(p), open(os.path.join(p, "notes.txt"), "w").write("x")), ["--force"]),
            ("--force, blade/rotor.csv a link to the outside file", "bladefile",
             lambda p: (os.makedirs(os.path.join(p, "blade")), os.symlink(outside, os.path.join(p, "blade", "rotor.csv"))), ["--force"]),
        ]
        for desc, name, setup, extra in setups:
            p = os.path.join(links, name)
            setup(p)
            self.run_try("kill", desc, ct, out_dir=p, extra=extra, check=outside_intact)
            self.r.tries[-1].argv[self.r.tries[-1].argv.index("-o") + 1] = p

    # -- numeric -------------------------------------------------------------------------------
    def gen_numeric(self):
        ct, wl, pw, vtm, sph, coax = (self.base_file(b) for b in ("ct", "wl", "pw", "vtm", "sphere", "coax"))
        a = 340.29
        rpm_m = lambda m, r=1.143: m * a / r * 60 / (2 * math.pi)
        cases = [
            (ct, ["flight.density=1e-300"]), (ct, ["flight.density=1e-9"]), (ct, ["flight.density=1e9"]),
            (ct, ["flight.density=1e300"]), (wl, ["flight.density=1e300"]), (vtm, ["flight.density=1e9"]),
            (ct, ["flight.speed_of_sound=1e-3"]), (ct, ["flight.speed_of_sound=1e300"]),
            (ct, ["flight.kinematic_viscosity=1e300"]),
            (ct, ["rotors.rotor.rpm=1e-9"]), (ct, ["rotors.rotor.rpm=1e-3"]), (wl, ["rotors.rotor.rpm=1e-3"]),
            (ct, ["rotors.rotor.rpm=%.6f" % rpm_m(0.999)]), (wl, ["rotors.rotor.rpm=%.6f" % rpm_m(0.999)]),
            (ct, ["rotors.rotor.rpm=%.6f" % rpm_m(1.001)]),
            (ct, ["rotors.rotor.radius=1e-6", "rotors.rotor.root_cutout=1e-7", "rotors.rotor.chord=1e-7"]),
            (ct, ["rotors.rotor.radius=1000", "rotors.rotor.rpm=0.3", "rotors.rotor.chord=100"]),
            (ct, ["rotors.rotor.radius=1e6", "rotors.rotor.rpm=1e-4"]),
            (ct, ["rotors.rotor.root_cutout=1.14299"]), (wl, ["rotors.rotor.root_cutout=1.1"]),
            (ct, ["rotors.rotor.chord=1e-9"]), (ct, ["rotors.rotor.chord=1000"]), (wl, ["rotors.rotor.chord=10"]),
            (ct, ["rotors.rotor.collective_deg=89"]), (ct, ["rotors.rotor.collective_deg=-89"]),
            (wl, ["rotors.rotor.collective_deg=89"]), (wl, ["rotors.rotor.collective_deg=-89"]),
            (pw, ["rotors.rotor.collective_deg=89"]), (vtm, ["rotors.rotor.collective_deg=60"]),
            (ct, ["rotors.rotor.collective_deg=180"]), (ct, ["rotors.rotor.twist_deg=-89"]),
            (ct, ["rotors.rotor.twist_deg=1000"]),
            (ct, ["rotors.rotor.blades=64"]), (wl, ["rotors.rotor.blades=64"]),
            (ct, ["flight.speed=339", "rotors.rotor.rpm=5"]),
            (ct, ["flight.speed=339.9", "rotors.rotor.rpm=1"]),
            (ct, ["flight.speed=300", "flight.flight_path_deg=90"]),
            (wl, ["flight.speed=300", "flight.flight_path_deg=90"]),
            (ct, ["flight.speed=1e-300"]), (ct, ["flight.advance_ratio=1.2"]), (wl, ["flight.advance_ratio=1.2"]),
            (pw, ["flight.advance_ratio=1.2"]), (ct, ["flight.advance_ratio=1e-300"]),
            (vtm, ["flight.speed=150", "rotors.rotor.rpm=200"]),
            (vtm, ["flight.speed=330", "rotors.rotor.rpm=1"]),
        ]
        for v in (3, 6, 7, 8, 10, 14):  # axial descent through the vortex-ring state (v_h ~ 7 m/s)
            cases.append((ct, ["flight.speed=%g" % v, "flight.flight_path_deg=-90"]))
        cases += [(wl, ["flight.speed=7", "flight.flight_path_deg=-90"]),
                  (pw, ["flight.speed=7", "flight.flight_path_deg=-90"]),
                  (vtm, ["flight.speed=7", "flight.flight_path_deg=-90"]),
                  (ct, ["time.steps_per_rev=100000", "time.revolutions=1"]),
                  (wl, ["time.steps_per_rev=20000", "time.revolutions=1"]),
                  (ct, ["time.substeps=10000", "time.revolutions=1"]),
                  (ct, ["time.steps_per_rev=4", "time.revolutions=1"]),
                  (ct, ["time.average_revs=3", "time.revolutions=2"]),
                  (sph, ["time.dt=1e-300"]), (sph, ["time.dt=1e300"]), (sph, ["flight.speed=1e-300"]),
                  (sph, ["bodies.sphere.radius=1e-6"]), (sph, ["bodies.sphere.radius=1e6"]),
                  (sph, ["reference.tip_speed=1e-300"]), (sph, ["flight.speed=339"]),
                  (ct, ["trim.type=thrust", "trim.target_ct=0.5", "trim.rotors=[rotor]", "trim.torque_balance=false"]),
                  (ct, ["trim.type=thrust", "trim.target_ct=-0.5", "trim.rotors=[rotor]", "trim.torque_balance=false"]),
                  (ct, ["trim.type=thrust", "trim.target_ct=0.05", "trim.rotors=[rotor]", "trim.torque_balance=false"]),
                  (coax, ["trim.target_ct=0.5"]), (coax, ["trim.target_ct=1e-12"]), (coax, ["trim.target_ct=-0.05"]),
                  (coax, ["trim.time_constant_revs=1e-9"]), (coax, ["trim.tolerance=1e-300"]),
                  (ct, ["blade.lift_model=linear", "blade.lift_slope=1e6"]),
                  (ct, ["blade.lift_model=linear", "blade.lift_slope=-6"]),
                  (wl, ["blade.near_wake_deg=0"]), (wl, ["blade.near_wake_deg=3600"]),
                  (vtm, ["wake.cells_per_radius=1"]), (vtm, ["wake.cfl=1e-6"]),
                  (pw, ["wake.contraction=1e-6"]), (pw, ["wake.revolutions=200"])]
        for case, sets in cases:
            base = [k for k in BASES if self.base_file(k) == case][0]
            self.run_try("numeric", "%s %s" % (base, " ".join(sets)), case, sets=sets)

    def cleanup(self):
        for m in getattr(self, "mounted", []):
            subprocess.run(["umount", m])


def prepare_try(t):
    prep = getattr(t, "prep", None)
    if prep:
        mnt, fill = prep
        for f in os.listdir(mnt):
            p = os.path.join(mnt, f)
            shutil.rmtree(p, ignore_errors=True) if os.path.isdir(p) else os.remove(p)
        if fill:
            try:
                with open(os.path.join(mnt, "filler"), "wb") as fh:
                    fh.write(b"\0" * fill)
            except OSError:
                pass


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rotorlab", required=True, help="path to build/bin/rotorlab")
    ap.add_argument("--out", required=True, help="output directory (created; emptied if it holds an earlier audit)")
    ap.add_argument("--classes", nargs="+", default=CLASSES, choices=CLASSES)
    ap.add_argument("--seed", type=int, default=19)
    ap.add_argument("--count", type=int, default=None,
                    help="tries of the generated classes (yaml, set); default yaml 250, set 250")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per try (default 60)")
    ap.add_argument("--mem-mb", type=int, default=4096, help="RLIMIT_AS per try in MiB (default 4096)")
    ap.add_argument("--jobs", type=int, default=2, help="tries run at once (default 2; kill tries run alone)")
    ap.add_argument("--repo", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--keep", action="store_true", help="keep the output of tries that are not BAD")
    ap.add_argument("--list", action="store_true", help="print the tries and run nothing")
    args = ap.parse_args()
    args.count = {"yaml": args.count or 250, "set": args.count or 250}
    args.out = os.path.abspath(args.out)
    if os.path.isdir(os.path.join(args.out, "tries")):
        shutil.rmtree(os.path.join(args.out, "tries"), ignore_errors=True)
    os.makedirs(args.out, exist_ok=True)
    runner = Runner(args)
    gen = Gen(args, runner)
    gen.prepare_tree()
    t0 = time.monotonic()
    try:
        for c in args.classes:
            gen.rng = random.Random("%d-%s" % (args.seed, c))   # a class's tries do not depend on the others
            getattr(gen, "gen_" + c)()
        if args.list:
            for t in runner.tries:
                print("%04d %-8s %s" % (t.id, t.cls, t.desc))
            print("%d tries" % len(runner.tries))
            return
        orig = runner.execute

        def execute(t):
            prepare_try(t)
            orig(t)
        runner.execute = execute
        print("[audit] %d tries, seed %d, timeout %.0f s" % (len(runner.tries), args.seed, args.timeout),
              file=sys.stderr, flush=True)
        runner.run_all(runner.tries, args.jobs)
    finally:
        gen.cleanup()
    wall = time.monotonic() - t0
    report(args, runner.tries, wall, getattr(gen, "note_tmpfs", ""))


def report(args, tries, wall, note):
    with open(os.path.join(args.out, "tries.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=Try.FIELDS)
        w.writeheader()
        for t in tries:
            w.writerow(t.row())
    cols = [o for o in OUTCOMES]
    lines = ["| class | tries | " + " | ".join(c + ("*" if c in BAD else "") for c in cols) + " | rejected w/o file:line |",
             "|---|---:|" + "---:|" * len(cols) + "---:|"]
    tot = {c: 0 for c in cols}
    for cl in CLASSES:
        ts = [t for t in tries if t.cls == cl]
        if not ts:
            continue
        cnt = {c: sum(1 for t in ts if t.outcome == c) for c in cols}
        for c in cols:
            tot[c] += cnt[c]
        unloc = sum(1 for t in ts if t.outcome == "rejected" and not t.located)
        lines.append("| %s | %d | %s | %d |" % (cl, len(ts), " | ".join(str(cnt[c]) for c in cols), unloc))
    lines.append("| **all** | %d | %s | %d |" % (len(tries), " | ".join(str(tot[c]) for c in cols),
                                                sum(1 for t in tries if t.outcome == "rejected" and not t.located)))
    table = "\n".join(lines)
    head = "Reliability audit: %d tries, seed %d, %.0f s wall, timeout %.0f s per try (* = BAD)\n" % (
        len(tries), args.seed, wall, args.timeout)
    if note:
        head += "\nNote: %s\n" % note
    with open(os.path.join(args.out, "table.md"), "w") as fh:
        fh.write(head + "\n" + table + "\n")
    bad = [t for t in tries if t.outcome in BAD or t.outcome == "slow"]
    with open(os.path.join(args.out, "findings.md"), "w") as fh:
        fh.write("# Reliability audit findings\n\n" + head + "\n" + table + "\n\n")
        fh.write("%d BAD tries (and %d slow ones, listed too).\n\n" % (
            sum(1 for t in bad if t.outcome in BAD), sum(1 for t in bad if t.outcome == "slow")))
        for t in bad:
            fh.write("## %04d %s: %s — %s\n\n" % (t.id, t.cls, t.outcome, t.desc))
            fh.write("- exit: %s%s, %.2f s%s\n" % (t.rc, " (%s)" % t.sig if t.sig else "", t.wall,
                                                   ", timed out" if t.timed_out else ""))
            if t.status:
                fh.write("- summary status: %s\n" % t.status)
            if t.problems:
                fh.write("- problems: %s\n" % "; ".join(t.problems)[:1500])
            if t.note:
                fh.write("- note: %s\n" % t.note)
            fh.write("- reproduce:\n\n      %s\n\n" % t.command().replace(OUTPLACE, "OUT"))
            e = t.stderr.strip().splitlines()
            if e:
                fh.write("- stderr (last lines):\n\n" + "".join("      " + l[:300] + "\n" for l in e[-6:]) + "\n")
    print(head)
    print(table)
    print("\n%d BAD tries; details in %s" % (sum(1 for t in bad if t.outcome in BAD),
                                              os.path.join(args.out, "findings.md")))


if __name__ == "__main__":
    main()
