#!/usr/bin/env python3
"""Mutation testing for ganglion: would the suites notice if the code were wrong?

The script makes one small change (a mutant) at a time to a source file of core/, components/
or plugins/, rebuilds the test executables that exercise that file, runs them and puts the file
back. A mutant is *killed* when a test fails, *timed out* when a test runs past its limit,
*survived* when every test passes (a gap in the suites, or an equivalent mutant), and *invalid*
when it does not compile. Python 3.11 standard library only; no mutation tool is packaged in
Debian.

Usage (from anywhere; paths are relative to the repository root):
  scripts/mutate.py core/runtime/spsc_ring.hpp components/controllers/pid.cpp --max-mutants 10
  scripts/mutate.py core/robotics/dynamics --max-total 40 --seconds 3600   # a directory
  scripts/mutate.py --report                  # the report of build/mutants/results.jsonl
  scripts/mutate.py --list FILE...            # the mutants that would run, without running
  scripts/mutate.py --smoke                   # CI: self-test, then one mutant per area

Operators (skipping comments, string and character literals and preprocessor lines):
  comparison    < <= > >= == != : the negation (< -> >=) and the boundary (< -> <=); only
                operators written with a space on each side, so template brackets are left alone
  arithmetic    binary + and - swapped, and += with -= (a space on each side, an operand before)
  constant      a number literal replaced by 0 and by 1 (0.0 / 1.0 for floating point)
  statement     a one-line expression statement (assignment, call, ++/--, throw) deleted
  memory_order  std::memory_order_acquire/release/acq_rel/seq_cst/consume -> relaxed
  clamp         std::clamp(x, lo, hi) -> x, std::min(a, b) / std::max(a, b) -> a

Which mutants: every candidate of a file is listed, then ordered by a seeded shuffle that takes
the operators in turn (--seed, default fixed), so that --max-mutants N (per file) and
--max-total N (over all files, shared out file by file) pick the same mutants on every run.

Which tests: --tests REGEX (searched in the ctest names), or by directory: core/runtime ->
runtime_*, core/robotics/<area> -> robotics_<area>* (control -> robotics_second_order*, types ->
robotics_*), components/<role> -> components_* and closed_loop_*, plugins/mujoco ->
plugins_mujoco_* and closed_loop_*, plugins/dds -> dds_*. The executables come from
`ctest --show-only=json-v1`; their CMake targets are their names. Before the first mutant of a
file the targets are built and the tests run unmutated: a test that fails then is left out, and
its time sets the limit of the mutant runs (--timeout-factor times it, at least --timeout-min s;
a test over it runs again with four times the limit, at least 60 s, as the stress suites slow
down many times on a busy 2-core machine). Tests run fastest first and stop at the first failure.
--only ID,... runs (or lists) just those mutants, e.g. a survivor again (--fresh) after a fix.

Sharing the build tree: every build takes the lock /tmp/ganglion-build.lock (flock(2), the same
lock `flock /tmp/ganglion-build.lock cmake --build build` takes). One lock hold per mutant: write
the mutant, `cmake --build build -j2 --target <targets>`, put the original back, run the tests,
release. So the mutant is in the tree only while its own build runs, nobody else builds from it,
and no other build replaces the executables under test. A build failure counts as invalid when
the compiler's error is in the mutated file, or when the tree builds again without the mutant;
otherwise the tree is broken by something else and the file is skipped. At the end the targets
are built once more without mutants, so the build tree is left as it was.

Safety: the original is kept in <file>.mutate-orig while the mutant is in the tree, put back in
a `finally` (also on Ctrl-C and SIGTERM) and checked; a file edited by someone else meanwhile is
never overwritten (the mutated line is reverted in their version if it is found exactly once,
else the run stops and says what to compare). A run first restores the backups a killed run left.

Results: one JSON line per mutant in build/mutants/results.jsonl (--results), keyed by file,
line, operator and the line's text before and after; a mutant already there is skipped unless
--fresh (the newest line of a key wins), so an interrupted run (or --seconds, a budget checked
before each mutant) resumes where it stopped. The report gives, per file and per area (runtime,
robotics, components, plugins), killed / survived / timed out / invalid, the kill rate
(killed + timed out over the valid mutants) and the surviving mutants.

Equivalent mutants (--equivalent FILE): one per line, `<id> <reason>`, the 12-digit id that the
report prints next to each mutant (a digest of its key); '#' starts a comment. They are left out
of the kill rate and listed with their reasons.

Exit status: 0 when the run completed (whatever survived), 1 on a usage or script error, 2 when
a file could not be restored or left no mutant to run in --smoke, 3 when the final rebuild failed.
"""
from __future__ import annotations

import argparse
import bisect
import contextlib
import dataclasses
import datetime
import fcntl
import hashlib
import json
import os
import random
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LOCK_PATH = "/tmp/ganglion-build.lock"
SOURCE_DIRS = ("core", "components", "plugins")
SUFFIXES = (".cpp", ".hpp", ".h", ".cc")
BACKUP_SUFFIX = ".mutate-orig"
DEFAULT_SEED = 1729
SMOKE_FILES = ("core/runtime/spsc_ring.hpp", "core/robotics/dynamics/rnea.cpp",
               "components/controllers/pid.cpp")
STATUSES = ("killed", "survived", "timeout", "invalid")


class RestoreConflict(RuntimeError):
    """A mutated file changed under us and could not be put back safely."""


