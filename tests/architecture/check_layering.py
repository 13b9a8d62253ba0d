#!/usr/bin/env python3
"""The module graph, enforced: every `#include "M/..."` in src/X/ (and in tests/X/, a test of
module X) must name X itself or a module X may depend on. The allowed graph is the block after
the `module-graph` marker in docs/architecture.md, so the documented graph is the tested one.

Usage: check_layering.py REPO_ROOT. Prints each offending include as FILE:LINE and exits 1.
"""
import re
import sys
from pathlib import Path

MARKER = "<!-- module-graph"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')


def read_graph(doc: Path) -> dict[str, set[str]]:
    """Parses `module: dep, dep` lines of the fenced block after the marker."""
    lines = doc.read_text().splitlines()
    start = next((i for i, l in enumerate(lines) if l.strip().startswith(MARKER)), None)
    if start is None:
        sys.exit(f"{doc}: no '{MARKER}' marker before the module graph")
    graph: dict[str, set[str]] = {}
    fence = 0
    for line in lines[start + 1:]:
        if line.strip().startswith("```"):
            fence += 1
            if fence == 2:
                break
            continue
        if fence != 1 or not line.strip():
            continue
        name, _, deps = line.partition(":")
        deps = deps.split("#")[0].strip()
        graph[name.strip()] = set() if deps in ("", "-") else {d.strip() for d in deps.split(",")}
    if not graph:
        sys.exit(f"{doc}: the module graph after '{MARKER}' is empty")
    return graph


def cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """A dependency cycle of the graph, or None."""
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> list[str] | None:
        if state.get(m) == 1:
            return path[path.index(m):] + [m]
        if state.get(m) == 2:
            return None
        state[m] = 1
        for d in sorted(graph.get(m, ())):
            found = visit(d, path + [m])
            if found:
                return found
        state[m] = 2
        return None

    for m in sorted(graph):
        found = visit(m, [])
        if found:
            return found
    return None


def main() -> int:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[2])
    graph = read_graph(root / "docs" / "architecture.md")
    problems: list[str] = []
    loop = cycle(graph)
    if loop:
        problems.append("docs/architecture.md: the module graph has a cycle: " + " -> ".join(loop))
    for m, deps in sorted(graph.items()):
        for d in sorted(deps - graph.keys()):
            problems.append(f"docs/architecture.md: {m} depends on unknown module '{d}'")
    modules = sorted(p.name for p in (root / "src").iterdir() if p.is_dir())
    for m in modules:
        if m not in graph:
            problems.append(f"src/{m}/: module not in docs/architecture.md's module graph")
    checked = 0
    for top in ("src", "tests"):
        for m in modules:
            folder = root / top / m
            if not folder.is_dir():
                continue
            allowed = graph.get(m, set()) | {m}
            for f in sorted(folder.rglob("*")):
                if f.suffix not in (".h", ".cpp"):
                    continue
                checked += 1
                for n, line in enumerate(f.read_text().splitlines(), 1):
                    match = INCLUDE.match(line)
                    if match and match.group(1) in modules and match.group(1) not in allowed:
                        problems.append(f"{f.relative_to(root)}:{n}: {m} may not include "
                                        f"{match.group(1)}/ ({line.strip()})")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"layering: {checked} files of {len(modules)} modules follow the module graph")
    return 0


if __name__ == "__main__":
    sys.exit(main())
