#!/usr/bin/python3
"""Checks that the project's layers only point down (docs: README "Layout").

Layers, lowest first: optim (no OMPL, no FCL) <- planners (OMPL) <- worlds <- programs <- the
executables (apps, benchmark, demos, and the Python module in python/). Two facts are checked for
every layer:
  1. includes: a file of layer L includes project headers of layers <= L only, and the optimizer
     core includes neither OMPL nor FCL, the planner layer no FCL;
  2. links: a layer library in src/ links project libraries of lower (or its own) layers only.
Exit code 1 with one line per violation, 0 when the tree is clean.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
ORDER = ["optim", "planners", "worlds", "programs", "executables"]
RANK = {name: i for i, name in enumerate(ORDER)}
# Project library targets by layer (a library not listed here is reported, so the list stays true).
TARGET_LAYER = {
    "ompl_mcoa_optim": "optim",
    "ompl_mcoa_planners": "planners",
    "ompl_mcoa_images": "worlds",
    "ompl_mcoa_uav": "worlds",
    "ompl_mcoa_grid": "worlds",
    "ompl_mcoa_scenarios": "worlds",
    "ompl_mcoa_programs": "programs",
}
FORBIDDEN_SYSTEM = {"optim": ("ompl/", "fcl/", "Eigen/", "boost/"), "planners": ("fcl/",)}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(path: pathlib.Path):
    rel = path.relative_to(ROOT).parts
    if rel[0] in ("apps", "benchmark", "demos", "python"):
        return "executables"
    if rel[0] == "src" and len(rel) > 2:
        return rel[1] if rel[1] in RANK else None
    if rel[:2] == ("include", "ompl_mcoa") and len(rel) > 3:
        return rel[2] if rel[2] in RANK else None
    return None


def check_includes(problems):
    files = [f for top in ("src", "include", "apps", "benchmark", "demos", "python") for f in (ROOT / top).glob("**/*")]
    for path in sorted(files):
        if path.suffix not in (".h", ".hpp", ".cpp", ".cc"):
            continue
        layer = layer_of(path)
        if layer is None:
            continue
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            header = m.group(2)
            where = f"{path.relative_to(ROOT)}:{n}"
            if header.startswith("ompl_mcoa/"):
                target = header.split("/")[1]
                if target not in RANK:
                    problems.append(f"{where}: includes {header}, which is in no layer")
                elif RANK[target] > RANK[layer]:
                    problems.append(f"{where}: layer '{layer}' includes '{header}' of the higher layer '{target}'")
            for prefix in FORBIDDEN_SYSTEM.get(layer, ()):
                if header.startswith(prefix):
                    problems.append(f"{where}: layer '{layer}' must not include {header}")


def check_links(problems):
    call = re.compile(r"target_link_libraries\(\s*(\w+)([^)]*)\)", re.S)
    for cmake in sorted((ROOT / "src").glob("**/CMakeLists.txt")):
        text = cmake.read_text()
        for m in call.finditer(text):
            lib, deps = m.group(1), m.group(2).split()
            if lib not in TARGET_LAYER:
                if lib.startswith("ompl_mcoa_"):
                    problems.append(f"{cmake.relative_to(ROOT)}: library {lib} has no layer in check_layers.py")
                continue
            for dep in deps:
                if dep in TARGET_LAYER and RANK[TARGET_LAYER[dep]] > RANK[TARGET_LAYER[lib]]:
                    problems.append(f"{cmake.relative_to(ROOT)}: {lib} ({TARGET_LAYER[lib]}) links {dep} "
                                    f"of the higher layer {TARGET_LAYER[dep]}")


def main():
    problems = []
    check_includes(problems)
    check_links(problems)
    for p in problems:
        print(p)
    print(f"layering: {len(problems)} violation(s) in {ROOT}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