class SkipFile(RuntimeError):
    """The file cannot be mutated now (the tree does not build, the file changed, ...)."""


# ---------------------------------------------------------------------------------------------
# Reading C++: which characters are code
# ---------------------------------------------------------------------------------------------
CODE, COMMENT, STRING, PREPROC, ASSERTION = range(5)
RAW_STRING = re.compile(r'(?:u8|[uUL])?R"([^()\\\s]{0,16})\(')
ASSERT_CALL = re.compile(r"\b(?:assert|static_assert)\s*\(")


def _digit_separator(text: str, i: int) -> bool:
    """True when the quote at i sits inside a number (1'000), not opening a char literal."""
    j = i - 1
    while j >= 0 and (text[j].isalnum() or text[j] in "_.'"):
        j -= 1
    return j + 1 < i and text[j + 1].isdigit()


def classify(text: str) -> bytearray:
    """The kind (CODE, COMMENT, STRING, PREPROC) of every character of a C++ source."""
    kinds = bytearray(len(text))
    n, i, line_start = len(text), 0, True

    def mark(a: int, b: int, kind: int) -> None:
        kinds[a:b] = bytes([kind]) * (b - a)

    while i < n:
        c = text[i]
        if c == "\n":
            line_start, i = True, i + 1
            continue
        if c in " \t\r":
            i += 1
            continue
        if line_start and c == "#":  # to the end of the line, with its continuations
            j = i
            while (j := text.find("\n", j)) > 0 and text[j - 1] == "\\":
                j += 1
            j = n if j < 0 else j
            mark(i, j, PREPROC)
            i = j
            continue
        line_start = False
        if text.startswith("//", i) or text.startswith("/*", i):
            block = text[i + 1] == "*"
            j = text.find("*/" if block else "\n", i + 2)
            j = n if j < 0 else j + (2 if block else 0)
            mark(i, j, COMMENT)
            i = j
            continue
        raw = RAW_STRING.match(text, i)
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            close = ")" + raw.group(1) + '"'
            j = text.find(close, raw.end())
            j = n if j < 0 else j + len(close)
            mark(i, j, STRING)
            i = j
            continue
        if c == '"' or (c == "'" and not _digit_separator(text, i)):
            j = i + 1
            while j < n and text[j] not in (c, "\n"):
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            mark(i, j, STRING)
            i = j
            continue
        i += 1
    # assert() compiles to nothing in the Release build and a static_assert mutant never
    # compiles: their arguments are not mutated (they stay in the shown text).
    code = "".join(ch if k == CODE else " " for ch, k in zip(text, kinds))
    for m in ASSERT_CALL.finditer(code):
        depth, j = 0, m.end() - 1
        while j < n:
            depth += (code[j] == "(") - (code[j] == ")")
            j += 1
            if depth == 0:
                break
        kinds[m.start():j] = bytes(k if k != CODE else ASSERTION for k in kinds[m.start():j])
    return kinds


class Source:
    """A source file: its bytes, its text and a code-only view (everything else blanked)."""

    def __init__(self, rel: str, data: bytes) -> None:
        self.rel, self.data = rel, data
        self.text = data.decode("utf-8", "surrogateescape")
        self.kinds = classify(self.text)
        self.code = "".join(ch if k == CODE or ch == "\n" else " "
                            for ch, k in zip(self.text, self.kinds))
        self.line_starts = [0] + [m.end() for m in re.finditer("\n", self.text)]

    def line_of(self, pos: int) -> int:
        return bisect.bisect_right(self.line_starts, pos)

    def line_span(self, a: int, b: int) -> tuple[int, int]:
        """Start of the line holding a, end of the line holding b (before its newline)."""
        start = self.line_starts[self.line_of(a) - 1]
        end = self.text.find("\n", b)
        return start, len(self.text) if end < 0 else end

    def prev_word(self, pos: int) -> str:
        m = re.search(r"(\w+)\s*$", self.code[max(0, pos - 80):pos])
        return m.group(1) if m else ""

    def kept(self, a: int, b: int) -> str:
        """The code and literals of text[a:b]: the comments dropped."""
        return "".join(ch for ch, k in zip(self.text[a:b], self.kinds[a:b]) if k != COMMENT)


# ---------------------------------------------------------------------------------------------
# Mutation operators: each yields (start, end, replacement) in the file's text
# ---------------------------------------------------------------------------------------------
CMP = re.compile(r"(?<=[ \t])(<=|>=|==|!=|<|>)(?=[ \t\n])")
CMP_TO = {"<": (">=", "<="), "<=": (">", "<"), ">": ("<=", ">="), ">=": ("<", ">"),
          "==": ("!=",), "!=": ("==",)}
ARITH = re.compile(r"(?<=[ \t])(\+=|-=|\+|-)(?=[ \t\n])")
ARITH_TO = {"+": "-", "-": "+", "+=": "-=", "-=": "+="}
NOT_AN_OPERAND = {"return", "case", "throw", "co_return", "co_yield", "else", "do", "operator"}
NUMBER = re.compile(r"(?<![\w.'])(0[xX][0-9a-fA-F']+|0[bB][01']+|"
                    r"(?:\d[\d']*\.?[\d']*|\.\d[\d']*)(?:[eE][+-]?\d+)?)([uUlLfFzZ]*)(?![\w.'])")
