#!/usr/bin/env bash
# Regenerates the pictures of docs/gallery.md: every example undeformed (left) beside relaxed
# (right), `knitc render --compare`, on a region that shows what the example is about.
# pngquant, when installed, makes the files about four times smaller.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --quiet
knitc=target/release/knitc

render() { # NAME REGION WIDTH
  local out="docs/gallery/$1.png"
  "$knitc" render "examples/$1.knit" -o "$out" --compare --region "$2" --size "$3"
  if command -v pngquant >/dev/null 2>&1; then
    pngquant --quality 60-90 --speed 1 --force --output "$out" "$out"
  fi
  echo "$out: $(wc -c < "$out") bytes"
}

render jersey 1-12,1-16 760
render rib1x1 1-12,1-16 760
render interlock 1-12,1-24 760
render tiny_tuck , 600
render tuck_mesh 1-16,5-25 800
render tiny_cable , 600
render birdseye_jacquard 1-16,1-24 900
render cable2x2 1-13,1-24 720
render cable3x3 1-17,1-30 720
render transfer_jacquard 1-17,1-40 820
render half_milano 1-12,1-24 760
render full_cardigan 1-12,1-33 760
render eyelet_lace , 800
render fully_fashioned , 800
render slider_cable , 760
render halfgauge_tube , 760
