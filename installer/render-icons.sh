#!/usr/bin/env bash
# Renders resources/icons/isolab.svg to the hicolor PNG sizes that the packages install.
# The PNGs are committed (resources/icons/hicolor/NxN/apps/isolab.png); run this after
# changing the SVG. Needs rsvg-convert (librsvg2-bin).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
svg="$root/resources/icons/isolab.svg"
for s in 16 24 32 48 64 128 256; do
  out="$root/resources/icons/hicolor/${s}x${s}/apps/isolab.png"
  mkdir -p "$(dirname "$out")"
  rsvg-convert --width "$s" --height "$s" --format png "$svg" --output "$out"
  echo "render-icons: $out"
done
