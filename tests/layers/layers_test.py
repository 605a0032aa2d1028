#!/usr/bin/env python3
"""The layers point one way (docs/design.md): every #include of a sinav header in a layer's
sources (src/LAYER/ and include/sinav/LAYER/) names a header of that layer or of one it builds
on. Reads the includes; fails listing every include that runs from a lower layer to a higher one
or to a sibling it does not use. Usage: layers_test.py SOURCE_DIR"""
import re
import sys
from pathlib import Path

# Each layer and the layers below it that it may include (base is below everything).
BELOW = {
    "base": set(),
    "sim": {"base"},
    "env": {"base", "sim"},
    "config": {"base", "sim", "env"},
    "io": {"base", "sim", "env", "config"},
    "nn": {"base", "sim", "env", "config"},
    "eval": {"base", "sim", "env", "config", "io"},
    "rl": {"base", "sim", "env", "config", "io", "nn"},
    "viz": {"base", "sim", "env", "config", "io", "eval"},
    "report": {"base", "sim", "env", "config", "io", "eval", "viz"},
    "reproduce": {"base", "sim", "env", "config", "io", "eval", "rl", "viz", "report"},
}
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


def main(src: Path) -> int:
    bad = []
    checked = 0
    for layer, allowed in BELOW.items():
        for root in (src / "src" / layer, src / "include" / "sinav" / layer):
            for f in sorted(root.glob("*.[ch]*")):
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
    # The apps use the public headers only (include/sinav/...), never a private src/ one.
    for f in sorted((src / "apps").glob("*.[ch]*")):
        for inc in INCLUDE.findall(f.read_text()):
            checked += 1
            if layer_of_include(inc) is not None and not inc.startswith("sinav/"):
                bad.append(f"{f.relative_to(src)}: includes the private header {inc}")
    for line in bad:
        print(line)
    print(f"{checked} includes read, {len(bad)} against the layers")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else ".")))
