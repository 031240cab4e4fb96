#!/usr/bin/env python3
"""Keeps every page of the manual true to what the program prints.

Two kinds of checked content, in README.md and every docs/**/*.md:

1. Example blocks: a fenced block whose first line is `$ ./build/bin/flightsim ...`. The
   command is run from the repository root (no shell: arguments split with shlex) and the rest
   of the block must be its output, byte for byte. The few shell forms the pages use are
   emulated exactly, and anything else is refused:
       CMD 2>&1              stderr merged into stdout (as the terminal interleaves them)
       CMD | tail -N         last N lines   (also `head -N`, `cut -d, -fLIST`, and
                             `grep WORDS` with a pattern free of regular-expression characters)
       CMD; echo "exit $?"   a line `exit STATUS` (the status of the pipeline's last command)
       CMD; tail -N FILE     the last (or with `head`, first) N lines of a file CMD wrote
   Without `2>&1`, stderr follows stdout. Under --check, a `--plot FILE` that is not `-` is
   redirected into a temporary directory so checking never rewrites the figures; --update
   writes them where the page says.

2. Comparisons with published numbers, one HTML comment each, followed by flightsim's value:
       <!-- compare notes=-9.19103e-4 tol=0.1% cmd="modes data/b747-derivatives.yaml --json"
            path=lateral.modes[name=spiral].eigenvalue_nondimensional.re -->-0.000919669
   `path` walks the command's JSON (`key`, `[N]`, `[key=value]` selects a list element);
   `ref=PATH` with `op=ratio` (default) divides by another value, `op=phase` subtracts an angle
   in degrees and wraps into (-180, 180]; `scale=K` multiplies; `fmt` is the Python format of
   the shown value (default `.6g`). `tol` is absolute, or relative with `%`. The check fails if
   the value parts from `notes` by more than `tol` (--update cannot fix that), or if the shown
   value is not the value formatted (--update rewrites it).

3. Verbatim copies of a repository file: `<!-- verbatim PATH -->` on the line before a fenced
   block; the block must be the file PATH (relative to the root), byte for byte (--update
   rewrites it from the file).

4. Python examples: `<!-- python-example -->` on the line before a ```python block, then a
   blank line and a ```text block: the code is run from the root by the project's interpreter
   (--python; default ROOT/.venv/bin/python, where scripts/setup.sh installs the module) and
   the text block must be its stdout, byte for byte (--update rewrites it). Without --python and
   without a .venv (scripts/setup.sh not run: the ctest python_tests skips then too) these
   blocks are counted as skipped, not run.

5. Paths: every relative link target (`[text](docs/model.md#axes)`, the anchor dropped) and
   every code span that names a repository path (`` `src/trim.cpp` ``, `` `include/flightsim/` ``:
   starting with one of the top folders in PATH_ROOTS, without wildcards or placeholders such as
   `*`, `...`, `<`, `X.cpp`) must exist, relative to the page for links and to the root for code
   spans (a link is also tried from the root). A missing one is a failure (--update cannot fix it).

Default (or --check): report each stale block or value as FILE:LINE and exit 1. --update:
rewrite stale blocks and shown values, exit 1 only if a comparison parts from the notes.
"""
import argparse
import json
import math
import pathlib
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
PROGRAM = "./build/bin/flightsim"
BLOCK = re.compile(r"^```[^\n]*\n(\$ (\./build/bin/flightsim[^\n]*))\n(.*?)^```$", re.S | re.M)
VERBATIM = re.compile(r"^<!-- verbatim (?P<path>\S+) -->\n(?P<fence>```[^\n]*)\n(?P<body>.*?)^```$", re.S | re.M)
PYTHON_EXAMPLE = re.compile(r"^<!-- python-example -->\n```python\n(?P<code>.*?)^```\n\n```text\n(?P<shown>.*?)^```$", re.S | re.M)
COMPARE = re.compile(r"<!-- compare (?P<attrs>.*?)-->(?P<shown>[^\s|<]*)", re.S)


class PageError(Exception):
    """An example or a marker the checker cannot run as written."""


def split_commands(line: str) -> list:
    """Splits a command line into `;`-separated commands, each a list of `|`-separated argvs."""
    lexer = shlex.shlex(line, posix=True, punctuation_chars=";|")
    lexer.whitespace_split = True
    commands, pipeline, argv = [], [], []
    for token in lexer:
        if token in (";", "|"):
            if not argv:
                raise PageError(f"empty command before '{token}'")
            pipeline.append(argv)
            argv = []
            if token == ";":
                commands.append(pipeline)
                pipeline = []
        elif set(token) <= set(";|"):
            raise PageError(f"unsupported shell operator '{token}'")
        else:
            argv.append(token)
    if argv:
        pipeline.append(argv)
    if pipeline:
        commands.append(pipeline)
    return commands


