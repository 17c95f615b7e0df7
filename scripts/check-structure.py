#!/usr/bin/env python3
"""Structure rules of the crates' sources, checked (issue 11).

    python3 scripts/check-structure.py            # exit 1 on a violation or a stale allowance
    python3 scripts/check-structure.py --list     # print today's offenders in allow-list form

1. No `.rs` file under `crates/*/src` has more than 650 lines before its `#[cfg(test)]`
   module (the whole file when it has none).
2. No cycle of imports between the source files of one crate. The graph has one node per file
   and an edge from a file to every file whose items it names: `use crate::…`, `use super::…`,
   `use self::…`, `use child::…` and the same paths written inline in the code. A path through
   a re-export (`pub use x::Item` in `lib.rs` or a `mod.rs`) leads to the file that defines
   the item, so importing from the crate root is no edge to `lib.rs`; the `mod` declarations
   and `pub use` lines themselves are not edges. Test modules are left out.

`scripts/structure-allow.txt` lists the offenders accepted for now, one a line:
`lines FILE` or `cycle FILE FILE…` (the files of one cycle, sorted). An offender that is not
listed fails the check, and so does a listed one that is no longer an offender: the list can
only shrink.
"""

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ALLOW = ROOT / "scripts" / "structure-allow.txt"
MAX_LINES = 650
TEST_MODULE = re.compile(r"^#\[cfg\(test\)\]\s*$")


def code_lines(text):
    """The file's lines before its test module: a top-level `#[cfg(test)]` followed by `mod`."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if TEST_MODULE.match(line):
            rest = [l for l in lines[i + 1 : i + 4] if l.strip() and not l.lstrip().startswith("#[")]
            if rest and re.match(r"\s*(pub(\([^)]*\))?\s+)?mod\s", rest[0]):
                return lines[:i]
    return lines


def strip_comments_and_strings(text):
    """Blank out comments, string and char literals so their words are not read as paths."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            depth, i = 1, i + 2
            while i < n and depth:
                if text.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                elif text.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                else:
                    out.append("\n" if text[i] == "\n" else "")
                    i += 1
        elif c == "r" and re.match(r'r(#*)"', text[i:]) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            hashes = re.match(r'r(#*)"', text[i:]).group(1)
            end = text.find('"' + hashes, i + 2 + len(hashes))
            i = n if end < 0 else end + 1 + len(hashes)
            out.append('""')
        elif c == '"':
            i += 1
            while i < n and text[i] != '"':
                i += 2 if text[i] == "\\" else 1
            i += 1
            out.append('""')
        elif c == "'" and re.match(r"'(\\.[^']*|[^\\'])'", text[i:]):
            i += len(re.match(r"'(\\.[^']*|[^\\'])'", text[i:]).group(0))
            out.append("' '")
        else:
            out.append(c)
            i += 1
    return "".join(out)


def expand_use_tree(tree):
    """`a::{b, c::{d as e}}` -> [(["a", "b"], "b"), (["a", "c", "d"], "e")]."""
    tree = re.sub(r"\s+", "", tree)
    results = []

    def split_top(s):
        parts, depth, cur = [], 0, ""
        for ch in s:
            if ch == "{":
                depth += 1
            elif ch == "}":
                depth -= 1
            if ch == "," and depth == 0:
                parts.append(cur)
                cur = ""
            else:
                cur += ch
        if cur:
            parts.append(cur)
        return parts

    def walk(prefix, s):
        brace = s.find("{")
        if brace >= 0 and s.endswith("}"):
            head = [p for p in s[:brace].split("::") if p]
            for part in split_top(s[brace + 1 : -1]):
                walk(prefix + head, part)
            return
        alias = None
        if "as" in s and re.search(r"[A-Za-z0-9_]as[A-Za-z_]", s):
            m = re.match(r"(.*?)as([A-Za-z_]\w*)$", s)
            # `x as y` lost its spaces above; split on the last `as` that follows a segment.
            if m and not s.endswith("::as"):
                s, alias = m.group(1), m.group(2)
        segs = prefix + [p for p in s.split("::") if p]
        if segs and segs[-1] == "self":
            segs = segs[:-1]
        if segs:
            results.append((segs, alias or segs[-1]))

    walk([], tree)
    return results


