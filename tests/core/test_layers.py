#!/usr/bin/env python3
"""test_layers: the layer check (scripts/check_layers.py) passes on the tree as built,
and fails, naming file, line and the missing link, on a planted upward include, a
planted sideways include, and a planted forbidden link (io → sim).
Usage: test_layers.py BUILD_DIR SOURCE_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

build_dir, source_dir = sys.argv[1], sys.argv[2]
script = os.path.join(source_dir, "scripts", "check_layers.py")
failures = []


def check(args):
    run = subprocess.run([sys.executable, script] + args, capture_output=True, text=True)
    return run.returncode, run.stdout + run.stderr


def expect(name, condition, output):
    if not condition:
        failures.append(f"{name}:\n{output}")


def planted_copy(tmp, relpath, include):
    """A copy of the source trees with `#include "<include>"` appended to relpath;
    returns the line number of the planted include."""
    root = os.path.join(tmp, "src")
    for tree in ("core", "sweep", "widgets", "app", "tests", "bench", "fuzz"):
        shutil.copytree(os.path.join(source_dir, tree), os.path.join(root, tree),
                        ignore=shutil.ignore_patterns("*.png", "*.npz", "*.gz", "*.mat"))
    target = os.path.join(root, relpath)
    with open(target, encoding="utf-8") as f:
        lines = f.read().splitlines()
    lines.append(f'#include "{include}"')
    with open(target, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return root, len(lines)


code, out = check([build_dir])
expect("the built tree passes", code == 0 and "includes follow the link graph" in out, out)

def expect_planted(name, relpath, include, message):
    """A copy with `include` planted in relpath must fail with relpath:LINE: message."""
    with tempfile.TemporaryDirectory() as tmp:
        root, line = planted_copy(tmp, relpath, include)
        code, out = check([build_dir, "--source", root])
        want = f'{relpath}:{line}: #include "{include}" goes {message}'
        expect(name, code == 1 and want in out, out)


expect_planted("a planted upward include fails", "core/geometry/pose2.h", "slam/snapshot.h",
               "up a layer: pfslam_geometry does not link pfslam_slam")
expect_planted("a planted sideways include fails", "core/mapping/occupancy_grid.cpp",
               "texture/texture_grid.h",
               "to a target it does not link: pfslam_mapping does not link pfslam_texture")

def expect_planted_link(name, source, target, message):
    """The link graph with source → target added must fail with `message`."""
    with open(os.path.join(build_dir, "layer_graph.json"), encoding="utf-8") as f:
        graph = json.load(f)
    graph["targets"][source]["links"].append(target)
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "layer_graph.json"), "w", encoding="utf-8") as f:
            json.dump(graph, f)
        code, out = check([tmp])
    expect(name, code == 1 and message in out, out)


expect_planted_link("a planted io → sim link fails", "pfslam_io", "pfslam_sim",
                    "CMake: pfslam_io links pfslam_sim: io loaders do not depend on the simulator")
expect_planted_link("a planted upward link fails", "pfslam_geometry", "pfslam_slam",
                    "CMake: pfslam_geometry (layer 0) links pfslam_slam (layer 3)")

for f in failures:
    print("FAIL", f)
print(f"test_layers: {5 - len(failures)} of 5 checks passed")
sys.exit(1 if failures else 0)