MEMORY_ORDER = re.compile(r"\bstd::memory_order(_|::)(acquire|release|acq_rel|seq_cst|consume)\b")
CLAMP = re.compile(r"\bstd::(clamp|min|max)\s*(?:<[^<>();]*>)?\s*\(")
POSTFIX = re.compile(r"[*&]*[\w:~]+(?:<[\w:, <>*&]*>)?(?:(?:\.|->)~?\w+(?:<[\w:, <>*&]*>)?|"
                     r"\[[^\[\]]*\]|\((?:[^()]|\([^()]*\))*\))*")
ASSIGN = re.compile(r"(?<![=!<>+\-*/%&|^])(?:[+\-*/%&|^]|<<|>>)?=(?!=)")
NOT_A_STATEMENT = {
    "return", "co_return", "co_yield", "break", "continue", "goto", "using", "typedef",
    "namespace", "template", "case", "default", "static_assert", "friend", "public", "private",
    "protected", "if", "else", "for", "while", "do", "switch", "try", "catch", "delete", "new",
    "struct", "class", "enum", "union", "extern", "inline", "constexpr", "consteval",
    "constinit", "static", "const", "volatile", "auto", "void", "bool", "char", "int", "long",
    "short", "unsigned", "signed", "float", "double", "explicit", "virtual", "typename",
    "thread_local", "mutable", "register", "asm", "concept", "requires", "alignas"}


def op_comparison(src: Source):
    for m in CMP.finditer(src.code):
        if src.prev_word(m.start()) != "operator":
            for to in CMP_TO[m.group(1)]:
                yield m.start(), m.end(), to


def op_arithmetic(src: Source):
    for m in ARITH.finditer(src.code):
        before = src.code[:m.start()].rstrip()
        after = len(src.text) - len(src.text[m.end():].lstrip())
        if not before or not (before[-1].isalnum() or before[-1] in "_)]"):
            continue  # unary, or a string before it
        if after >= len(src.text) or src.kinds[after] != CODE or src.text[after] in "\"'":
            continue  # a string or a comment after it
        if src.prev_word(m.start()) not in NOT_AN_OPERAND:
            yield m.start(), m.end(), ARITH_TO[m.group(1)]


def op_constant(src: Source):
    for m in NUMBER.finditer(src.code):
        body, suffix = m.group(1).replace("'", ""), m.group(2)
        if src.text[m.start() - 1:m.start()] == "<" or src.text[m.end():m.end() + 1] == ">":
            continue  # a template argument
        hexadecimal = body[:2].lower() in ("0x", "0b")
        floating = not hexadecimal and ("." in body or "e" in body.lower())
        try:
            value = float(body) if floating else int(body, 0)
        except ValueError:
            value = int(body, 8)
        for target in (0, 1):
            if value != target:
                yield m.start(), m.end(), (f"{target}.0" if floating else str(target)) + suffix


def _balanced(s: str) -> bool:
    depth = 0
    for ch in s:
        depth += (ch in "([{") - (ch in ")]}")
        if depth < 0:
            return False
    return depth == 0


def _top_level(s: str, m: re.Match) -> bool:
    """Whether the match is outside every bracket of s."""
    return sum((ch in "([{") - (ch in ")]}") for ch in s[:m.start()]) == 0


def is_expression_statement(stmt: str) -> bool:
    """Whether a one-line statement (code only, without its ';') is an expression statement."""
    first = re.match(r"[A-Za-z_]\w*", stmt)
    if first and first.group(0) == "throw":
        return True
    if first and first.group(0) in NOT_A_STATEMENT:
        return False
    for bump in ("++", "--"):
        if stmt.startswith(bump) or stmt.endswith(bump):
            return POSTFIX.fullmatch(stmt.removeprefix(bump).removesuffix(bump).strip()) is not None
    for m in ASSIGN.finditer(stmt):
        if _top_level(stmt, m):
            rhs = stmt[m.end():].strip()
            return rhs not in ("default", "delete", "0") and \
                POSTFIX.fullmatch(stmt[:m.start()].strip()) is not None
    return stmt.endswith(")") and POSTFIX.fullmatch(stmt) is not None  # a call


def op_statement(src: Source):
    prev_end = "{"
    for number, line in enumerate(src.code.split("\n")):
        s = line.strip()
        if not s:
            continue
        starts_statement = prev_end in ";{}" or (prev_end == ":" and not s.startswith(":"))
        prev_end = s[-1]
        if (starts_statement and s.endswith(";") and s[0] not in "{}" and _balanced(s)
                and is_expression_statement(s[:-1].rstrip())):
            start = src.line_starts[number] + len(line) - len(line.lstrip())
            yield start, start + len(s), ""


def op_memory_order(src: Source):
    for m in MEMORY_ORDER.finditer(src.code):
        yield m.start(), m.end(), f"std::memory_order{m.group(1)}relaxed"


def op_clamp(src: Source):
    for m in CLAMP.finditer(src.code):
        depth, args, arg_start, i = 0, [], m.end(), m.end() - 1
        while i < len(src.code):
            ch = src.code[i]
            depth += (ch in "([{") - (ch in ")]}")
            if depth == 1 and ch == ",":
                args.append((arg_start, i))
                arg_start = i + 1
            if depth == 0:
                args.append((arg_start, i))
                break
            i += 1
        if len(args) != (3 if m.group(1) == "clamp" else 2):
            continue
        first = " ".join(src.text[args[0][0]:args[0][1]].split())
        if not first or first.startswith("{"):
            continue
        wrapped = first.startswith("(") and _balanced(first[1:-1]) and first.endswith(")")
        yield m.start(), i + 1, first if wrapped or POSTFIX.fullmatch(first) else f"({first})"


