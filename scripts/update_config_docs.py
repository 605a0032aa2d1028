#!/usr/bin/env python3
"""Regenerate the key tables of docs/configs.md from the field tables: every block between
`<!-- sinav config keys SECTION -->` and `<!-- end of generated table -->` is replaced by the
output of `SINAV config keys SECTION`.  Usage: scripts/update_config_docs.py [path/to/sinav]"""
import re
import subprocess
import sys
from pathlib import Path

DOC = Path(__file__).resolve().parent.parent / "docs" / "configs.md"
BLOCK = re.compile(r"(<!-- sinav config keys (\S+) -->\n)(.*?)(<!-- end of generated table -->)", re.S)


def main():
    sinav = sys.argv[1] if len(sys.argv) > 1 else "build/sinav"
    text = DOC.read_text()

    def table(m):
        out = subprocess.run([sinav, "config", "keys", m.group(2)], check=True,
                             capture_output=True, text=True).stdout
        return m.group(1) + out + m.group(4)

    new, n = BLOCK.subn(table, text)
    DOC.write_text(new)
    print(f"{DOC}: {n} tables regenerated")


if __name__ == "__main__":
    main()
