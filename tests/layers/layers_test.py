#!/usr/bin/env python3
"""The layers point one way (docs/design.md): every #include of a sinav header in a layer's
sources (src/LAYER/ and include/sinav/LAYER/, every subfolder) names a header of that layer or of
one it builds on. The programs that use the layers (apps/, python/src/, bench/, fuzz/) include the
public headers only, but for the private headers a benchmark or a fuzz target exists to measure
(listed below). A source file outside every layer's folder is an error too. Reads the includes;
fails listing every include against these rules. Usage: layers_test.py SOURCE_DIR"""
import re
import sys
from pathlib import Path

# Each layer and the layers below it that it may include (base is below everything).
BELOW = {
    "base": set(),
    "sim": {"base"},
    "plan": {"base", "sim"},
    "env": {"base", "sim", "plan"},
    "config": {"base", "sim", "plan", "env"},
    "io": {"base", "sim", "plan", "env", "config"},
    "nn": {"base", "config"},
    "eval": {"base", "sim", "plan", "env", "config", "io"},
    "rl": {"base", "sim", "plan", "env", "config", "io", "nn"},
    "viz": {"base", "sim", "plan", "env", "config", "io", "eval"},
    "report": {"base", "sim", "plan", "env", "config", "io", "eval", "viz"},
    "reproduce": {"base", "sim", "plan", "env", "config", "io", "eval", "rl", "viz", "report"},
}
# The programs over the layers, and the private headers each may include besides the public ones.
PROGRAMS = {
    "apps": set(),
    "python/src": set(),
    "bench": {"nn/actor_critic.h", "nn/inference_weights.h", "nn/ppo_update.h", "nn/kernels.h",
              "nn/gemm.h", "nn/isa.h", "rl/policy.h"},
    "fuzz": {"rl/checkpoint.h"},
}
SOURCE = re.compile(r"\.(cc|h)$")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of_include(path: str):
    """The layer a quoted include names: sinav/LAYER/x.h (public) or LAYER/x.h (a private header
    of src/LAYER); None for a header of the same directory or outside sinav."""
    parts = path.split("/")
    if parts[0] == "sinav" and len(parts) >= 3:
        return parts[1]
    if len(parts) >= 2 and parts[0] in BELOW:
        return parts[0]
    return None


def sources(root: Path):
    return sorted(f for f in root.rglob("*") if f.is_file() and SOURCE.search(f.name))


def check_layers(src: Path, bad: list) -> int:
    checked = 0
    for layer, allowed in BELOW.items():
        for root in (src / "src" / layer, src / "include" / "sinav" / layer):
            for f in sources(root):
                for inc in INCLUDE.findall(f.read_text()):
                    target = layer_of_include(inc)
                    checked += 1
                    if target is None or target == layer:
                        continue
                    if target not in BELOW:
                        bad.append(f"{f.relative_to(src)}: includes {inc} (no layer '{target}')")
                    elif target not in allowed:
                        bad.append(f"{f.relative_to(src)}: includes {inc} ({layer} may not use "
                                   f"{target})")
    # Every source belongs to a layer's folder.
    for root in (src / "src", src / "include" / "sinav"):
        for f in sources(root):
            top = f.relative_to(root).parts[0]
            if top not in BELOW and len(f.relative_to(root).parts) > 1:
                bad.append(f"{f.relative_to(src)}: in no layer's folder ('{top}')")
    return checked


def check_programs(src: Path, bad: list) -> int:
    checked = 0
    for program, private_ok in PROGRAMS.items():
        for f in sources(src / program):
            for inc in INCLUDE.findall(f.read_text()):
                checked += 1
                target = layer_of_include(inc)
                if target is None or inc.startswith("sinav/"):
                    if inc.startswith("sinav/") and target not in BELOW:
                        bad.append(f"{f.relative_to(src)}: includes {inc} (no layer '{target}')")
                    continue
                if inc not in private_ok:
                    bad.append(f"{f.relative_to(src)}: includes the private header {inc}")
    return checked


def main(src: Path) -> int:
    bad = []
    checked = check_layers(src, bad) + check_programs(src, bad)
    for line in bad:
        print(line)
    print(f"{checked} includes read, {len(bad)} against the layers")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else ".")))
