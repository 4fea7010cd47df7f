#!/usr/bin/env python3
"""Runs one case of the catalogue of malformed inputs (cases.json beside this file) against the
built `tremor` and checks how it is refused.

A case builds its input files in a fresh folder (from a shipped file with JSON pointers set or
removed, from text, from bytes, or as a folder), runs one command line there, and checks:
  - the exit code;
  - the first line of standard error against a regular expression, and for a refused input
    (exit 2) that it says what was expected and what was found and names the file or option;
  - that nothing was written: the folder holds exactly the case's own files afterwards, each
    unchanged, no results folder, no `.NAME.staging-*`, `.NAME.old-*`, `.NAME.tmp-*` or lock
    file, and standard output is empty;
  - for an input that could explode, a bound on the wall time and on the memory (RLIMIT_AS in the
    child: a run that tries to allocate past it dies, and the case fails).

Usage: run_case.py --tremor BIN --source DIR --work DIR CASE   (or --list)
Exit 0 when the case holds, 1 when it does not, 77 when it cannot run on this machine.
"""

import argparse
import hashlib
import json
import os
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


class Failure(Exception):
    pass


def load_catalogue(path):
    with open(path, encoding="utf-8") as f:
        catalogue = json.load(f)
    names = set()
    for case in catalogue["cases"]:
        if case["name"] in names:
            raise SystemExit("catalogue: case name used twice: " + case["name"])
        names.add(case["name"])
    return catalogue


def pointer_tokens(pointer):
    if pointer == "":
        return []
    if not pointer.startswith("/"):
        raise SystemExit("catalogue: a pointer must start with '/': " + pointer)
    return [t.replace("~1", "/").replace("~0", "~") for t in pointer[1:].split("/")]


def pointer_parent(doc, pointer):
    tokens = pointer_tokens(pointer)
    node = doc
    for t in tokens[:-1]:
        node = node[int(t)] if isinstance(node, list) else node[t]
    return node, tokens[-1]


def pointer_set(doc, pointer, value):
    if pointer == "":
        return value
    parent, last = pointer_parent(doc, pointer)
    if isinstance(parent, list):
        if last == "-":
            parent.append(value)
        else:
            parent[int(last)] = value
    else:
        parent[last] = value
    return doc


def pointer_remove(doc, pointer):
    parent, last = pointer_parent(doc, pointer)
    if isinstance(parent, list):
        del parent[int(last)]
    else:
        del parent[last]


def substitute(value, mapping):
    """Replaces {dir} and {source} in every string of a JSON value, and expands a command-line
    argument {"repeat": TEXT, "times": N, "separator": SEP} into TEXT written N times."""
    if isinstance(value, dict) and "repeat" in value:
        return value.get("separator", "").join([value["repeat"]] * value["times"])
    if isinstance(value, str):
        for k, v in mapping.items():
            value = value.replace("{" + k + "}", v)
        return value
    if isinstance(value, list):
        return [substitute(v, mapping) for v in value]
    if isinstance(value, dict):
        return {k: substitute(v, mapping) for k, v in value.items()}
    return value


def build_file(spec, work, mapping):
    """Creates one input of a case; returns its path."""
    path = os.path.join(work, spec["path"])
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if spec.get("dir"):
        os.makedirs(path, exist_ok=True)
        return path
    if "device" in spec:  # a character device (major, minor), e.g. [1, 7]: a full disk
        major, minor = spec["device"]
        try:
            os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(major, minor))
        except OSError as e:
            raise SystemExit(SKIP) from e
        return path
    if "hex" in spec:
        data = bytes.fromhex(spec["hex"])
    elif "text" in spec:
        data = substitute(spec["text"], mapping).encode("utf-8")
        if "repeat" in spec:  # text written `repeat` times (deep nesting)
            data = data * spec["repeat"]
        if "then" in spec:
            data += substitute(spec["then"], mapping).encode("utf-8") * spec.get("then_repeat", 1)
    else:
        with open(os.path.join(mapping["source"], spec["from"]), encoding="utf-8") as f:
            doc = json.load(f)
        for p in spec.get("remove", []):
            pointer_remove(doc, p)
        for p, v in spec.get("set", {}).items():
            doc = pointer_set(doc, p, substitute(v, mapping))
        raws = {}
        for i, (p, text) in enumerate(spec.get("raw", {}).items()):
            marker = "@@raw-%d@@" % i
            doc = pointer_set(doc, p, marker)
            raws['"' + marker + '"'] = text
        out = json.dumps(doc, indent=2, ensure_ascii=False) + "\n"
        for marker, text in raws.items():
            out = out.replace(marker, text)
        data = out.encode("utf-8")
        for old, new in spec.get("replace_bytes", []):
            data = data.replace(bytes.fromhex(old), bytes.fromhex(new))
    if "truncate" in spec:
        data = data[: int(len(data) * spec["truncate"])] if isinstance(spec["truncate"], float) else data[: spec["truncate"]]
    with open(path, "wb") as f:
        f.write(data)
    return path