USE = re.compile(r"(?:^|[;}\s])(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);", re.S)
MOD = re.compile(r"(?:^|[;}\s])(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;")
INLINE_PATH = re.compile(r"(?<![\w:])((?:crate|super|self|[a-z_][a-z0-9_]*)(?:::[A-Za-z_]\w*)+)")


class Module:
    def __init__(self, path, file, is_dir_owner):
        self.path = path  # ["study", "plan"]
        self.file = file
        self.children = {}
        self.reexports = {}  # name -> absolute segments
        self.globs = []  # absolute module segments re-exported with *
        self.dir = file.parent if is_dir_owner else file.parent / file.stem
        self.code = strip_comments_and_strings("\n".join(code_lines(file.read_text())))


def load_crate(root_file):
    """The module tree of one crate, from its root file along `mod x;` declarations."""
    modules = {}

    def load(path, file, owner):
        m = Module(path, file, owner)
        modules[tuple(path)] = m
        for name in MOD.findall(m.code):
            for cand, own in ((m.dir / f"{name}.rs", False), (m.dir / name / "mod.rs", True)):
                if cand.exists():
                    m.children[name] = load(path + [name], cand, own)
                    break
        return m

    load([], root_file, True)
    return modules


def absolute(mod, segs, modules):
    """Resolve the leading `crate`/`super`/`self`/child segment to an absolute path, or None."""
    head = segs[0]
    if head == "crate":
        return segs[1:]
    if head in ("self", "super"):
        base = list(mod.path)
        while segs and segs[0] in ("self", "super"):
            if segs[0] == "super":
                if not base:
                    return None
                base.pop()
            segs = segs[1:]
        return base + segs
    if head in mod.children:
        return list(mod.path) + segs
    return None  # an external crate, a type's associated item, a local variable…


def collect_reexports(modules):
    for m in modules.values():
        for vis, tree in USE.findall(m.code):
            if not vis:
                continue
            for segs, name in expand_use_tree(tree):
                target = absolute(m, segs, modules)
                if target is None:
                    continue
                if name == "*":
                    m.globs.append(target[:-1])
                else:
                    m.reexports[name] = target


def defining_file(segs, modules, seen=None):
    """The file that defines the item (or module) at absolute path `segs`."""
    seen = seen or set()
    mod = modules[()]
    i = 0
    while i < len(segs) and segs[i] in mod.children:
        mod = mod.children[segs[i]]
        i += 1
    if i == len(segs):
        return mod.file
    name = segs[i]
    key = (tuple(mod.path), name)
    if key in seen:
        return mod.file
    seen.add(key)
    if name in mod.reexports:
        return defining_file(mod.reexports[name] + segs[i + 1 :], modules, seen)
    for glob in mod.globs:
        g = modules.get(tuple(glob))
        if g is not None and (defines(g, name) or name in g.reexports or name in g.children):
            return defining_file(glob + [name] + segs[i + 1 :], modules, seen)
    return mod.file


def defines(mod, name):
    """Whether the module's own code declares an item called `name`."""
    kinds = r"(?:fn|struct|enum|trait|type|const|static|union|macro_rules!)"
    return re.search(rf"\b{kinds}\s+{re.escape(name)}\b", mod.code) is not None


def import_graph(modules):
    collect_reexports(modules)
    edges = {m.file: set() for m in modules.values()}
    for m in modules.values():
        paths = []
        for vis, tree in USE.findall(m.code):
            if not vis:
                paths += [segs for segs, name in expand_use_tree(tree) if name != "*"]
                paths += [segs[:-1] for segs, name in expand_use_tree(tree) if name == "*"]
        no_use = USE.sub(";", m.code)
        paths += [p.split("::") for p in INLINE_PATH.findall(no_use)]
        for segs in paths:
            if not segs:
                continue
            target = absolute(m, segs, modules)
            if target is None:
                continue
            f = defining_file(target, modules)
            if f != m.file:
                edges[m.file].add(f)
    return edges


