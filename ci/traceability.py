#!/usr/bin/env python3
"""Spec traceability: every clause in spec/*.md has a contract in code naming it and a test tagged with it.

Prints the matrix clause -> contracts (file:line) -> tests, and exits 1 when a clause has no contract, no test,
a `Contract:` line whose predicate does not appear in the file that line names (`pred` in path/file.cpp), or
when a test names a clause that does not exist.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CLAUSE = re.compile(r"^## ([A-Z]+-\d+):\s*(.+)$")
CONTRACT_LINE = re.compile(r"^- Contract: ((?:`[^`]+`(?:, )?)+)(?: in (\S+))?")
PREDICATE = re.compile(r"`([^`]+)`")
MACRO = re.compile(r'OMNITOPO_(?:EXPECTS|ENSURES|INVARIANT)\(\s*"([A-Z]+-\d+)"')
TAG = re.compile(r"^\s*//\s*spec:\s*(.+)$")
TEST_NAME = re.compile(r"(?:RC_GTEST_PROP|TEST|TEST_F|TEST_P|TYPED_TEST)\(\s*(\w+)\s*,\s*(\w+)")
SOURCE_DIRS = ["core", "planner", "solvers", "perception", "sim", "baselines", "harness", "app"]


def clauses():
    out = {}
    for md in sorted((ROOT / "spec").glob("*.md")):
        if md.name == "README.md":
            continue
        current = None
        for n, line in enumerate(md.read_text(encoding="utf-8").splitlines(), 1):
            m = CLAUSE.match(line)
            if m:
                if m.group(1) in out:
                    sys.exit(f"{md.name}:{n}: clause {m.group(1)} defined twice")
                current = m.group(1)
                out[current] = {"title": m.group(2), "file": md.name, "predicate": None, "source": None}
            m = CONTRACT_LINE.match(line)
            if m and current:
                out[current]["predicate"] = PREDICATE.findall(m.group(1))
                out[current]["source"] = m.group(2).rstrip(".") if m.group(2) else None
    return out


def sources():
    for d in SOURCE_DIRS:
        for p in sorted((ROOT / d).rglob("*")):
            if p.suffix in (".h", ".hpp", ".cpp") and p.is_file():
                yield p


def main():
    spec = clauses()
    contracts = {k: [] for k in spec}
    unknown = []
    for p in sources():
        text = p.read_text(encoding="utf-8", errors="replace")
        for n, line in enumerate(text.splitlines(), 1):
            for cid in MACRO.findall(line):
                where = f"{p.relative_to(ROOT)}:{n}"
                (contracts[cid].append(where) if cid in contracts else unknown.append(f"{where} contract names {cid}"))
    tests = {k: [] for k in spec}
    for p in sorted((ROOT / "property_tests").rglob("*.cpp")):
        lines = p.read_text(encoding="utf-8", errors="replace").splitlines()
        for i, line in enumerate(lines):
            m = TAG.match(line)
            if not m:
                continue
            name = None
            for follow in lines[i + 1:i + 4]:
                t = TEST_NAME.search(follow)
                if t:
                    name = f"{t.group(1)}.{t.group(2)}"
                    break
            where = f"{p.relative_to(ROOT)}:{i + 1}"
            if not name:
                unknown.append(f"{where} spec tag is not directly above a test")
                continue
            for cid in m.group(1).split():
                (tests[cid].append(name) if cid in tests else unknown.append(f"{where} test {name} names {cid}"))

    failures = list(unknown)
    print(f"{'clause':10} {'contracts':>9} {'tests':>5}  title")
    for cid, c in spec.items():
        pred, source = c["predicate"], c["source"]
        if not pred:
            failures.append(f"{cid}: no 'Contract:' line in spec/{c['file']}")
        elif not source:
            failures.append(f"{cid}: the 'Contract:' line in spec/{c['file']} names no file (`predicate` in path/file)")
        elif not (ROOT / source).is_file():
            failures.append(f"{cid}: the file {source} named by its 'Contract:' line does not exist")
        else:
            text = (ROOT / source).read_text(encoding="utf-8", errors="replace")
            for one in pred:
                if not re.search(r"\b" + re.escape(one.split("::")[-1]) + r"\b", text):
                    failures.append(f"{cid}: predicate {one} does not appear in {source}, the file its clause names")
        if not contracts[cid]:
            failures.append(f"{cid}: no contract macro names it")
        if not tests[cid]:
            failures.append(f"{cid}: no test is tagged with it")
        print(f"{cid:10} {len(contracts[cid]):>9} {len(tests[cid]):>5}  {c['title']}")
        for w in contracts[cid]:
            print(f"{'':12}contract {w}")
        for t in sorted(set(tests[cid])):
            print(f"{'':12}test     {t}")
    if failures:
        print("\ntraceability FAILED:")
        for f in failures:
            print("  " + f)
        return 1
    print(f"\ntraceability ok: {len(spec)} clauses, each with a contract and a test")
    return 0


if __name__ == "__main__":
    sys.exit(main())