def snapshot(work):
    """Every path under `work` (not following links) with a digest of each regular file."""
    out = {}
    for root, dirs, files in os.walk(work):
        for name in dirs + files:
            p = os.path.join(root, name)
            rel = os.path.relpath(p, work)
            st = os.lstat(p)
            if stat.S_ISREG(st.st_mode):
                with open(p, "rb") as f:
                    out[rel] = hashlib.sha256(f.read()).hexdigest()
            elif stat.S_ISLNK(st.st_mode):
                out[rel] = "link"
            elif stat.S_ISDIR(st.st_mode):
                out[rel] = "dir"
            else:
                out[rel] = "special"
    return out


# Set by --sanitized: the binary runs under AddressSanitizer, which reserves terabytes of address
# space for its shadow memory (so no RLIMIT_AS can hold it) and runs several times slower. The
# memory bounds are then the Release run's to check, and the time bounds are ten times longer.
SANITIZED = False


def limits(case):
    """The child's limits: its address space (an input that could explode), the size of any file it
    writes (a full disk: a write past it fails with EFBIG instead of raising SIGXFSZ), no core."""
    def apply():
        if case.get("max_memory_mb") and not SANITIZED:
            b = int(case["max_memory_mb"]) * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (b, b))
        if case.get("max_file_bytes"):
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (case["max_file_bytes"], case["max_file_bytes"]))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def run(tremor, args, work, case, stdout_path=None):
    stdout = open(stdout_path, "wb") if stdout_path else subprocess.PIPE
    try:
        start = time.monotonic()
        p = subprocess.Popen([tremor] + args, cwd=work, stdin=subprocess.DEVNULL, stdout=stdout, stderr=subprocess.PIPE,
                             preexec_fn=limits(case))
        try:
            out, err = p.communicate(timeout=case.get("timeout_s", 60))
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
            raise Failure("did not finish within %s s" % case.get("timeout_s", 60))
        return p.returncode, out or b"", err, time.monotonic() - start
    finally:
        if stdout_path:
            stdout.close()


def first_line(err):
    text = err.decode("utf-8", errors="replace")
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[0] if lines else ""


def check_message(case, line):
    expected = case["exit"]
    if "stderr" in case and not re.search(case["stderr"], line):
        raise Failure("first line of stderr %r does not match %r" % (line, case["stderr"]))
    for s in case.get("names", []):
        if s not in line:
            raise Failure("first line of stderr %r does not name %r" % (line, s))
    if expected == 2:
        if not line.startswith("tremor: error: "):
            raise Failure("a refused input reads 'tremor: error: ...', found %r" % line)
        if "expected " not in line:
            raise Failure("a refused input says what was expected; first line %r" % line)
        if not case.get("no_found") and "found " not in line:
            raise Failure("a refused input says what was found; first line %r" % line)
        if not case.get("names"):
            raise Failure("catalogue: a case with exit 2 lists the file, pointer or option its message names")
    if expected == 1 and not case.get("internal") and "internal error" in line:
        raise Failure("a failed run is not an internal error: %r" % line)


def check_no_output(case, before, after):
    allowed = set(case.get("may_write", []))
    added = sorted(set(after) - set(before) - allowed)
    removed = sorted(set(before) - set(after))
    changed = sorted(k for k in before if k in after and before[k] != after[k] and k not in allowed)
    if added:
        raise Failure("partial output left behind: " + ", ".join(added))
    if removed:
        raise Failure("inputs removed: " + ", ".join(removed))
    if changed:
        raise Failure("inputs changed: " + ", ".join(changed))


