#!/usr/bin/env python3
"""Publishes a full `omnitopo bench` run: copies DIR/bench.md, bench.json and the plots to docs/results/ and
rewrites README.md's "Results" section (between the results markers) from bench.md's tables.

usage: python3 ci/publish_results.py BENCH_DIR
"""
import pathlib
import re
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
SECTIONS = ["Table I", "Table II", "Runs", "Scaling", "Goals"]


def sections(md: str) -> dict:
    """bench.md's '## ' sections by title prefix."""
    out = {}
    for block in re.split(r"^## ", md, flags=re.M)[1:]:
        title, _, body = block.partition("\n")
        out[title.strip()] = body.strip()
    return out


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    src = pathlib.Path(sys.argv[1])
    bench_md = src / "bench.md"
    if not bench_md.is_file():
        print(f"{bench_md}: no bench.md (run `omnitopo bench --out {src}` first)", file=sys.stderr)
        return 1
    md = bench_md.read_text()
    if "**Incomplete" in md:
        print(f"{bench_md}: the bench did not finish; publish a full run only", file=sys.stderr)
        return 1
    machine = next((l for l in md.splitlines() if l.startswith("Machine:")), None)
    if machine is None:
        print(f"{bench_md}: no 'Machine:' line", file=sys.stderr)
        return 1
    found = sections(md)
    dest = ROOT / "docs" / "results"
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir(parents=True)
    for f in [bench_md, src / "bench.json", *sorted(src.glob("*.png"))]:
        shutil.copy2(f, dest / f.name)

    lines = [BEGIN, "", "From `omnitopo bench --jobs 2 --out DIR` and `python3 ci/publish_results.py DIR`; the whole",
             "report with every plot is [docs/results/bench.md](docs/results/bench.md).", "", machine, ""]
    for name in SECTIONS:
        title = next((t for t in found if t.startswith(name)), None)
        if title is None:
            print(f"{bench_md}: no '## {name}' section", file=sys.stderr)
            return 1
        lines += [f"### {title}", "", found[title], ""]
    for world in ["tunnel", "forest"]:
        if (dest / f"progress_{world}.png").is_file():
            lines += [f"![{world}: coverage and explored volume over time](docs/results/progress_{world}.png)", ""]
    lines.append(END)

    readme = ROOT / "README.md"
    text = readme.read_text()
    block = "\n".join(lines)
    if BEGIN in text and END in text:
        text = text[: text.index(BEGIN)] + block + text[text.index(END) + len(END):]
    else:
        anchor = "\n## Commands"
        if anchor not in text:
            print(f"{readme}: no '## Commands' section to put Results before", file=sys.stderr)
            return 1
        text = text.replace(anchor, "\n## Results\n\n" + block + "\n" + anchor, 1)
    readme.write_text(text)
    print(f"published {bench_md} to {dest} and README.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
