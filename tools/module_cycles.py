#!/usr/bin/env python3
"""Finds module circles inside every crate of the workspace (no circles: ARCHITECTURE.md).

For each crate under `src/` and `crates/*/src/`, every `crate::`, `super::` and `self::` path in
non-test code is resolved to the module it names; a reference from module a::x::.. to a::y::..
is an edge x -> y between the siblings under their deepest common parent. A cycle among siblings
is a module circle. Test modules (`tests.rs`, `tests/`) are skipped: a test may reach anywhere.

Usage: tools/module_cycles.py [ROOT]; exits 1 and lists the circles if there are any.
"""
import re
import sys
from pathlib import Path

ROOT = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def strip(text):
    """Source without comments, string literals or `#[cfg(test)] mod` bodies."""
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\])*"', '""', text)
    # an inline test module: drop from its `#[cfg(test)]` to the end of the file, the usual place
    m = re.search(r"#\[cfg\(test\)\]\s*mod\s+\w+\s*\{", text)
    return text[: m.start()] if m else text


def parse_tree(text, i):
    """Parses a use tree at text[i:], returns (list of paths, end index)."""
    while i < len(text) and text[i].isspace():
        i += 1
    if i < len(text) and text[i] == "{":
        paths, i = [], i + 1
        while True:
            while i < len(text) and text[i] in " \t\n\r,":
                i += 1
            if i >= len(text) or text[i] == "}":
                return paths, i + 1
            sub, i = parse_tree(text, i)
            paths.extend(sub)
    m = IDENT.match(text, i)
    if not m:
        return [[]], i
    name, i = m.group(0), m.end()
    if text.startswith("::", i):
        sub, i = parse_tree(text, i + 2)
        return [[name] + s for s in sub], i
    return [[name]], i


def module_of(src, path):
    rel = path.relative_to(src).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return parts


def crate_cycles(src):
    files = [p for p in src.rglob("*.rs") if "tests" not in p.relative_to(src).with_suffix("").parts]
    modules = {tuple(module_of(src, p)) for p in files}
    edges = {}
    for p in files:
        here = module_of(src, p)
        text = strip(p.read_text())
        for m in re.finditer(r"\b(crate|super|self)::", text):
            base = {"crate": [], "super": here[:-1], "self": here}[m.group(1)]
            rest = text[m.end():]
            # chained `super::super::`
            while rest.startswith("super::"):
                base, rest = base[:-1], rest[len("super::"):]
            for tail in parse_tree(rest, 0)[0]:
                target = base + tail
                while target and tuple(target) not in modules:
                    target = target[:-1]
                k = 0
                while k < min(len(here), len(target)) and here[k] == target[k]:
                    k += 1
                if k < len(here) and k < len(target):
                    edges.setdefault(tuple(here[:k]), set()).add((here[k], target[k]))
    circles = []
    for parent, pairs in edges.items():
        graph = {}
        for a, b in pairs:
            graph.setdefault(a, set()).add(b)
        for cycle in find_cycles(graph):
            circles.append("::".join(list(parent) + ["{" + " -> ".join(cycle) + "}"]))
    return circles


def find_cycles(graph):
    """One cycle per strongly connected component with more than one node (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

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

    for v in list(graph):
        if v not in index:
            visit(v)
    return out


def main():
    srcs = [ROOT / "src"] + sorted((ROOT / "crates").glob("*/src"))
    found = []
    for src in srcs:
        for c in crate_cycles(src):
            found.append(f"{src.parent.name if src.parent != ROOT else 'srocket'}: {c}")
    for f in found:
        print("module circle:", f)
    if found:
        sys.exit(1)
    print(f"no module circles in {len(srcs)} crates")


if __name__ == "__main__":
    main()
