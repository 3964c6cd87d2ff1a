#!/usr/bin/env python3
"""Reads the `crate::` and `super::` paths of src/ and checks the layers: no cycle between the
top-level modules of the library, none between the files of one module, and the order that
docs/architecture.md's table states: every module is in it, and uses only modules of a lower
layer or those its row names under "uses".

Usage: scripts/check_layers.py [--print]   (exit 1 on a cycle; --print shows the module order)

A module's files are `src/M.rs` or `src/M/**.rs`; `src/bin/` (the commands) is checked as the
top layer. Paths are read from code with comments and string literals stripped, so a doc
link counts only where the code names the module.
"""
import re
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"
ARCHITECTURE = SRC.parent / "docs" / "architecture.md"


def stated_layers():
    """docs/architecture.md's table: each module's layer and the modules its row says it uses."""
    layers, uses = {}, {}
    for line in ARCHITECTURE.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 4 or not cells[0].isdigit():
            continue
        names = re.findall(r"`([^`]+)`", cells[1])
        said = set(re.findall(r"`([a-z_]+)`", cells[3]))
        for name in names:
            top = "bin" if name.startswith("bin/") else name
            layers[top] = int(cells[0])
            uses.setdefault(top, set()).update(said)
    return layers, uses


def order_errors(modules):
    """Each use that the stated order does not allow, and each module the table leaves out."""
    layers, uses = stated_layers()
    out = []
    for m in sorted(modules):
        if m == "lib":  # the crate root declares the modules
            continue
        if m not in layers:
            out.append(f"module {m} is not in {ARCHITECTURE.name}'s table of layers")
            continue
        for t in sorted(modules[m]):
            if t not in layers:
                continue
            if not (layers[t] < layers[m] or t in uses[m]):
                out.append(
                    f"{m} (layer {layers[m]}) uses {t} (layer {layers[t]}): a module uses only modules below it, or those its row names"
                )
    return out


def strip(text: str) -> str:
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r'r#*"(?:.|\n)*?"#*', '""', text)
    return re.sub(r'"(?:\\.|[^"\\])*"', '""', text)


def top_module(path: Path) -> str:
    rel = path.relative_to(SRC)
    if rel.parts[0] == "bin":
        return "bin"
    return rel.parts[0].removesuffix(".rs")


def use_groups(code: str):
    """Every path a `use` item names, braces expanded one level deep enough for crate::{a, b}."""
    for m in re.finditer(r"\buse\s+([^;]+);", code):
        yield from expand(re.sub(r"\s+", "", m.group(1)))
    for m in re.finditer(r"\b(crate|super|quadsim)::([A-Za-z_][A-Za-z0-9_]*)", code):
        yield f"{m.group(1)}::{m.group(2)}"


def expand(path: str):
    m = re.match(r"^(.*?)\{(.*)\}$", path)
    if not m:
        yield path
        return
    prefix, inner = m.groups()
    depth, start = 0, 0
    for i, ch in enumerate(inner + ","):
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif ch == "," and depth == 0:
            part = inner[start:i]
            start = i + 1
            if part:
                yield from expand(prefix + part)


def cycles(graph):
    """Strongly connected components with more than one member (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def order(graph):
    """Modules bottom first: each after everything it uses."""
    done, out = set(), []

    def visit(v):
        if v in done:
            return
        done.add(v)
        for w in sorted(graph.get(v, ())):
            visit(w)
        out.append(v)

    for v in sorted(graph):
        visit(v)
    return out


def main() -> int:
    modules, files = {}, {}
    for path in sorted(SRC.rglob("*.rs")):
        code = strip(path.read_text())
        top = top_module(path)
        modules.setdefault(top, set())
        rel = path.relative_to(SRC)
        folder = rel.parent
        for p in use_groups(code):
            parts = p.split("::")
            if top == "bin" and parts[0] == "quadsim":
                parts[0] = "crate"
            if parts[0] == "crate" and len(parts) > 1:
                target = parts[1]
                if target != top and ((SRC / f"{target}.rs").exists() or (SRC / target).is_dir()):
                    modules[top].add(target)
            elif parts[0] == "super" and len(parts) > 1 and path.name != "mod.rs":
                sibling = folder / f"{parts[1]}.rs"
                if (SRC / sibling).exists() and sibling != rel:
                    files.setdefault(str(rel), set()).add(str(sibling))
            if parts[0] == "crate" and len(parts) > 2 and path.name != "mod.rs":
                # crate::M::file inside module M: a dependency between M's files.
                if (SRC / parts[1]).is_dir() and rel.parts[0] == parts[1]:
                    sibling = Path(parts[1]) / f"{parts[2]}.rs"
                    if (SRC / sibling).exists() and sibling != rel:
                        files.setdefault(str(rel), set()).add(str(sibling))
    bad = cycles(modules) + cycles(files)
    if "--print" in sys.argv:
        for m in order(modules):
            print(f"{m}: {', '.join(sorted(modules[m])) or '-'}")
    for c in bad:
        print("cycle: " + " <-> ".join(c), file=sys.stderr)
    misordered = order_errors(modules)
    for e in misordered:
        print(e, file=sys.stderr)
    return 1 if bad or misordered else 0


if __name__ == "__main__":
    sys.exit(main())
