#!/usr/bin/env python3
"""Rerun the commands quoted in the docs and put their real output in place.

Every fenced ``` or ```text block whose first line is `$ tyrering ...` (a trailing backslash continues
the command on the next line) is rerun with the release binary (`target/release/tyrering`,
built first with `cargo build --release`), stdout and stderr together, from a scratch directory
that sees the repository's `docs/` (so that `--plot docs/img/...` writes where the page links).
A block that ended in a line `...` keeps as many output lines as before, then `...`.

    python3 scripts/refresh_doc_outputs.py docs/examples.md docs/frf.md   # or no argument: all
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "tyrering")
BLOCK = re.compile(r"```(text)?\n(\$ tyrering .*?)```\n", re.S)


def refresh(block: str, scratch: str) -> str:
    lines = block.rstrip("\n").split("\n")
    cmd_lines = [lines[0]]
    while cmd_lines[-1].endswith("\\"):
        cmd_lines.append(lines[len(cmd_lines)])
    old_output = lines[len(cmd_lines):]
    truncated = bool(old_output) and old_output[-1].strip() == "..."
    command = " ".join(l.rstrip("\\").strip() for l in cmd_lines)[2:]
    argv = command.replace("tyrering", BIN, 1)
    run = subprocess.run(
        argv, shell=True, cwd=scratch, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    if run.returncode != 0:
        sys.exit(f"`{command}` failed ({run.returncode}):\n{run.stdout}")
    out = run.stdout.rstrip("\n").split("\n")
    if truncated:
        out = out[: len(old_output) - 1] + ["..."]
    return "\n".join(cmd_lines + out) + "\n"


def main() -> None:
    files = sys.argv[1:] or [os.path.join("docs", f) for f in sorted(os.listdir(os.path.join(ROOT, "docs"))) if f.endswith(".md")]
    with tempfile.TemporaryDirectory() as scratch:
        os.symlink(os.path.join(ROOT, "docs"), os.path.join(scratch, "docs"))
        for f in files:
            path = os.path.join(ROOT, f)
            text = open(path).read()
            count = [0]

            def sub(m):
                count[0] += 1
                print(f"{f}: {m.group(2).splitlines()[0]}", file=sys.stderr)
                return "```" + (m.group(1) or "") + "\n" + refresh(m.group(2), scratch) + "```\n"

            new = BLOCK.sub(sub, text)
            if new != text:
                open(path, "w").write(new)
            print(f"{f}: {count[0]} blocks", file=sys.stderr)


if __name__ == "__main__":
    main()
