#!/usr/bin/env python3
"""Per-crate wasm size from `twiggy top` (a wasm with its name section, e.g. from
`ROTLAB_WASM_NAMES=1 bash web/build.sh`, then
$CARGO_TARGET_DIR/rotlab-web/names-*/).

    python3 tests/bench/wasm_crates.py FILE.wasm [FILE2.wasm]     # one column per file

Each item's shallow size goes to the crate its demangled name starts with (for
`<a::T as b::Tr>::f` the crate of the type, a; generic shims and data segments get their own rows).
Prints a Markdown table: raw bytes per crate, and, per file, the share of the code section.
"""
import collections
import csv
import io
import os
import re
import shutil
import subprocess
import sys

CRATE_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def crate_of(name: str) -> str:
    n = name.strip()
    if n.startswith("data[") or n.startswith("data segment"):
        return "(data segments: fonts, tables, strings)"
    if n.startswith("code[") or n.startswith("func["):
        return "(unnamed functions)"
    if n in ("\"function names\" subsection", "name section") or n.startswith("custom section"):
        return "(custom sections)"
    if n.startswith("table[") or n.startswith("elem[") or n.startswith("type[") or n.startswith("global[") or n.startswith("import ") or n.startswith("export "):
        return "(wasm tables, types, imports, exports)"
    # strip leading `<` / `&` / `dyn ` / `impl ` to reach the first path
    while True:
        n2 = re.sub(r"^(<|&|\*const |\*mut |mut |dyn |impl |\[|\()", "", n)
        if n2 == n:
            break
        n = n2
    m = CRATE_RE.match(n)
    if not m:
        return "(other)"
    c = m.group(0)
    if c in ("core", "alloc", "std", "compiler_builtins"):
        # a std generic instantiated for our types is still std's code
        return "std/core/alloc"
    if c.startswith("__wbg") or c.startswith("__wbindgen") or c.startswith("wasm_bindgen"):
        return "wasm_bindgen"
    if c in ("dlmalloc", "memcpy", "memset", "memmove", "memcmp"):
        return "std/core/alloc"
    if len(c) == 1 and c.isupper():
        return "(generic <T as Trait> shims)"
    return c


def sizes(path):
    twiggy = shutil.which("twiggy") or os.path.expanduser("~/.cargo/bin/twiggy")
    out = subprocess.run([twiggy, "top", "-n", "1000000", "--format", "csv", path], check=True, capture_output=True, text=True).stdout
    per = collections.Counter()
    total = 0
    for row in csv.DictReader(io.StringIO(out)):
        name = row.get("Name") or row.get("name") or ""
        size = int(row.get("ShallowSize") or row.get("shallow_size") or 0)
        if name.startswith("Σ") or name.startswith("... and"):
            continue
        per[crate_of(name)] += size
        total += size
    return per, total


def main():
    paths = sys.argv[1:]
    if not paths:
        sys.exit(__doc__)
    cols = [sizes(p) for p in paths]
    crates = collections.Counter()
    for per, _ in cols:
        crates.update(per)
    head = "| crate | " + " | ".join(f"{p.rsplit('/', 1)[-1]} bytes (%)" for p in paths) + " |"
    print(head)
    print("|---|" + "---:|" * len(paths))
    for c, _ in crates.most_common(40):
        cells = []
        for per, total in cols:
            v = per.get(c, 0)
            cells.append(f"{v:,} ({100 * v / total:.1f})")
        print(f"| {c} | " + " | ".join(cells) + " |")
    rest = [sum(v for c, v in per.items() if c not in dict(crates.most_common(40))) for per, _ in cols]
    print("| (rest) | " + " | ".join(f"{r:,}" for r in rest) + " |")
    print("| **total** | " + " | ".join(f"{t:,}" for _, t in cols) + " |")


if __name__ == "__main__":
    main()
