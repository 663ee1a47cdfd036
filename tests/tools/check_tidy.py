#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Runs clang-tidy (.clang-tidy) over the product's sources in a build's compile database,
# skipping each file whose content, included project headers, flags and checks passed before.
"""Usage: tests/tools/check_tidy.py [--build DIR] [--jobs N] [--tests] [FILE...]

Checks every .cpp of base/, app/, drivers/ and ui/ (with --tests, tests/ too), or only FILEs,
as the build DIR (default: build) compiles it; run after configuring and building (the
generated headers). A file that passed is remembered in the cache (RANGEFINDER_TIDY_CACHE,
default /var/cache/rangefinder-ci/clang-tidy, else ~/.cache/rangefinder/clang-tidy) under a
key of its content, the content of every project header it includes, its compile command,
.clang-tidy and clang-tidy's version; it is re-checked when one of them changes.
Exit 0: clean; 1: findings (printed with file, line and check); 2: bad usage or no database.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PRODUCT = ("base/", "app/", "drivers/", "ui/")
INCLUDE = re.compile(rb'^\s*#\s*include\s*"([^"]+)"', re.MULTILINE)
FINDING = re.compile(r"^(\S+?):(\d+):\d+: (?:warning|error): .*\[([\w.,-]+)\]$", re.MULTILINE)


def fail(message):
    print(f"tidy: {message}", file=sys.stderr)
    sys.exit(2)


def cacheDir():
    if "RANGEFINDER_TIDY_CACHE" in os.environ:
        candidates = [Path(os.environ["RANGEFINDER_TIDY_CACHE"])]
    else:
        candidates = [Path("/var/cache/rangefinder-ci/clang-tidy"),
                      Path.home() / ".cache/rangefinder/clang-tidy"]
    for path in candidates:
        try:
            path.mkdir(parents=True, exist_ok=True)
            if os.access(path, os.W_OK):
                return path
        except OSError:
            continue
    fail(f"cannot write the cache {candidates[-1]} (set RANGEFINDER_TIDY_CACHE)")


def arguments(entry):
    return entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])


def includeDirs(args, directory):
    dirs = []
    for i, arg in enumerate(args):
        for flag in ("-I", "-iquote", "-isystem"):
            if arg == flag and i + 1 < len(args):
                dirs.append(Path(directory, args[i + 1]))
            elif arg.startswith(flag) and len(arg) > len(flag):
                dirs.append(Path(directory, arg[len(flag):]))
    return dirs


def projectHeaders(source, dirs):
    """The content of every quoted include reachable from source that resolves to a file."""
    seen, todo, contents = set(), [Path(source)], []
    while todo:
        path = todo.pop()
        text = path.read_bytes()
        contents.append(text)
        for name in INCLUDE.findall(text):
            name = name.decode()
            for base in [path.parent, *dirs]:
                candidate = base / name
                if candidate.is_file():
                    real = candidate.resolve()
                    if real not in seen:
                        seen.add(real)
                        todo.append(real)
                    break
    return contents


def cacheKey(entry, build, common):
    args = arguments(entry)
    if "-o" in args:  # the object's name does not change what clang-tidy sees
        i = args.index("-o")
        args = args[:i] + args[i + 2:]
    flags = " ".join(args).replace(str(build), "<build>").replace(str(ROOT), "<src>")
    digest = hashlib.sha256(common)
    digest.update(flags.encode())
    for text in projectHeaders(entry["file"], includeDirs(args, entry["directory"])):
        digest.update(hashlib.sha256(text).digest())
    return digest.hexdigest()


def runTidy(build, path):
    result = subprocess.run(["clang-tidy", "-p", str(build), "--quiet", str(path)],
                            capture_output=True, text=True)
    output = (result.stdout + result.stderr).replace(str(ROOT) + "/", "")
    output = re.sub(r"^\d+ warnings? (and \d+ errors? )?generated\.\n", "", output, flags=re.M)
    return result.returncode, output.strip()


def selectEntries(database, files, tests):
    entries = {}
    for entry in database:
        path = Path(entry["directory"], entry["file"]).resolve()
        try:
            relative = path.relative_to(ROOT).as_posix()
        except ValueError:
            continue
        entries[relative] = dict(entry, file=str(path))
    if files:
        wanted = [os.path.relpath(Path(f).resolve(), ROOT) for f in files]
        missing = [f for f in wanted if f not in entries]
        if missing:
            fail(f"not in the compile database: {' '.join(missing)} (a .cpp the build compiles)")
        return {f: entries[f] for f in wanted}
    prefixes = PRODUCT + (("tests/",) if tests else ())
    return {f: e for f, e in sorted(entries.items()) if f.startswith(prefixes)}


def main():
    parser = argparse.ArgumentParser(usage=__doc__.splitlines()[0][7:])
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--tests", action="store_true")
    parser.add_argument("files", nargs="*")
    options = parser.parse_args()
    build = Path(options.build).resolve()
    database = build / "compile_commands.json"
    if not database.is_file():
        fail(f"no {database}: configure first (cmake -S . -B build), then build")
    entries = selectEntries(json.loads(database.read_text()), options.files, options.tests)
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True, text=True).stdout
    checks = (ROOT / ".clang-tidy").read_text().splitlines()
    checks = [line for line in checks if not line.lstrip().startswith("#")]  # not the reasons
    common = (version + "\n".join(checks)).encode()
    cache = cacheDir()
    keys = {f: cacheKey(e, build, common) for f, e in entries.items()}
    todo = [f for f in entries if not (cache / keys[f]).exists()]
    start = time.monotonic()
    findings = {}
    with concurrent.futures.ThreadPoolExecutor(max(1, options.jobs)) as pool:
        runs = {pool.submit(runTidy, build, entries[f]["file"]): f for f in todo}
        for run in concurrent.futures.as_completed(runs):
            f, (code, output) = runs[run], run.result()
            if code == 0 and not FINDING.search(output):
                (cache / keys[f]).write_text(f + "\n")
            else:
                findings[f] = output or f"clang-tidy exited with {code}"
                print(f"--- {f}\n{findings[f]}\n", flush=True)
    report(entries, todo, findings, time.monotonic() - start)
    return 1 if findings else 0


def report(entries, todo, findings, seconds):
    checked = f"{len(entries)} files, {len(entries) - len(todo)} from the cache, " \
              f"{len(todo)} checked in {seconds:.0f} s"
    if not findings:
        print(f"tidy: clean ({checked})")
        return
    where = sorted({m for out in findings.values() for m in FINDING.findall(out)})
    print(f"tidy: FAILED in {len(findings)} of {checked}:")
    for path, line, checks in where:
        print(f"  {path}:{line}: {checks.replace(',-warnings-as-errors', '')}")
    print("Fix them (or disable a check with its reason in .clang-tidy; NOLINT(check) only with "
          "a reason on the line), then re-run one file with\n"
          f"  tests/tools/check_tidy.py {' '.join(sorted(findings)[:3])}")


if __name__ == "__main__":
    sys.exit(main())
