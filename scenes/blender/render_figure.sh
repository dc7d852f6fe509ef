#!/usr/bin/env bash
# Renders scenes/blender/metaballs.py through the zeroset engine in headless Blender and writes
# docs/blender/passes.png: Combined | Depth (0..20, near is light) | Normal (Blender axes, 0.5 + n/2).
# Usage, from the repository root after a build: bash scenes/blender/render_figure.sh
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scripts/addons"
unzip -q build/zeroset_blender.zip -d "$work/scripts/addons"
blender -b --factory-startup --python scenes/blender/metaballs.py -- "$work/metaballs.blend" >/dev/null
PATH="$PWD/build:$PATH" BLENDER_USER_SCRIPTS="$work/scripts" blender -b "$work/metaballs.blend" \
    --addons zeroset_blender -E ZEROSET -o "$work/mb_####" -F OPEN_EXR_MULTILAYER -f 1 >/dev/null
exr="$work/mb_0001.exr"
oiiotool "$exr" --ch ViewLayer.Combined.R,ViewLayer.Combined.G,ViewLayer.Combined.B \
    --colorconvert linear sRGB --resize 320x200 -o "$work/c.png"
oiiotool "$exr" --ch ViewLayer.Depth.Z --clamp:min=0:max=20 --divc 20 --mulc -1 --addc 1 \
    --ch 0,0,0 --resize 320x200 -o "$work/z.png"
oiiotool "$exr" --ch ViewLayer.Normal.X,ViewLayer.Normal.Y,ViewLayer.Normal.Z --addc 1 --mulc 0.5 \
    --resize 320x200 -o "$work/n.png"
mkdir -p docs/blender
oiiotool "$work/c.png" "$work/z.png" "$work/n.png" --mosaic 3x1 -d uint8 -o docs/blender/passes.png
echo "wrote docs/blender/passes.png"