def count_option(argv: list, name: str) -> int:
    if len(argv) == 2 and re.fullmatch(r"-\d+", argv[1]):
        return int(argv[1][1:])
    if len(argv) == 3 and argv[1] == "-n" and argv[2].isdigit():
        return int(argv[2])
    raise PageError(f"unsupported form of {name}: {shlex.join(argv)}")


def apply_filter(argv: list, text: str) -> str:
    """Applies one pipeline stage (tail, head, cut) to text, as coreutils would."""
    lines = text.splitlines(keepends=True)
    if argv[0] == "tail":
        n = count_option(argv, "tail")
        return "".join(lines[-n:] if n else [])
    if argv[0] == "head":
        return "".join(lines[: count_option(argv, "head")])
    if argv[0] == "cut":
        options = dict(re.fullmatch(r"-([df])(.+)", a).groups() for a in argv[1:] if re.fullmatch(r"-[df].+", a))
        if len(options) != 2 or len(argv) != 3:
            raise PageError(f"unsupported form of cut: {shlex.join(argv)}")
        wanted = set()
        for part in options["f"].split(","):
            first, _, last = part.partition("-")
            wanted.update(range(int(first), int(last or first) + 1))
        out = []
        for line in lines:
            body = line.rstrip("\n")
            fields = body.split(options["d"])
            kept = options["d"].join(f for i, f in enumerate(fields, 1) if i in wanted)
            out.append((kept if len(fields) > 1 else body) + line[len(body):])
        return "".join(out)
    if argv[0] == "grep" and len(argv) == 2 and not set(argv[1]) & set(".*[]^$\\"):
        return "".join(line for line in lines if argv[1] in line)
    raise PageError(f"unsupported command in a pipeline: {shlex.join(argv)}")


class Runner:
    """Runs example commands and caches JSON documents for the comparisons."""

    def __init__(self, root: pathlib.Path, binary: str, timeout: float, scratch: pathlib.Path, update: bool,
                 python: str = None):
        self.root, self.binary, self.timeout, self.python = root, binary, timeout, python
        self.scratch, self.update = scratch, update
        self.json_cache = {}

    def flightsim(self, argv: list, merge: bool):
        args = list(argv[1:])
        if not self.update:
            for i in range(len(args) - 1):
                if args[i] == "--plot" and args[i + 1] != "-":
                    args[i + 1] = str(self.scratch / f"plot{i}{pathlib.Path(args[i + 1]).suffix}")
        try:
            streams = {"stdout": subprocess.PIPE, "stderr": subprocess.STDOUT if merge else subprocess.PIPE}
            result = subprocess.run([self.binary] + args, cwd=self.root, timeout=self.timeout, **streams)
        except subprocess.TimeoutExpired:
            raise PageError(f"timed out after {self.timeout:g} s: {shlex.join(argv)}")
        stdout = result.stdout.decode()
        stderr = result.stderr.decode() if result.stderr is not None else ""
        return stdout, stderr, result.returncode

    def example(self, line: str) -> str:
        """The output a terminal shows for the example's command line."""
        shown, status = "", 0
        for pipeline in split_commands(line):
            head = pipeline[0]
            if head[0] == PROGRAM:
                merge = head[-1] == "2>&1"
                argv = head[:-1] if merge else head
                if any(re.fullmatch(r"\d?[<>].*", a) for a in argv):
                    raise PageError(f"unsupported redirection in: {shlex.join(head)}")
                stdout, stderr, status = self.flightsim(argv, merge)
                for stage in pipeline[1:]:
                    stdout = apply_filter(stage, stdout)
                    status = 1 if stage[0] == "grep" and not stdout else 0
                shown += stdout + stderr
            elif head == ["echo", "exit $?"] and len(pipeline) == 1:
                shown, status = shown + f"exit {status}\n", 0
            elif head[0] in ("tail", "head") and len(pipeline) == 1 and len(head) == 3:
                path = self.root / head[2]
                shown += apply_filter(head[:2], path.read_text())
                status = 0
            else:
                raise PageError(f"unsupported command: {shlex.join(head)}")
        return shown

    def python_example(self, code: str) -> str:
        """The stdout of a Python example run from the root by the project's interpreter."""
        try:
            result = subprocess.run([self.python, "-c", code], cwd=self.root, timeout=self.timeout,
                                    capture_output=True, text=True)
        except OSError as error:
            raise PageError(f"cannot run {self.python}: {error}")
        except subprocess.TimeoutExpired:
            raise PageError(f"Python example timed out after {self.timeout:g} s")
        if result.returncode != 0:
            last = (result.stderr.strip().splitlines() or ["(no message)"])[-1]
            raise PageError(f"Python example exited {result.returncode}: {last}")
        return result.stdout

    def document(self, command: str):
        if command not in self.json_cache:
            stdout, stderr, status = self.flightsim([PROGRAM] + shlex.split(command), merge=False)
            if status != 0:
                raise PageError(f"`flightsim {command}` exited {status}: {stderr.strip()}")
            self.json_cache[command] = json.loads(stdout)
        return self.json_cache[command]


