#!/usr/bin/env python3
"""Layer check (DESIGN.md, "Layout and layering").

Reads the link graph CMake writes at configure time (BUILD/layer_graph.json, see
cmake/PfslamLayerGraph.cmake) and every quoted #include of the project's sources, and
fails when
  1. a target links a target of a higher layer (LAYERS below), or the links form a cycle;
  2. a file includes a header of a target it does not link (directly, or through the
     PUBLIC links of what it links): an include that goes up a layer or sideways.
Each target puts its whole source tree root on the include path, so the compiler
accepts such an include; this check is what enforces "each target exposes only its own
headers".

Usage: check_layers.py BUILD_DIR [--source ROOT]
  --source ROOT checks the tree under ROOT instead of the configured one (same relative
  layout); the test plants an upward include in a copy this way.
Exit 0 when clean, 1 with one line per violation (file:line: what and why).
"""
import argparse
import json
import os
import re
import sys

# Layer rank per target, from DESIGN.md: app → widgets → sweep → core, and inside core
# slam → observation, mapping, motion, filter, texture, eval, io, sim → data → geometry,
# common. A target may link targets of its own or a lower rank (siblings only when the
# link is declared and acyclic). Targets not named here (tests, benchmarks, fuzzers) sit
# above everything but their includes are still checked against their links.
LAYERS = {
    "pfslam_common": 0, "pfslam_geometry": 0,
    "pfslam_data": 1,
    "pfslam_io": 2, "pfslam_export": 2, "pfslam_sim": 2, "pfslam_motion": 2, "pfslam_mapping": 2,
    "pfslam_observation": 2, "pfslam_filter": 2, "pfslam_texture": 2, "pfslam_eval": 2,
    "pfslam_slam": 3, "pfslam_sim_export": 3, "pfslam_datasets": 3, "pfslam_runs": 3,
    "pfslam_core": 4,
    "pfslam_sweep": 5,
    "pfslam_scene": 6, "pfslam_vtkview": 7, "pfslam_widgets": 8,
    "pfslam_cli_lib": 9, "pfslam": 10, "pfslam-workbench": 10,
}
TOP = 100
# Build settings every target may link (warning flags, compiled-in resources).
BUILD_HELPERS = {"pfslam_warnings", "pfslam_resources"}
# Links the layer order allows but DESIGN.md rules out: io loaders do not depend on the
# simulator or on the writers of engine results.
FORBIDDEN = {("pfslam_io", "pfslam_sim"): "io loaders do not depend on the simulator",
             ("pfslam_io", "pfslam_export"): "io loaders do not depend on result writers",
             ("pfslam_io", "pfslam_slam"): "io loaders do not depend on the engines"}
CHECKED_TREES = ("core", "sweep", "widgets", "app", "tests", "bench", "fuzz")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
LINK_ONLY_RE = re.compile(r"^\$<LINK_ONLY:(.+)>$")


def unwrap(name):
    match = LINK_ONLY_RE.match(name)
    return match.group(1) if match else name


def load_graph(build_dir):
    with open(os.path.join(build_dir, "layer_graph.json"), encoding="utf-8") as f:
        graph = json.load(f)
    targets = graph["targets"]
    for info in targets.values():
        info["links"] = [unwrap(n) for n in info["links"] if unwrap(n) in targets]
        info["interface"] = [unwrap(n) for n in info["interface"] if unwrap(n) in targets]
    return graph["root"], targets


def public_closure(targets, name, seen):
    """Targets whose headers `name` passes on: itself and its INTERFACE links, recursively."""
    if name in seen:
        return
    seen.add(name)
    for dep in targets[name]["interface"]:
        public_closure(targets, dep, seen)


def visible_targets(targets, name):
    """Targets whose headers a file of `name` may include."""
    seen = {name}
    for dep in targets[name]["links"] + targets[name]["interface"]:
        public_closure(targets, dep, seen)
    return seen


def source_files(root, targets):
    """(absolute file → owning target) for every listed source and the headers beside."""
    owner, dir_targets = {}, {}
    for name, info in targets.items():
        for src in info["sources"]:
            path = os.path.normpath(os.path.join(info["dir"], src))
            if path.startswith(root + os.sep) and "_autogen" not in path:
                owner[path] = name
                dir_targets.setdefault(os.path.dirname(path), set()).add(name)
    return owner, dir_targets


