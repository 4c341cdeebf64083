#!/usr/bin/env python3
"""The runtime wall (docs/architecture.md): the compiler may use the runtime,
never the reverse.

- nothing under runtime/ includes a compiler (or tools/tests) header;
- runtime/include (what generated kernels and embedding apps include)
  includes only the standard library, intrinsics and itself ("csg/...");
- runtime/render and runtime/image include only runtime/ headers, system
  libraries and the headers csg_embed_files generates from their own files.
Usage: check_wall.py SOURCE_DIR. Prints every violation, exits 1 if any.
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCES = {".hpp", ".h", ".cpp", ".cc", ".c", ".inl"}
# Headers generated into the build tree by csg_embed_files(... STANDALONE)
# from the including folder's own files (runtime/render/gl/glsl/*.glsl).
GENERATED = re.compile(r"^csg_[a-z0-9_]+_files_embedded\.hpp$")


def violations(root: pathlib.Path):
    runtime = root / "runtime"
    for path in sorted(runtime.rglob("*")):
        if path.suffix not in SOURCES or not path.is_file():
            continue
        rel = path.relative_to(root).as_posix()
        in_headers = rel.startswith("runtime/include/")
        for no, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            quote, name = m.groups()
            close = ">" if quote == "<" else '"'
            where = f"{rel}:{no}: #include {quote}{name}{close}"
            if name.startswith(("compiler/", "tools/", "tests/", "stdlib/", "examples/")):
                yield f"{where}: runtime/ must not depend on the compiler (or tools, tests)"
            elif in_headers and quote == '"' and not name.startswith("csg/"):
                yield f"{where}: runtime/include depends on nothing but the standard library"
            elif not in_headers and quote == '"' and not name.startswith(("runtime/", "csg/")) \
                    and not GENERATED.match(name):
                yield f"{where}: runtime/render and runtime/image use only runtime/ headers"


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    root = pathlib.Path(sys.argv[1])
    if not (root / "runtime" / "include" / "csg").is_dir():
        print(f"check_wall: {root} has no runtime/include/csg")
        return 2
    found = list(violations(root))
    for v in found:
        print(v)
    print(f"check_wall: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