def walk(document, path: str):
    """The value at a path such as `lateral.modes[name=roll].eigenvector[state=phi].magnitude`."""
    value = document
    for key, index in re.findall(r"([^.\[\]]+)|\[([^\]]+)\]", path):
        try:
            if key:
                value = value[key]
            elif "=" in index:
                field, wanted = index.split("=", 1)
                value = next(item for item in value if str(item.get(field)) == wanted)
            else:
                value = value[int(index)]
        except (KeyError, IndexError, StopIteration, TypeError, ValueError):
            raise PageError(f"path {path}: nothing at '{key or index}'")
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise PageError(f"path {path}: not a number ({value!r})")
    return float(value)


def compared_value(attrs: dict, runner: Runner) -> float:
    document = runner.document(attrs["cmd"])
    value = walk(document, attrs["path"])
    if "ref" in attrs:
        ref = walk(document, attrs["ref"])
        op = attrs.get("op", "ratio")
        if op == "ratio":
            value = value / ref
        elif op == "phase":
            value = -((-(value - ref) + 180.0) % 360.0 - 180.0)
        else:
            raise PageError(f"unknown op '{op}' (ratio or phase)")
    return value * float(attrs.get("scale", "1"))


def within(value: float, notes: float, tol: str) -> bool:
    if tol.endswith("%"):
        return abs(value - notes) <= float(tol[:-1]) / 100.0 * abs(notes)
    return abs(value - notes) <= float(tol)


# Code spans starting with one of these name a file or folder of the repository.
PATH_ROOTS = ("apps/", "bench/", "cmake/", "data/", "docs/", "examples/", "fuzz/", "include/",
              "python/", "scripts/", "src/", "tests/", "tools/", ".ci/")
LINK = re.compile(r"\]\((?P<target>[^)\s]+)\)")
CODE_PATH = re.compile(r"`(?P<path>(?:" + "|".join(re.escape(r) for r in PATH_ROOTS) +
                       r")[^`\s]*)`")
# A span that is a pattern or a template, not one path: `src/X.cpp`, `tests/test_*.cpp`, `<dir>`.
PLACEHOLDER = re.compile(r"[*?<>{}$]|\.\.\.|…|(^|/)[A-Z]\.[a-z]+$|(^|/)(X|NAME|FILE|N)(/|\.|_|$)")


def missing_paths(text: str, page: pathlib.Path, root: pathlib.Path) -> list:
    """(offset, path) of every link target and repository path in code that does not exist."""
    found = []
    for match in LINK.finditer(text):
        target = match.group("target").split("#", 1)[0]
        if not target or re.match(r"^[a-z][a-z0-9+.-]*:", target):  # an anchor, a URL, mailto:
            continue
        if not ((page.parent / target).exists() or (root / target).exists()):
            found.append((match.start(), target))
    for match in CODE_PATH.finditer(text):
        path = match.group("path").split(":", 1)[0].rstrip(".,;")
        if PLACEHOLDER.search(path):
            continue
        if not (root / path).exists():
            found.append((match.start(), path))
    return found