OPERATORS = {"comparison": op_comparison, "arithmetic": op_arithmetic, "constant": op_constant,
             "statement": op_statement, "memory_order": op_memory_order, "clamp": op_clamp}


@dataclasses.dataclass
class Mutant:
    file: str
    line: int
    op: str
    start: int
    end: int
    original: str  # the text replaced
    replacement: str
    before: str  # the line(s) before and after, code and literals only
    after: str

    @property
    def key(self) -> str:
        return f"{self.file}:{self.line}:{self.op}:{self.before} -> {self.after}"

    @property
    def id(self) -> str:
        return hashlib.sha256(self.key.encode()).hexdigest()[:12]


def mutants_of(src: Source, operators: list[str]) -> list[Mutant]:
    found: dict[str, Mutant] = {}
    for op in operators:
        for start, end, repl in OPERATORS[op](src):
            a, b = src.line_span(start, end)
            before = " ".join(src.kept(a, b).split())
            after = " ".join((src.kept(a, start) + repl + src.kept(end, b)).split())
            m = Mutant(src.rel, src.line_of(start), op, start, end, src.text[start:end], repl,
                       before, after)
            if m.before != m.after:
                found.setdefault(m.key, m)
    return sorted(found.values(), key=lambda m: (m.start, m.op, m.replacement))


def seeded_order(mutants: list[Mutant], seed: int, rel: str) -> list[Mutant]:
    """The file's mutants in a seeded order that takes the operators in turn."""
    rng = random.Random(f"{seed}:{rel}")
    by_op: dict[str, list[Mutant]] = {}
    for m in mutants:
        by_op.setdefault(m.op, []).append(m)
    ops = sorted(by_op)
    rng.shuffle(ops)
    for op in sorted(by_op):
        rng.shuffle(by_op[op])
    order = []
    while any(by_op.values()):
        order += [by_op[op].pop(0) for op in ops if by_op[op]]
    return order


# ---------------------------------------------------------------------------------------------
# Files, tests and the build
# ---------------------------------------------------------------------------------------------
def area_of(rel: str) -> str:
    parts = rel.split("/")
    return parts[1] if parts[0] == "core" else parts[0]


def test_pattern(rel: str) -> str:
    parts = rel.split("/")
    if parts[:2] == ["core", "runtime"]:
        return r"^runtime_"
    if parts[:2] == ["core", "robotics"] and len(parts) > 3:
        special = {"control": r"^robotics_second_order", "types": r"^robotics_"}
        return special.get(parts[2], rf"^robotics_{parts[2]}")
    if parts[0] == "components":
        return r"^(components_|closed_loop_)"
    if parts[0] == "plugins" and len(parts) > 2:
        special = {"mujoco": r"^(plugins_mujoco_|closed_loop_)", "dds": r"^dds_"}
        if parts[1] in special:
            return special[parts[1]]
    raise SystemExit(f"mutate.py: no tests are known for {rel}; give them with --tests REGEX")


def expand_files(args: list[str]) -> list[str]:
    """Repository-relative source files of core/, components/, plugins/ named or under a dir."""
    files = []
    for arg in args:
        path = Path(arg) if Path(arg).is_absolute() else (Path.cwd() / arg)
        if not path.exists():
            path = ROOT / arg
        path = path.resolve()
        try:
            rel = path.relative_to(ROOT).as_posix()
        except ValueError:
            raise SystemExit(f"mutate.py: {arg} is outside the repository {ROOT}")
        if rel.split("/")[0] not in SOURCE_DIRS:
            raise SystemExit(f"mutate.py: {arg}: only {', '.join(SOURCE_DIRS)} are mutated")
        if path.is_dir():
            files += sorted(p.relative_to(ROOT).as_posix() for p in path.rglob("*")
                            if p.suffix in SUFFIXES and p.is_file())
        elif path.is_file():
            files.append(rel)
        else:
            raise SystemExit(f"mutate.py: {arg}: no such file or directory")
    return list(dict.fromkeys(files))


@dataclasses.dataclass
class TestInfo:
    name: str
    command: list[str]
    cwd: str
    env: dict[str, str]
    will_fail: bool

    @property
    def target(self) -> str:
        return Path(self.command[0]).name


@contextlib.contextmanager
def build_lock(quiet: bool = False):
    """Holds /tmp/ganglion-build.lock, the flock(2) lock every build of the tree takes."""
    fd = os.open(LOCK_PATH, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if not quiet:
                print("  waiting for the build lock ...", flush=True)
            fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)