def header_owner(path, owner, dir_targets, targets):
    """The target that owns `path`: the one listing it or its .cpp; else the lowest
    library with sources in its folder (a header-only file belongs to the base). None for
    a header-only file beside executables only (a test fixture: part of each test that
    includes it, checked through theirs) and for files outside every target."""
    if path in owner:
        return owner[path]
    stem = os.path.splitext(path)[0]
    for ext in (".cpp", ".cc", ".c"):
        if stem + ext in owner:
            return owner[stem + ext]
    candidates = dir_targets.get(os.path.dirname(path))
    candidates = {t for t in candidates or () if targets[t]["type"] != "EXECUTABLE"}
    if not candidates:
        return None
    return min(candidates, key=lambda t: (LAYERS.get(t, TOP), t))


def include_roots(root):
    return [os.path.join(root, "core"), root, os.path.join(root, "widgets"),
            os.path.join(root, "app")]


def resolve(include, including_file, roots):
    for base in [os.path.dirname(including_file)] + roots:
        path = os.path.normpath(os.path.join(base, include))
        if os.path.isfile(path):
            return path
    return None


def check_links(targets):
    errors = []
    for name, info in sorted(targets.items()):
        rank = LAYERS.get(name, TOP)
        for dep in info["links"] + info["interface"]:
            if dep in BUILD_HELPERS:
                continue
            if (name, dep) in FORBIDDEN:
                errors.append(f"CMake: {name} links {dep}: {FORBIDDEN[(name, dep)]}")
            if LAYERS.get(dep, TOP) > rank:
                errors.append(f"CMake: {name} (layer {rank}) links {dep} "
                              f"(layer {LAYERS.get(dep, TOP)}): links go down the layers")
    state = {}

    def visit(name, stack):
        state[name] = 1
        for dep in targets[name]["links"] + targets[name]["interface"]:
            if state.get(dep) == 1:
                errors.append("CMake: link cycle " + " -> ".join(stack + [name, dep]))
            elif dep not in state:
                visit(dep, stack + [name])
        state[name] = 2

    for name in sorted(targets):
        if name not in state:
            visit(name, [])
    return sorted(set(errors))


def files_under(root):
    for tree in CHECKED_TREES:
        for dirpath, _, names in os.walk(os.path.join(root, tree)):
            for n in sorted(names):
                if n.endswith((".h", ".hpp", ".cpp", ".cc")):
                    yield os.path.join(dirpath, n)


def check_includes(root, configured_root, targets):
    owner, dir_targets = source_files(configured_root, targets)
    roots = include_roots(root)
    visible = {name: visible_targets(targets, name) for name in targets}
    errors = []
    for path in files_under(root):
        configured_path = os.path.join(configured_root, os.path.relpath(path, root))
        src_target = header_owner(configured_path, owner, dir_targets, targets)
        if src_target is None:
            continue
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                match = INCLUDE_RE.match(line)
                if not match:
                    continue
                included = resolve(match.group(1), path, roots)
                if included is None:
                    continue
                configured_inc = os.path.join(configured_root, os.path.relpath(included, root))
                inc_target = header_owner(configured_inc, owner, dir_targets, targets)
                if inc_target is None or inc_target in visible[src_target]:
                    continue
                rel = os.path.relpath(path, root)
                direction = ("up a layer" if LAYERS.get(inc_target, TOP) >
                             LAYERS.get(src_target, TOP) else "to a target it does not link")
                errors.append(f"{rel}:{number}: #include \"{match.group(1)}\" goes {direction}"
                              f": {src_target} does not link {inc_target}")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_dir")
    parser.add_argument("--source", help="tree to check (default: the configured one)")
    args = parser.parse_args()
    configured_root, targets = load_graph(args.build_dir)
    root = os.path.abspath(args.source or configured_root)
    errors = check_links(targets) + check_includes(root, configured_root, targets)
    for e in errors:
        print(e)
    if errors:
        print(f"check_layers: {len(errors)} violation(s)", file=sys.stderr)
        return 1
    print(f"check_layers: {len(targets)} targets, includes follow the link graph")
    return 0


if __name__ == "__main__":
    sys.exit(main())
