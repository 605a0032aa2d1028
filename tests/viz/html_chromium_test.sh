#!/usr/bin/env bash
# The HTML replay page in headless Chromium: the page is written by a real simulated episode
# (sinav_eval_tests --gtest_filter=ReplayHtml.WritesSelfContainedPage), loaded with "#selftest"
# so its script steps every frame and writes #selftest-result into the DOM, then screenshotted;
# the screenshot must decode and not be blank.
# Usage: html_chromium_test.sh SINAV_EVAL_TESTS_BINARY
set -euo pipefail
tests_bin=${1:?usage: html_chromium_test.sh SINAV_EVAL_TESTS_BINARY}
chromium_bin=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium_bin" ]; then
  echo "FAIL: chromium not installed (scripts/install-deps.sh installs Debian's chromium)" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
page="$work/replay.html"
SINAV_REPLAY_HTML_OUT="$page" "$tests_bin" --gtest_filter=ReplayHtml.WritesSelfContainedPage \
  >"$work/gtest.log" 2>&1 || { cat "$work/gtest.log" >&2; echo "FAIL: writing the page" >&2; exit 1; }
[ -s "$page" ] || { echo "FAIL: no page written" >&2; exit 1; }

chrome() {
  timeout 90 "$chromium_bin" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-dev-shm-usage --user-data-dir="$work/profile-$1" "${@:2}" 2>>"$work/chromium.log"
}

# 1. The DOM after the page's self-test: every frame stepped, the canvas drawn.
chrome dom --virtual-time-budget=5000 --dump-dom "file://$page#selftest" >"$work/dom.html" || true
if ! grep -q 'id="selftest-result" data-ok="1"' "$work/dom.html"; then
  echo "FAIL: self-test marker missing or not ok" >&2
  grep -o '<div id="selftest-result"[^<]*' "$work/dom.html" >&2 || true
  tail -20 "$work/chromium.log" >&2
  exit 1
fi
grep -o 'selftest frames=[0-9]* drawn=[0-9]* ok=[0-9]' "$work/dom.html"

# 2. A screenshot mid-episode that is not blank.
(cd "$work" && chrome shot --virtual-time-budget=5000 --window-size=900,700 \
  --screenshot="$work/shot.png" "file://$page#selftest") || true
[ -s "$work/shot.png" ] || { echo "FAIL: no screenshot" >&2; tail -20 "$work/chromium.log" >&2; exit 1; }
python3 - "$work/shot.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, w = 8, b"", 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
        assert depth == 8 and ctype in (2, 6), f"unexpected PNG format {depth} {ctype}"
        bpp = 3 if ctype == 2 else 4
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
stride = w * bpp
prev = bytearray(stride)
colours, drawn, red = set(), 0, 0
for y in range(h):
    f = raw[y * (stride + 1)]
    line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for x in range(stride):
        a = line[x - bpp] if x >= bpp else 0
        b = prev[x]
        c = prev[x - bpp] if x >= bpp else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    for x in range(0, stride, bpp):
        px = tuple(line[x:x + 3])
        colours.add(px)
        if min(px) < 235: drawn += 1
        if px[0] > 180 and px[1] < 70 and px[2] < 70: red += 1
    prev = line
print(f"screenshot {w}x{h}: {len(colours)} colours, {drawn} drawn pixels, {red} red")
assert w == 900 and h == 700, "unexpected screenshot size"
assert len(colours) > 50, "screenshot is (nearly) uniform"
assert drawn > 20000, "screenshot is (nearly) blank"
assert red > 20, "no violation sparks visible"
PY
echo "PASS"
