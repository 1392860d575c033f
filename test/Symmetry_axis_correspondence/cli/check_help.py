#!/usr/bin/env python3
"""Checks the help of the symaxis program: `symaxis --help` lists the commands and the exit
codes; for every command, `symaxis CMD --help` and `symaxis help CMD` print the same text on
stdout with exit 0, list the options every command takes, and every option listed is accepted
by the command's parser, as `--name VALUE` and as `--name=VALUE`. With --manual FILE, every option
of every command must also appear in that page of the manual.

usage: check_help.py SYMAXIS [--manual FILE]
"""
import re
import subprocess
import sys


def run(*args):
    r = subprocess.run(list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
    return r.returncode, r.stdout, r.stderr


def main():
    argv = sys.argv[1:]
    manual = None
    if "--manual" in argv:
        i = argv.index("--manual")
        manual = open(argv[i + 1], encoding="utf-8").read()
        del argv[i:i + 2]
    symaxis = argv[0]
    problems = []
    rc, top, err = run(symaxis, "--help")
    if rc != 0:
        sys.exit("symaxis --help: exit %d\n%s" % (rc, err))
    for code in range(0, 9):
        if not re.search(r"\b%d\b" % code, top.split("exit codes:")[-1]):
            problems.append("symaxis --help does not list exit code %d" % code)
    commands = re.findall(r"^  ([a-z][a-z-]*)  ", top.split("commands:")[1].split("\n\n")[0], re.M)
    if len(commands) < 8:
        problems.append("symaxis --help lists %d commands: %s" % (len(commands), commands))
    for cmd in commands:
        rc, text, err = run(symaxis, cmd, "--help")
        rc2, text2, _ = run(symaxis, "help", cmd)
        if rc != 0 or rc2 != 0 or text != text2 or err:
            problems.append("%s: --help exit %d, help exit %d, same text: %s, stderr %r"
                            % (cmd, rc, rc2, text == text2, err))
            continue
        if not text.startswith("usage: symaxis %s " % cmd):
            problems.append("%s --help does not start with its usage" % cmd)
        # option lines: "  -o, --out DIR   folder ... (default: NAME)"
        options = []
        for line in text.split("options:\n", 1)[-1].split("\n\n")[0].splitlines():
            m = re.match(r"^  (?:-(\w), )?\s*--([a-z][a-z0-9-]*)((?: [^ ]+)*?)  +\S", line)
            if m:
                options.append((m.group(2), m.group(3).split(), m.group(1)))
        names = [o[0] for o in options]
        for common in ("threads", "quiet", "help"):
            if common not in names:
                problems.append("%s --help does not list --%s" % (cmd, common))
        for name, values, short in options:
            if name == "help":
                continue
            dummy = ["1"] * len(values)
            for form in (["--" + name] + dummy, ["--%s=1" % name] if len(values) == 1 else None,
                         ["-" + short] + dummy if short else None):
                if form is None:
                    continue
                rc, out, err = run(symaxis, cmd, *form, "--help")
                if rc != 0 or out != text:
                    problems.append("%s: %s is listed but not accepted (exit %d: %s)"
                                    % (cmd, " ".join(form), rc, err.strip()))
            if manual is not None and not re.search(r"--%s\b" % re.escape(name), manual):
                problems.append("%s: --%s is not in the manual's page on the program" % (cmd, name))
        # the defaults shown are values, not placeholders
        for d in re.findall(r"\(default: ([^)]*)\)", text):
            if not d.strip():
                problems.append("%s --help shows an empty default" % cmd)
    rc, out, err = run(symaxis, "help", "frobnicate")
    if rc != 1 or "unknown command" not in err:
        problems.append("symaxis help frobnicate: exit %d, %r" % (rc, err))
    if problems:
        sys.exit("\n".join(problems))
    print("help of %d commands checked" % len(commands))


if __name__ == "__main__":
    main()
