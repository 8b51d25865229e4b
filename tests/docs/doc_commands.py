#!/usr/bin/env python3
"""Every command shown in README.md and docs/*.md runs as shown.

doc_commands.py SOURCE_DIR VSSS [--list]

Reads the fenced code blocks marked sh, bash or text (blocks without a language are synopses
with placeholders, not commands), joins lines continued with a backslash, drops comments, and
runs each command (after the document's earlier `NAME=value` lines) that is not listed in tests/docs/not_run.txt, in document order (README.md
first, then docs/*.md by name), with bash, in one scratch folder: the source tree's entries are
linked into it read-only by path, `vsss` is on PATH, build/release/app/vsss points at VSSS and
build/release/examples at the built examples beside it,
so outputs (game.rec, frames/, results/, ...) land in the scratch folder. A command must exit 0.
not_run.txt lists, with a reason, the commands this test does not run (long tournaments,
servers that wait for peers, ctest itself); an entry that no document shows any more fails too.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

LANGUAGES = {"sh", "bash", "text"}
TIMEOUT = 600  # s per command: a hang fails the test instead of stalling ctest


def commands_in(path):
    """(line number, command) for each command in the file's sh/bash/text blocks."""
    out = []
    block = None  # the open block's language, or None outside blocks
    pending, start = "", 0
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            fence = re.match(r"^\s*```(\w*)", line)
            if fence:
                block = None if block is not None else fence.group(1)
                continue
            if block not in LANGUAGES:
                continue
            text = line.strip()
            if not pending and (not text or text.startswith("#")):
                continue
            if not pending:
                start = number
            if text.endswith("\\"):
                pending += text[:-1].rstrip() + " "
                continue
            out.append((start, pending + text))
            pending = ""
    return out


def without_comment(command):
    """The command without a trailing '  # comment' (two spaces or more before the '#')."""
    return re.sub(r"\s{2,}#.*$", "", command).strip()


def read_not_run(path):
    """{command: reason} from lines 'COMMAND  # reason'."""
    entries = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            m = re.match(r"^(.*?)\s{2,}#\s*(.+)$", line)
            if not m:
                sys.exit(f"{path}:{number}: expected 'COMMAND  # reason'")
            entries[m.group(1).strip()] = m.group(2).strip()
    return entries


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: doc_commands.py SOURCE_DIR VSSS [--list]")
    source, vsss = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    docs = [os.path.join(source, "README.md")] + sorted(
        os.path.join(source, "docs", n) for n in os.listdir(os.path.join(source, "docs"))
        if n.endswith(".md"))
    shown = []
    for doc in docs:
        for number, command in commands_in(doc):
            shown.append((f"{os.path.relpath(doc, source)}:{number}", without_comment(command)))
    not_run = read_not_run(os.path.join(source, "tests", "docs", "not_run.txt"))
    if "--list" in sys.argv:
        for where, command in shown:
            print(f"{where}: {'NOT RUN ' if command in not_run else ''}{command}")
        return 0

    failures = []
    stale = sorted(set(not_run) - {c for _, c in shown})
    for command in stale:
        failures.append(f"tests/docs/not_run.txt lists a command no document shows: {command}")

    scratch = tempfile.mkdtemp(prefix="doc-commands-")
    try:
        for name in os.listdir(source):
            if name in ("build", "results", "out") or name.startswith("."):
                continue
            os.symlink(os.path.join(source, name), os.path.join(scratch, name))
        os.makedirs(os.path.join(scratch, "build", "release", "app"))
        os.symlink(vsss, os.path.join(scratch, "build", "release", "app", "vsss"))
        built_examples = os.path.join(os.path.dirname(os.path.dirname(vsss)), "examples")
        if os.path.isdir(built_examples):  # the example plugin (docs/EXTENDING.md)
            os.symlink(built_examples, os.path.join(scratch, "build", "release", "examples"))
        os.makedirs(os.path.join(scratch, ".bin"))
        os.symlink(vsss, os.path.join(scratch, ".bin", "vsss"))
        env = dict(os.environ, PATH=os.path.join(scratch, ".bin") + os.pathsep + os.environ["PATH"])
        assignments = {}  # per document: "A=strategy/trees/ablations" lines the later ones use
        for where, command in shown:
            doc = where.split(":")[0]
            if re.fullmatch(r"[A-Za-z_]\w*=\S+", command):
                assignments.setdefault(doc, []).append(command)
                continue
            command_run = " && ".join(assignments.get(doc, []) + [command])
            if command in not_run:
                print(f"not run  {where}: {command}  ({not_run[command]})")
                continue
            began = time.monotonic()
            try:
                done = subprocess.run(["bash", "-c", command_run], cwd=scratch, env=env,
                                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                      timeout=TIMEOUT, check=False)
                code, output = done.returncode, done.stdout.decode(errors="replace")
            except subprocess.TimeoutExpired:
                code, output = "timeout", ""
            took = time.monotonic() - began
            print(f"exit {code}  {took:6.1f} s  {where}: {command}")
            if code != 0:
                tail = "\n".join(output.splitlines()[-15:])
                failures.append(f"{where}: exit {code}: {command}\n{tail}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    for f in failures:
        print("FAILED " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