def check_bounds(case, seconds):
    bound = case.get("max_seconds")
    if bound is not None and SANITIZED:
        bound = 10 * bound
    if bound is not None and seconds > bound:
        raise Failure("took %.2f s, more than the bound of %s s" % (seconds, bound))


def run_concurrent(tremor, case, work, mapping):
    """`concurrent` runs of one command at once (each --force into one folder): every run ends with an
    allowed exit code, at least one writes, and the folder is whole with nothing left beside it."""
    args = substitute(case["args"], mapping)
    for _ in range(case.get("rounds", 1)):
        procs = [subprocess.Popen([tremor] + args, cwd=work, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE) for _ in range(case["concurrent"])]
        codes = []
        for p in procs:
            _, err = p.communicate(timeout=case.get("timeout_s", 60))
            codes.append(p.returncode)
            if p.returncode not in case["exits"]:
                raise Failure("a concurrent run exited %d (allowed %s): %s" % (p.returncode, case["exits"], first_line(err)))
            if p.returncode != 0 and "stderr" in case and not re.search(case["stderr"], first_line(err)):
                raise Failure("a concurrent run's refusal %r does not match %r" % (first_line(err), case["stderr"]))
        if 0 not in codes:
            raise Failure("no concurrent run wrote the folder: exit codes %s" % codes)
        for rel in case["expect_files"]:
            if not os.path.isfile(os.path.join(work, rel)):
                raise Failure("the folder lacks %s after the concurrent runs" % rel)
        leftovers = [n for n in os.listdir(os.path.dirname(os.path.join(work, case["expect_files"][0]))) if n.startswith(".") and
                     re.search(r"\.(staging|old|tmp)-|\.lock$", n)]
        if leftovers:
            raise Failure("left beside the folder: " + ", ".join(sorted(leftovers)))


def run_case(args, case):
    work = os.path.join(args.work, case["name"])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # Problems name their models as models/...: the shipped ones, reached through a link.
    os.symlink(os.path.join(args.source, "problems", "models"), os.path.join(work, "models"))
    mapping = {"dir": work, "source": args.source}
    for spec in case.get("files", []):
        build_file(spec, work, mapping)
    if "concurrent" in case:
        run_concurrent(args.tremor, case, work, mapping)
        return
    before = snapshot(work)
    stdout_path = substitute(case["stdout"], mapping) if "stdout" in case else None
    code, out, err, seconds = run(args.tremor, substitute(case["args"], mapping), work, case, stdout_path)
    line = first_line(err)
    if code != case["exit"]:
        raise Failure("exit code %d, expected %d; first line of stderr: %r" % (code, case["exit"], line))
    check_message(case, line)
    if code != 0:
        if out:
            raise Failure("a refused run printed to standard output: %r" % out[:200])
        check_no_output(case, before, snapshot(work))
    check_bounds(case, seconds)
    print("ok: exit %d in %.2f s: %s" % (code, seconds, line))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tremor")
    parser.add_argument("--source")
    parser.add_argument("--work")
    parser.add_argument("--catalogue", default=os.path.join(HERE, "cases.json"))
    parser.add_argument("--list", action="store_true")
    parser.add_argument("--sanitized", action="store_true", help="the binary is built with the sanitizers (see SANITIZED)")
    parser.add_argument("case", nargs="?")
    args = parser.parse_args()
    global SANITIZED
    SANITIZED = args.sanitized
    catalogue = load_catalogue(args.catalogue)
    if args.list:
        for c in catalogue["cases"]:
            print(("pending  " if c.get("pending") else "         ") + c["class"] + ": " + c["name"])
        return 0
    args.tremor = os.path.abspath(args.tremor)
    args.source = os.path.abspath(args.source)
    args.work = os.path.abspath(args.work)
    case = next((c for c in catalogue["cases"] if c["name"] == args.case), None)
    if case is None:
        print("no case named %r in %s" % (args.case, args.catalogue))
        return 1
    shown = [a if isinstance(a, str) else "<%s x %d>" % (a["repeat"], a["times"]) for a in case["args"]]
    print("case %s (%s): tremor %s" % (case["name"], case["class"], " ".join(shown)))
    try:
        run_case(args, case)
    except Failure as e:
        print("FAILED: " + str(e))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
