#!/usr/bin/env bash
# Redraws the figures of the user manual with the package's own program, from CGAL's CC0 meshes
# (Debian's libcgal-demo data). Usage, from the repository root:
#   bash doc/Symmetry_axis_correspondence/fig/make_figures.sh [path/to/symaxis]
# Default program: build/examples/Symmetry_axis_correspondence/symaxis (target `symaxis`).
set -euo pipefail
cd "$(dirname "$0")/../../.."
symaxis=${1:-build/examples/Symmetry_axis_correspondence/symaxis}
fig=doc/Symmetry_axis_correspondence/fig
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$work" \
    data/meshes/camel.off data/meshes/cow.off data/meshes/elephant.off
m="$work/data/meshes"
size=640x400
"$symaxis" axes "$m/camel.off" --out "$work/camel" >/dev/null
"$symaxis" render "$work/camel/camel.symmetry.ply" "$fig/sac_camel_symmetry.png" --size $size --view +Y
"$symaxis" axes "$m/elephant.off" --out "$work/elephant" --png --size $size >/dev/null
cp "$work/elephant/elephant.symmetry.png" "$fig/sac_elephant_intrinsic_axis.png"
"$symaxis" map "$m/camel.off" "$m/cow.off" --out "$work/nf" --no-fallback --png --size $size --quiet >/dev/null
cp "$work/nf/map.png" "$fig/sac_camel_cow_map.png"
"$symaxis" render "$work/nf/axes.ply" "$fig/sac_camel_cow_axes.png" --size $size --view +Y
"$symaxis" map "$m/camel.off" "$m/cow.off" --out "$work/bim" --method bim --png --size $size --quiet >/dev/null
cp "$work/bim/map.png" "$fig/sac_camel_cow_map_bim.png"
ls -l "$fig"/*.png
