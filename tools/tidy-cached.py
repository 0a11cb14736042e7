#!/usr/bin/env python3
"""clang-tidy on translation units, skipping the units it already passed.

Usage: tools/tidy-cached.py BUILD_DIR FILE...

A unit is skipped when its key is in the cache: the SHA-256 of clang-tidy's
version, the .clang-tidy file, the unit's compile flags and its preprocessed
text (every header it includes, expanded), with the checkout's path replaced
by a mark so that another clone (CI's) finds the same key. Only units that
passed with no warning are recorded, so a failure is always re-run and shown.
The cache is $FINEPLAN_TIDY_CACHE, or ~/.cache/fineplan-tidy; remove it to
check everything again. Two units at a time (the machine has two cores); each
unit's messages stay together. Exit status 1 when a unit has a warning or an
error (WarningsAsErrors makes every warning an error).
"""
import concurrent.futures
import hashlib
import json
import os
import shlex
import subprocess
import sys


def main() -> int:
    build, files = sys.argv[1], sys.argv[2:]
    root = os.getcwd()
    cache = os.environ.get("FINEPLAN_TIDY_CACHE") or os.path.join(
        os.path.expanduser("~"), ".cache", "fineplan-tidy")
    os.makedirs(cache, exist_ok=True)
    with open(os.path.join(build, "compile_commands.json")) as f:
        commands = {os.path.realpath(e["file"]): e for e in json.load(f)}
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True,
                             text=True).stdout
    with open(".clang-tidy", "rb") as f:
        config = f.read()

    def key_of(path: str) -> str:
        entry = commands[os.path.realpath(path)]
        args = shlex.split(entry["command"]) if "command" in entry else entry["arguments"]
        if os.path.basename(args[0]) == "ccache":
            args = args[1:]
        # The same flags, preprocessing only, to standard output.
        pre, skip = [], False
        for a in args:
            if skip:
                skip = False
            elif a == "-o":
                skip = True
            elif a != "-c":
                pre.append(a)
        text = subprocess.run(pre + ["-E", "-o", "-"], cwd=entry["directory"],
                              capture_output=True, check=True).stdout
        h = hashlib.sha256()
        for part in (version.encode(), config, " ".join(pre).encode(), text):
            h.update(part.replace(root.encode(), b"@SOURCE@"))
            h.update(b"\0")
        return h.hexdigest()

    def check(path: str):
        key = key_of(path)
        mark = os.path.join(cache, key)
        if os.path.exists(mark):
            return path, True, ""
        r = subprocess.run(["clang-tidy", "--quiet", "-p", build, path],
                           capture_output=True, text=True)
        # The verdict is standard output's (a unit's diagnostics); standard
        # error holds only clang-tidy's "N warnings generated" counts.
        clean = "warning:" not in r.stdout and "error:" not in r.stdout
        if clean:
            open(mark, "w").close()
        return path, False, "" if clean else r.stdout

    cached = failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for path, hit, out in pool.map(check, files):
            cached += hit
            if out:
                failed += 1
                lines = [l for l in out.splitlines() if "warning:" in l or "error:" in l]
                print("\n".join(lines[:50]))
    print(f"clang-tidy: {len(files)} translation units checked, {cached} of them unchanged "
          f"since a clean check (cache {cache})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
