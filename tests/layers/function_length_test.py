#!/usr/bin/env python3
"""Functions with one job (docs/design.md): no function in src/ or apps/ is longer than 80 lines,
from the line of its name to its closing brace. Reads the C++ sources with comments and strings
blanked out; a body is a brace block opened after a parameter list (with any qualifiers or
constructor initialisers) outside another function's body. Fails listing every longer one.
Usage: function_length_test.py SOURCE_DIR"""
import re
import sys
from pathlib import Path

MAX_LINES = 80
TOKENS = re.compile(r'//[^\n]*|/\*.*?\*/|R"(?P<d>[^(]*)\(.*?\)(?P=d)"|"(?:\\.|[^"\\\n])*"|'
                    r"'(?:\\.|[^'\\\n])*'", re.S)
# What stands before a function body's brace: `) const override {`, `) noexcept {`, `) -> T {`,
# or a constructor's initialisers `) : a_(x), b_{y} {`.
BODY = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s*&]+)?$"
                  r"|\)\s*:\s*[\w:]+\s*[({].*[)}]\s*$", re.S)
NAME = re.compile(r"([~\w:]+)\s*\([^()]*(\([^()]*\)[^()]*)*\)[^()]*$", re.S)


def blank(match):
    return re.sub(r"[^\n]", " ", match.group(0))


def long_functions(text):
    """(name, first line, lines) of every function body longer than MAX_LINES."""
    code = TOKENS.sub(blank, text)
    out, stack, last = [], [], 0  # stack: (is a function body, line of its name, name)
    for m in re.finditer(r"[{};]", code):
        ch, pos = m.group(0), m.start()
        if ch == ";":
            last = pos + 1
            continue
        if ch == "{":
            head = code[last:pos]
            in_function = any(f for f, _, _ in stack)
            is_body = not in_function and BODY.search(head.strip()) is not None
            name_line, name = 0, ""
            if is_body:
                n = NAME.search(head)
                start = last + (n.start(1) if n else len(head) - len(head.lstrip()))
                name_line = code.count("\n", 0, start) + 1
                name = n.group(1) if n else "?"
            stack.append((is_body, name_line, name))
        else:
            if not stack:
                continue
            is_body, name_line, name = stack.pop()
            if is_body:
                lines = code.count("\n", 0, pos) + 1 - name_line + 1
                if lines > MAX_LINES:
                    out.append((name, name_line, lines))
        last = pos + 1
    return out


def main(src: Path) -> int:
    bad = []
    files = 0
    for root in ("src", "apps"):
        for f in sorted((src / root).rglob("*")):
            if f.suffix not in (".cc", ".h") or not f.is_file():
                continue
            files += 1
            for name, line, lines in long_functions(f.read_text()):
                bad.append(f"{f.relative_to(src)}:{line}: {name} is {lines} lines (at most "
                           f"{MAX_LINES})")
    for b in bad:
        print(b)
    print(f"{files} files read, {len(bad)} functions over {MAX_LINES} lines")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else ".")))