def cycles(edges):
    """Strongly connected components of more than one file (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges[v]):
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

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def rel(p):
    return p.relative_to(ROOT).as_posix()


def offenders():
    found = {}
    for cargo in sorted(ROOT.glob("crates/*/Cargo.toml")):
        src = cargo.parent / "src"
        for f in sorted(src.rglob("*.rs")):
            n = len(code_lines(f.read_text()))
            if n > MAX_LINES:
                found[f"lines {rel(f)}"] = f"{rel(f)}: {n} lines before its test module (at most {MAX_LINES})"
        for root in (src / "lib.rs", src / "main.rs"):
            if not root.exists():
                continue
            edges = import_graph(load_crate(root))
            for comp in cycles(edges):
                names = sorted(rel(f) for f in comp)
                detail = "; ".join(
                    f"{rel(a)} -> " + ", ".join(rel(b) for b in sorted(edges[a]) if b in comp) for a in comp
                )
                found["cycle " + " ".join(names)] = f"import cycle between {', '.join(names)} ({detail})"
    return found


def read_allow():
    if not ALLOW.exists():
        return []
    entries = []
    for line in ALLOW.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            kind, *files = line.split()
            entries.append(f"{kind} {' '.join(sorted(files) if kind == 'cycle' else files)}")
    return entries


def self_test():
    """The rules on a made-up workspace: each violation found, each non-violation not."""
    import tempfile

    global ROOT, ALLOW
    saved = ROOT, ALLOW
    with tempfile.TemporaryDirectory() as tmp:
        ROOT = Path(tmp)
        ALLOW = ROOT / "allow.txt"
        files = {
            # lib.rs re-exports and has code that calls a child: no edge back from the children
            # that import through it, so no cycle.
            "crates/a/src/lib.rs": "mod long;\nmod ok;\nmod x;\nmod y;\nmod study;\npub use ok::Thing;\n"
            "pub fn f() -> ok::Thing { ok::make() }\n",
            "crates/a/src/ok.rs": "pub struct Thing;\npub fn make() -> Thing { Thing }\n"
            + "// filler\n" * 640
            + "#[cfg(test)]\nmod tests {\n"
            + "    // test lines do not count\n" * 100
            + "}\n",
            "crates/a/src/long.rs": "use crate::Thing; // through lib.rs to ok.rs\n" + "// filler\n" * 650,
            # x -> y (inline path) and y -> x (use with braces): a cycle.
            "crates/a/src/x.rs": "pub fn gx() { crate::y::gy() }\n",
            "crates/a/src/y.rs": "use crate::{x::{gx}};\npub fn gy() { let _ = \"crate::ok::make\"; }\n",
            # a directory module: study/mod.rs declares plan; plan uses super: mod.rs <-> plan only
            # if mod.rs uses plan's items in code, which it does not here.
            "crates/a/src/study/mod.rs": "mod plan;\npub use plan::Plan;\n",
            "crates/a/src/study/plan.rs": "use super::super::ok::Thing;\npub struct Plan(Thing);\n",
        }
        for rel_path, text in files.items():
            path = ROOT / rel_path
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
        (ROOT / "crates/a/Cargo.toml").write_text("[package]\n")
        found = offenders()
        want = {"lines crates/a/src/long.rs", "cycle crates/a/src/x.rs crates/a/src/y.rs"}
        assert set(found) == want, f"self-test: found {sorted(found)}, want {sorted(want)}"
        ALLOW.write_text("lines crates/a/src/long.rs\ncycle crates/a/src/y.rs crates/a/src/x.rs\n")
        assert sorted(read_allow()) == sorted(want)
        ALLOW.write_text("lines crates/a/src/long.rs\ncycle crates/a/src/x.rs crates/a/src/y.rs\nlines crates/a/src/ok.rs\n")
        stale = [k for k in read_allow() if k not in found]
        assert stale == ["lines crates/a/src/ok.rs"], stale
    ROOT, ALLOW = saved
    print("structure self-test: 651 lines and a two-file cycle found; test modules, re-exports "
          "and strings ignored; a stale allowance detected")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--list", action="store_true", help="print the offenders as allow-list lines")
    ap.add_argument("--self-test", action="store_true", help="check the rules on a made-up workspace first")
    args = ap.parse_args()
    if args.self_test:
        self_test()
    found = offenders()
    if args.list:
        for key in sorted(found):
            print(key)
        return 0
    allowed = read_allow()
    errors = [f"error: {msg}" for key, msg in sorted(found.items()) if key not in allowed]
    errors += [
        f"error: {rel(ALLOW)} allows `{key}`, which is no longer an offender: remove the line"
        for key in allowed
        if key not in found
    ]
    for e in errors:
        print(e, file=sys.stderr)
    kept = [k for k in allowed if k in found]
    print(
        f"structure: {len(found)} offender(s), {len(kept)} allowed for now in {rel(ALLOW)}, "
        f"{len(errors)} error(s)"
    )
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