def check_page(path: pathlib.Path, runner: Runner, label: str):
    """Returns (new text, stale findings, failures, skipped Python examples) for one page."""
    text = path.read_text()
    stale, failures, skipped = [], [], []

    def line_of(offset: int) -> int:
        return text.count("\n", 0, offset) + 1

    def block(match: re.Match) -> str:
        where = f"{label}:{line_of(match.start())}"
        try:
            output = runner.example(match.group(2))
        except PageError as error:
            failures.append(f"{where}: {error}")
            return match.group(0)
        if output and not output.endswith("\n"):
            output += "\n"
        if output != match.group(3):
            stale.append(f"{where}: example out of date: {match.group(2)}")
        fence = match.group(0).split("\n", 1)[0]
        return f"{fence}\n{match.group(1)}\n{output}```"

    def compare(match: re.Match) -> str:
        where = f"{label}:{line_of(match.start())}"
        try:
            words = shlex.split(match.group("attrs"))
            if not all("=" in word for word in words):
                raise PageError("compare marker attributes are NAME=VALUE")
            attrs = dict(word.split("=", 1) for word in words)
            missing = {"notes", "tol", "cmd", "path"} - attrs.keys()
            if missing:
                raise PageError(f"compare marker lacks {', '.join(sorted(missing))}")
            value = compared_value(attrs, runner)
        except (PageError, ValueError) as error:
            failures.append(f"{where}: {error}")
            return match.group(0)
        shown = format(value, attrs.get("fmt", ".6g"))
        if not within(value, float(attrs["notes"]), attrs["tol"]):
            failures.append(f"{where}: flightsim {shown} parts from the notes' {attrs['notes']} "
                            f"by more than {attrs['tol']} ({attrs['path']})")
        if shown != match.group("shown"):
            stale.append(f"{where}: shown value {match.group('shown') or '(none)'} is out of date: {shown}")
        return match.group(0)[: match.start("shown") - match.start()] + shown

    def python_example(match: re.Match) -> str:
        where = f"{label}:{line_of(match.start())}"
        if runner.python is None:
            skipped.append(where)
            return match.group(0)
        try:
            output = runner.python_example(match.group("code"))
        except PageError as error:
            failures.append(f"{where}: {error}")
            return match.group(0)
        if output != match.group("shown"):
            stale.append(f"{where}: Python example out of date")
        return match.group(0)[: match.start("shown") - match.start()] + output + "```"

    def verbatim(match: re.Match) -> str:
        where = f"{label}:{line_of(match.start())}"
        try:
            source = (runner.root / match.group("path")).read_text()
        except OSError as error:
            failures.append(f"{where}: verbatim source unreadable: {error}")
            return match.group(0)
        if source != match.group("body"):
            stale.append(f"{where}: block differs from {match.group('path')}")
        return match.group(0)[: match.start("body") - match.start()] + source + "```"

    # Inside example outputs a path is the program's text, not a reference of the page.
    prose = BLOCK.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    for offset, missing in missing_paths(prose, path, runner.root):
        failures.append(f"{label}:{line_of(offset)}: no such file or folder: {missing}")

    text = VERBATIM.sub(verbatim, text)
    text = PYTHON_EXAMPLE.sub(python_example, text)
    updated = BLOCK.sub(block, text)
    text = updated  # line numbers of the markers refer to the page with its blocks refreshed
    updated = COMPARE.sub(compare, updated)
    return updated, stale, failures, skipped


def pages_of(root: pathlib.Path) -> list:
    pages = [root / "README.md"] + sorted((root / "docs").rglob("*.md"))
    return [page for page in pages if page.is_file()]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="report stale pages, exit 1 (default)")
    mode.add_argument("--update", action="store_true", help="rewrite stale example outputs and values")
    parser.add_argument("--root", type=pathlib.Path, default=ROOT,
                        help="repository root: commands run there (default: this script's repository)")
    parser.add_argument("--binary", default=None, help="flightsim executable (default: ROOT/build/bin/flightsim)")
    parser.add_argument("--python", default=None,
                        help="interpreter of the Python examples (default: ROOT/.venv/bin/python if it exists)")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds allowed per command (default 120)")
    parser.add_argument("pages", nargs="*", type=pathlib.Path,
                        help="pages to check (default: README.md and docs/**/*.md under ROOT)")
    args = parser.parse_args(argv)
    root = args.root.resolve()
    binary = str(pathlib.Path(args.binary).resolve()) if args.binary else str(root / PROGRAM)
    pages = [page.resolve() for page in args.pages] or pages_of(root)
    python = args.python
    if python is None and (root / ".venv" / "bin" / "python").exists():
        python = str(root / ".venv" / "bin" / "python")

    all_stale, all_failures, all_skipped, examples = [], [], [], 0
    with tempfile.TemporaryDirectory(prefix="check_docs.") as scratch:
        runner = Runner(root, binary, args.timeout, pathlib.Path(scratch), args.update, python)
        for page in pages:
            label = str(page.relative_to(root)) if page.is_relative_to(root) else str(page)
            original = page.read_text()
            examples += sum(len(kind.findall(original)) for kind in (BLOCK, COMPARE, VERBATIM, PYTHON_EXAMPLE))
            updated, stale, failures, skipped = check_page(page, runner, label)
            all_stale += stale
            all_failures += failures
            all_skipped += skipped
            if args.update and updated != original:
                page.write_text(updated)
    for finding in all_failures + ([] if args.update else all_stale):
        print(finding)
    if args.update:
        print(f"check_docs: {len(all_stale)} stale item(s) rewritten in {len(pages)} page(s)")
    else:
        print(f"check_docs: {examples} examples and comparisons in {len(pages)} page(s), "
              f"{len(all_stale)} stale, {len(all_failures)} failing"
              + (f", {len(all_skipped)} Python example(s) skipped (no .venv)" if all_skipped else ""))
    return 1 if all_failures or (all_stale and not args.update) else 0


if __name__ == "__main__":
    sys.exit(main())
