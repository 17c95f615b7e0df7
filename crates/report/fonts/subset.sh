#!/usr/bin/env bash
# Regenerates the font subsets the figures' PNGs are rendered with, from Debian's
# fonts-dejavu-core (DejaVu Sans 2.37) with fontTools' pyftsubset (`pip install fonttools`):
# Basic Latin, Latin-1, Greek, general punctuation, super- and subscripts, arrows and the
# mathematical operators, without hinting (the PNGs are rendered at twice the SVG's size).
set -euo pipefail
cd "$(dirname "$0")"
src=${DEJAVU_DIR:-/usr/share/fonts/truetype/dejavu}
for f in DejaVuSans DejaVuSans-Bold; do
  pyftsubset "$src/$f.ttf" \
    --unicodes="U+0020-007E,U+00A0-00FF,U+0391-03C9,U+2010-2027,U+2030-203A,U+2070-209F,U+2190-2193,U+2200-22FF" \
    --layout-features='kern,liga' --no-hinting --desubroutinize \
    --output-file="$f-subset.ttf"
done