class Session:
    def __init__(self, args: argparse.Namespace) -> None:
        self.args = args
        self.build_dir = (ROOT / args.build_dir).resolve()
        self.out_dir = self.build_dir / "mutants"
        self.inflight = self.out_dir / "inflight.json"
        self.tests: dict[str, TestInfo] | None = None
        self.baselines: dict[tuple[str, ...], dict[str, float]] = {}
        self.built_targets: set[str] = set()
        self.t0 = time.monotonic()
        self.env = dict(os.environ)
        self.env.setdefault("CCACHE_BASEDIR", str(ROOT))  # as scripts/build.sh
        self.env.setdefault("CCACHE_NOHASHDIR", "true")

    # -- ctest ---------------------------------------------------------------------------------
    def all_tests(self) -> dict[str, TestInfo]:
        if self.tests is None:
            out = subprocess.run(["ctest", "--show-only=json-v1"], cwd=self.build_dir,
                                 check=True, capture_output=True, text=True).stdout
            self.tests = {}
            for t in json.loads(out)["tests"]:
                props = {p["name"]: p["value"] for p in t.get("properties", [])}
                if "command" not in t or props.get("DISABLED"):
                    continue
                env = dict(self.env)
                env.update(v.split("=", 1) for v in props.get("ENVIRONMENT", []))
                self.tests[t["name"]] = TestInfo(
                    t["name"], t["command"], props.get("WORKING_DIRECTORY", str(self.build_dir)),
                    env, bool(props.get("WILL_FAIL")))
        return self.tests

    def tests_for(self, rel: str) -> list[str]:
        pattern = self.args.tests or test_pattern(rel)
        names = sorted(n for n in self.all_tests() if re.search(pattern, n))
        if not names:
            raise SkipFile(f"no ctest test matches {pattern!r}")
        return names

    # -- building and running -----------------------------------------------------------------
    def build(self, targets: list[str]) -> tuple[bool, str]:
        """cmake --build of the targets; the caller holds the build lock."""
        cmd = ["cmake", "--build", str(self.build_dir), f"-j{self.args.jobs}", "--target", *targets]
        p = subprocess.run(cmd, cwd=ROOT, env=self.env, stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           errors="replace", timeout=self.args.build_timeout)
        log = re.sub(r"\x1b\[[0-9;]*[mK]", "", p.stdout)  # the compilers' colours
        (self.out_dir / "last-build.log").write_text(log)
        self.built_targets.update(targets)
        return p.returncode == 0, log

    def run_test(self, name: str, timeout: float) -> tuple[str, float, int]:
        """Runs one test: ('pass' | 'fail' | 'timeout', seconds, exit code)."""
        t = self.all_tests()[name]
        start = time.monotonic()
        with open(self.out_dir / "last-test.log", "wb") as log:
            p = subprocess.Popen(t.command, cwd=t.cwd, env=t.env, stdin=subprocess.DEVNULL,
                                 stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
            try:
                rc = p.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                rc = None
            finally:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(p.pid, signal.SIGKILL)  # the test and anything it started
                p.wait()
        seconds = time.monotonic() - start
        if rc is None:
            return "timeout", seconds, -1
        return ("fail" if (rc != 0) != t.will_fail else "pass"), seconds, rc

    def baseline(self, rel: str, tests: list[str]) -> dict[str, float]:
        """Builds and runs the tests unmutated; the passing ones with their times."""
        key = tuple(tests)
        if key not in self.baselines:
            targets = sorted({self.all_tests()[t].target for t in tests})
            with build_lock():
                ok, log = self.build(targets)
                if not ok:
                    raise SkipFile("the tree does not build without mutants:\n" + tail(log))
                times = {}
                for t in tests:
                    status, seconds, rc = self.run_test(t, self.args.baseline_timeout)
                    if status == "pass":
                        times[t] = seconds
                    else:
                        print(f"  note: {t} fails unmutated ({status}, exit {rc}); left out")
            if not times:
                raise SkipFile("none of its tests passes unmutated")
            print(f"  baseline: {len(times)} tests, {sum(times.values()):.1f} s: "
                  + ", ".join(sorted(times)))
            self.baselines[key] = times
        return self.baselines[key]

    # -- one mutant -----------------------------------------------------------------------------
    def run_mutant(self, src: Source, m: Mutant, times: dict[str, float]) -> dict:
        path = ROOT / src.rel
        backup = path.with_name(path.name + BACKUP_SUFFIX)
        mutated = (src.text[:m.start] + m.replacement + src.text[m.end:]).encode(
            "utf-8", "surrogateescape")
        order = sorted(times, key=times.get)
        targets = sorted({self.all_tests()[t].target for t in order})
        record = {"id": m.id, "key": m.key, "file": m.file, "area": area_of(m.file),
                  "line": m.line, "operator": m.op, "original": m.original,
                  "mutated": m.replacement, "before": m.before, "after": m.after,
                  "seed": self.args.seed, "tests": order,
                  "baseline_s": round(sum(times.values()), 1)}
        with build_lock():
            if path.read_bytes() != src.data:
                raise SkipFile("the file changed since the session started; run again to resume")
            backup.write_bytes(src.data)
            self.inflight.write_text(json.dumps(
                {"file": src.rel, "mutant_sha256": hashlib.sha256(mutated).hexdigest()}))
            t_build, clean = time.monotonic(), False
            try:
                path.write_bytes(mutated)
                ok, log = self.build(targets)
            finally:
                clean = restore(path, src.data, mutated, src, m)
                self.inflight.unlink(missing_ok=True)
                backup.unlink(missing_ok=True)
            if not clean:
                raise SkipFile("edited by someone during the build (their version is kept); "
                               "this mutant is not counted, run again to resume")
            record["build_s"] = round(time.monotonic() - t_build, 1)
            t_test = time.monotonic()
            if not ok:
                where = rf"(?<![\w.-]){re.escape(path.name)}:\d+:\d+: (?:fatal )?error: .*"
                error = re.search(where, log)
                if not error and not self.build(targets)[0]:
                    raise SkipFile("the tree stopped building (not because of the mutant):\n"
                                   + tail(log))
                record.update(status="invalid", detail=error.group(0) if error else tail(log, 1))
            else:
                record.update(status="survived", detail="", test_times={})
                for t in order:
                    limit = max(self.args.timeout_factor * times[t], self.args.timeout_min)
                    status, seconds, rc = self.run_test(t, limit)
                    record["test_times"][t] = round(seconds, 2)
                    if status == "timeout":  # a busy machine, or a mutant that hangs?
                        longer = max(4 * limit, 60.0)
                        status, seconds, rc = self.run_test(t, longer)
                        record["test_times"][t] = round(seconds, 2)
                    if status == "timeout":
                        record.update(status="timeout", detail=f"{t} (over {limit:.1f} s, "
                                      f"then over {longer:.0f} s)")
                        break
                    if status == "fail":
                        record.update(status="killed", detail=f"{t} (exit {rc})")
                        break
            record["test_s"] = round(time.monotonic() - t_test, 1)
        record["when"] = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
        return record

    def final_rebuild(self) -> bool:
        if not self.built_targets:
            return True
        targets = sorted(self.built_targets)
        print(f"\nfinal rebuild without mutants ({len(targets)} targets) ...", flush=True)
        start = time.monotonic()
        with build_lock():
            ok, log = self.build(targets)
        print(f"  {'done' if ok else 'FAILED'} in {time.monotonic() - start:.0f} s")
        if not ok:
            print(tail(log), file=sys.stderr)
        return ok


def tail(log: str, lines: int = 15) -> str:
    errors = [l for l in log.splitlines() if "error" in l.lower()]
    return "\n".join((errors or log.splitlines())[-lines:])


def restore(path: Path, original: bytes, mutated: bytes, src: Source, m: Mutant) -> bool:
    """Puts the original back; never overwrites an edit someone made meanwhile (then False)."""
    current = path.read_bytes()
    clean = current in (mutated, original)
    if current == mutated:
        path.write_bytes(original)
    elif current != original:
        a, b = src.line_span(m.start, m.end)
        old = src.text[a:b].encode("utf-8", "surrogateescape")
        new = (src.text[a:m.start] + m.replacement + src.text[m.end:b]).encode(
            "utf-8", "surrogateescape")
        if current.count(new) != 1:
            raise RestoreConflict(
                f"{path} was edited while mutant {m.id} was in it, and the mutated line is not "
                f"found once in the new version: compare it with {path.name}{BACKUP_SUFFIX} "
                f"(line {m.line}: {m.before!r} became {m.after!r})")
        path.write_bytes(current.replace(new, old))
        print(f"  WARNING: {path} was edited during the build; reverted the mutant in the new "
              f"version (line {m.line})", file=sys.stderr)
    os.utime(path)  # newer than anything built from the mutant
    return clean


def restore_leftovers(out_dir: Path) -> None:
    """Puts back the originals a killed run left as <file>.mutate-orig."""
    inflight = out_dir / "inflight.json"
    state = json.loads(inflight.read_text()) if inflight.exists() else {}
    for top in SOURCE_DIRS:
        for backup in sorted((ROOT / top).rglob("*" + BACKUP_SUFFIX)):
            path = backup.with_name(backup.name.removesuffix(BACKUP_SUFFIX))
            rel = path.relative_to(ROOT).as_posix()
            current = path.read_bytes() if path.exists() else b""
            if current == backup.read_bytes():
                pass
            elif (state.get("file") == rel
                  and hashlib.sha256(current).hexdigest() == state.get("mutant_sha256")):
                path.write_bytes(backup.read_bytes())
                print(f"restored {rel} from the backup an interrupted run left")
            else:
                raise RestoreConflict(f"{rel} differs from {backup.name}, and not by the mutant "
                                      "the interrupted run applied: compare them by hand")
            backup.unlink()
    inflight.unlink(missing_ok=True)


# ---------------------------------------------------------------------------------------------
# Results and the report
# ---------------------------------------------------------------------------------------------
def load_results(path: Path) -> dict[str, dict]:
    latest: dict[str, dict] = {}
    if path.exists():
        for number, line in enumerate(path.read_text().splitlines(), 1):
            if line.strip():
                try:
                    record = json.loads(line)
                    latest[record["key"]] = record
                except (json.JSONDecodeError, KeyError):
                    print(f"{path}:{number}: not a result line, ignored", file=sys.stderr)
    return latest


def load_equivalents(path: str | None) -> dict[str, str]:
    equivalents: dict[str, str] = {}
    if path:
        for number, line in enumerate(Path(path).read_text().splitlines(), 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            m = re.fullmatch(r"([0-9a-f]{12})\s+(\S.*)", line)
            if not m:
                raise SystemExit(f"{path}:{number}: expected '<12-digit mutant id> <reason>'")
            equivalents[m.group(1)] = m.group(2)
    return equivalents


def report(records: list[dict], equivalents: dict[str, str]) -> str:
    def counts(rs):
        c = {s: sum(r["status"] == s and r["id"] not in equivalents for r in rs) for s in STATUSES}
        c["equivalent"] = sum(r["id"] in equivalents for r in rs)
        valid = c["killed"] + c["survived"] + c["timeout"]
        detected = c["killed"] + c["timeout"]
        rate = f"{100 * detected / valid:5.1f}% ({detected}/{valid})" if valid else "-"
        return [c[s] for s in (*STATUSES, "equivalent")] + [rate]

    header = ["killed", "survived", "timeout", "invalid", "equiv", "kill rate"]
    rows = [(f, counts([r for r in records if r["file"] == f]))
            for f in sorted({r["file"] for r in records})]
    areas = [(a, counts([r for r in records if r["area"] == a]))
             for a in ("runtime", "robotics", "components", "plugins")
             if any(r["area"] == a for r in records)]
    width = max([len(f) for f, _ in rows] + [10])
    line = lambda name, cells: f"  {name:<{width}} " + " ".join(  # noqa: E731
        f"{c:>{len(h) if h != 'kill rate' else 0}}" for c, h in zip(cells, header))
    out = [f"{len(records)} mutants", line("file", header)]
    out += [line(f, c) for f, c in rows] + ["", line("area", header)]
    out += [line(a, c) for a, c in areas] + [line("total", counts(records))]

    def listing(title, rs, extra=lambda r: ""):
        if rs:
            out.extend(["", title])
            for r in sorted(rs, key=lambda r: (r["file"], r["line"], r["operator"])):
                shown = r["mutated"] or "(deleted)"
                out.append(f"  {r['file']}:{r['line']}  {r['operator']}  "
                           f"{' '.join(r['original'].split())} -> {shown}  [{r['id']}]{extra(r)}")
                out.append(f"      {r['before']}")
                out.append(f"   -> {r['after'] or '(statement deleted)'}")

    listing("Surviving mutants", [r for r in records
                                  if r["status"] == "survived" and r["id"] not in equivalents])
    listing("Timed out", [r for r in records
                          if r["status"] == "timeout" and r["id"] not in equivalents],
            lambda r: f"  {r.get('detail', '')}")
    listing("Equivalent (left out of the kill rate)",
            [r for r in records if r["id"] in equivalents],
            lambda r: f"  {equivalents[r['id']]}"
            + ("  -- BUT KILLED: not equivalent" if r["status"] == "killed" else ""))
    return "\n".join(out)


# ---------------------------------------------------------------------------------------------
# Driver
# ---------------------------------------------------------------------------------------------
def plan(files: list[str], args: argparse.Namespace) -> list[tuple[Source, list[Mutant]]]:
    """The seeded selection, file by file (--max-total shared out round-robin)."""
    orders = []
    for rel in files:
        src = Source(rel, (ROOT / rel).read_bytes())
        order = seeded_order(mutants_of(src, args.operators), args.seed, rel)
        order = order[:args.max_mutants] if args.max_mutants else order
        if args.only:
            order = [m for m in order if m.id in args.only.split(",")]
        orders.append((src, order))
    if args.max_total:
        chosen: list[list[Mutant]] = [[] for _ in orders]
        total, depth = 0, 0
        while total < args.max_total and any(depth < len(o) for _, o in orders):
            for i, (_, order) in enumerate(orders):
                if depth < len(order) and total < args.max_total:
                    chosen[i].append(order[depth])
                    total += 1
            depth += 1
        orders = [(src, c) for (src, _), c in zip(orders, chosen)]
    return [(src, order) for src, order in orders if order]


def run(files: list[str], args: argparse.Namespace) -> int:
    session = Session(args)
    session.out_dir.mkdir(parents=True, exist_ok=True)
    results_path = Path(args.results)
    done = {} if args.fresh else load_results(results_path)
    work = plan(files, args)
    total = sum(len(o) for _, o in work)
    pending = sum(m.key not in done for _, o in work for m in o)
    print(f"{total} mutants selected in {len(work)} files (seed {args.seed}), {pending} to run")
    status, ran, last = 0, 0, 0.0
    try:
        for src, order in work:
            todo = [m for m in order if m.key not in done]
            if not todo:
                continue
            print(f"\n{src.rel}: {len(todo)} mutants")
            try:
                times = session.baseline(src.rel, session.tests_for(src.rel))
                for m in todo:
                    elapsed = time.monotonic() - session.t0
                    if args.seconds and elapsed + last > args.seconds:
                        print(f"\nbudget of {args.seconds:.0f} s reached; run again to resume")
                        return status
                    start = time.monotonic()
                    record = session.run_mutant(src, m, times)
                    last = time.monotonic() - start
                    with open(results_path, "a") as out:
                        out.write(json.dumps(record) + "\n")
                    ran += 1
                    shown = m.replacement or "(deleted)"
                    print(f"  [{ran}/{pending}] {m.file}:{m.line} {m.op}: "
                          f"{' '.join(m.original.split())} -> {shown}: {record['status']}"
                          f"{' by ' + record['detail'] if record['status'] == 'killed' else ''}"
                          f" ({record['build_s']:.0f} s build, {record['test_s']:.1f} s tests)",
                          flush=True)
            except SkipFile as e:
                print(f"  skipped {src.rel}: {e}", file=sys.stderr)
    except RestoreConflict as e:
        print(f"mutate.py: {e}", file=sys.stderr)
        status = 2
    finally:
        if not session.final_rebuild() and status == 0:
            status = 3
        print(f"\n{ran} mutants run in {time.monotonic() - session.t0:.0f} s; "
              f"results in {results_path}")
    return status


SELF_TEST = r'''#include <algorithm>  // a < b + c in a preprocessor line
// a < b + 1 in a comment
/* x = y + 2; */
const char* s = "a < b + 3";
void f(double& x, double a, double b, std::atomic<int>& n) {
  auto r = R"(x = a < b + 4;)";
  x = a + b;
  if (a < b) x = 2.5;
  n.store(1'000, std::memory_order_release);
  x = std::clamp(x, a, b) * std::max(a - b, 0.0);
  g(x);
  assert(x < 1 + a);
}
'''
SELF_TEST_EXPECTED = {"comparison": 2, "arithmetic": 2, "constant": 5, "statement": 4,
                      "memory_order": 1, "clamp": 2}


def self_test() -> None:
    """Checks the operators on a snippet: nothing in comments, strings or preprocessor lines."""
    src = Source("components/self_test.cpp", SELF_TEST.encode())
    found = mutants_of(src, list(OPERATORS))
    got = {op: sum(m.op == op for m in found) for op in OPERATORS}
    assert got == SELF_TEST_EXPECTED, f"self-test: mutants per operator {got}"
    assert all(5 <= m.line <= 11 for m in found), "self-test: a mutant outside the code"
    clamp = [m.replacement for m in found if m.op == "clamp"]
    assert clamp == ["x", "(a - b)"], f"self-test: clamp gave {clamp}"
    assert len({m.key for m in found}) == len(found), "self-test: duplicate keys"
    print(f"self-test: {len(found)} mutants of the snippet, as expected")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description="Mutation testing of ganglion's sources (see the top of this file).")
    parser.add_argument("files", nargs="*", help="source files or directories to mutate")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--report", action="store_true", help="print the report and stop")
    mode.add_argument("--list", action="store_true", help="list the selected mutants and stop")
    mode.add_argument("--smoke", action="store_true", help="CI check: one mutant per area")
    mode.add_argument("--self-test", action="store_true", help="check the operators only")
    parser.add_argument("--tests", help="regex of the ctest tests to run (default: by directory)")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument("--max-mutants", type=int, default=0, help="per file (0: all)")
    parser.add_argument("--max-total", type=int, default=0, help="over all files (0: no limit)")
    parser.add_argument("--seconds", type=float, default=0, help="time budget (0: none)")
    parser.add_argument("--operators", default=",".join(OPERATORS),
                        help="comma-separated subset of: " + ", ".join(OPERATORS))
    parser.add_argument("--results", help="JSON-lines file (default BUILD/mutants/results.jsonl)")
    parser.add_argument("--fresh", action="store_true", help="run mutants already in the results")
    parser.add_argument("--only", help="comma-separated mutant ids: run (or list) just these")
    parser.add_argument("--equivalent", help="file of '<id> <reason>' lines")
    parser.add_argument("--build-dir", default="build")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout-factor", type=float, default=3.0)
    parser.add_argument("--timeout-min", type=float, default=10.0, help="seconds")
    parser.add_argument("--baseline-timeout", type=float, default=1500.0, help="seconds")
    parser.add_argument("--build-timeout", type=float, default=3600.0, help="seconds")
    args = parser.parse_args(argv)
    sys.stdout.reconfigure(line_buffering=True)
    args.operators = [op.strip() for op in args.operators.split(",") if op.strip()]
    if unknown := set(args.operators) - set(OPERATORS):
        parser.error(f"unknown operators: {', '.join(sorted(unknown))}")
    out_dir = (ROOT / args.build_dir).resolve() / "mutants"
    args.results = args.results or str(out_dir / "results.jsonl")
    equivalents = load_equivalents(args.equivalent)

    if args.self_test:
        self_test()
        return 0
    files = expand_files(args.files)
    if args.report:
        records = [r for r in load_results(Path(args.results)).values()
                   if not files or r["file"] in files]
        if not records:
            print(f"no results in {args.results}")
            return 1
        print(report(records, equivalents))
        return 0
    if args.list:
        for src, order in plan(files, args):
            for m in order:
                print(f"{m.file}:{m.line}  {m.op}  {' '.join(m.original.split())} -> "
                      f"{m.replacement or '(deleted)'}  [{m.id}]")
        return 0
    if args.smoke:
        self_test()
        files = list(SMOKE_FILES)
        args.max_mutants, args.fresh = args.max_mutants or 1, True
        args.results = str(out_dir / "smoke.jsonl")
        args.seconds = args.seconds or 900
    elif not files:
        parser.error("name the files to mutate (or --report, --smoke)")

    out_dir.mkdir(parents=True, exist_ok=True)
    session_lock = open(out_dir / ".session.lock", "w")
    try:
        fcntl.flock(session_lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise SystemExit("mutate.py: another mutate.py run is using " + str(out_dir))
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # run the finally blocks
    try:
        restore_leftovers(out_dir)
    except RestoreConflict as e:
        print(f"mutate.py: {e}", file=sys.stderr)
        return 2
    if args.smoke:
        Path(args.results).unlink(missing_ok=True)
    before = {f: (ROOT / f).read_bytes() for f in files}
    status = run(files, args)
    changed = [f for f in files if (ROOT / f).read_bytes() != before[f]]
    left = [str(p) for top in SOURCE_DIRS for p in (ROOT / top).rglob("*" + BACKUP_SUFFIX)]
    for f in changed:
        print(f"WARNING: {f} differs from its state at the start (edited by someone else?)",
              file=sys.stderr)
    records = [r for r in load_results(Path(args.results)).values() if r["file"] in files]
    if records:
        print("\n" + report(records, equivalents))
    if args.smoke:
        if left or not records:
            why = "backups left: " + ", ".join(left) if left else "no mutant ran"
            print(f"smoke: FAILED ({why})", file=sys.stderr)
            return status or 2
        print(f"\nsmoke: OK, {len(records)} mutants classified")
    return status


if __name__ == "__main__":
    sys.exit(main())
