#!/usr/bin/env bash
# Makes the pictures of the manual (doc/figures/*.png): runs the program on
# the shipped meshes and on ../shared/data, writes the mesh coloured by part
# (--ply) and the skeleton (--polylines), and renders both with
# doc/figures/render_ply.cpp.  Deterministic: the same build gives the same
# pictures.  `scripts/render_figures.sh [method...]` (default: all).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${REEB_SKELETON_BUILD_DIR:-$root/build}"
shared="${REEB_SKELETON_SHARED_DIR:-$root/../shared/data}"
figures="$root/doc/figures"
work="$build/figures"
mkdir -p "$work"

[ -x "$build/tools/reeb_skeleton" ] || "$root/scripts/build.sh" reeb_skeleton
program="$build/tools/reeb_skeleton"
renderer="$work/render_ply"
if [ ! -x "$renderer" ] || [ "$root/doc/figures/render_ply.cpp" -nt "$renderer" ]; then
  c++ -O2 -std=c++17 "$root/doc/figures/render_ply.cpp" -lz -o "$renderer"
fi

# figure NAME MESH YAW PITCH PROGRAM-OPTIONS...: doc/figures/NAME.png, with
# the skeleton drawn unless the options are those of --method lai (regions only).
figure() {
  local name="$1" mesh="$2" yaw="$3" pitch="$4"
  shift 4
  if [ ! -f "$mesh" ]; then
    echo "render_figures: $mesh is absent, $name.png not made" >&2
    return 0
  fi
  if [ "$*" = "--method lai" ]; then
    "$program" "$mesh" --quiet --ply "$work/$name.ply" "$@"
    "$renderer" "$work/$name.ply" "$figures/$name.png" "$yaw" "$pitch" 360
  else
    "$program" "$mesh" --quiet --ply "$work/$name.ply" --polylines "$work/$name.polylines" "$@"
    "$renderer" "$work/$name.ply" "$figures/$name.png" "$yaw" "$pitch" 420 "$work/$name.polylines"
  fi
  echo "doc/figures/$name.png"
}

methods=("$@")
[ ${#methods[@]} -eq 0 ] && methods=(tierny mortara lai)
for method in "${methods[@]}"; do
  case "$method" in
    tierny)
      figure tierny_cat "$root/data/cat.off" 30 15 --method tierny
      figure tierny_torus "$root/data/torus.off" 20 50 --method tierny
      figure tierny_horse "$shared/articulated/horse_cyberware.off" 90 10 --method tierny
      figure tierny_hand "$shared/articulated/hand_closed.off" 0 0 --method tierny
      figure tierny_genus3 "$shared/topology/genus3.off" 0 60 --method tierny
      # The Princeton teddy without and with the limbs' boundaries at their creases.
      figure tierny_teddy "$shared/segmentation/off/161.off" 0 0 --method tierny
      figure tierny_teddy_junctions "$shared/segmentation/off/161.off" 0 0 --method tierny --junction-boundaries
      ;;
    mortara)
      figure mortara_cat "$root/data/cat.off" 30 15 --method mortara
      figure mortara_horse "$shared/articulated/horse_cyberware.off" 90 10 --method mortara
      figure mortara_octopus "$shared/articulated/octopus_small.off" 0 -60 --method mortara
      ;;
    lai)
      # Ridges orange, valleys blue, prongs pink, no region grey.
      figure fandisk_features "$shared/cad/fandisk.off" 30 20 --method lai
      figure joint_features "$shared/cad/joint.off" 30 20 --method lai
      figure octopus_features "$shared/segmentation/off/121.off" 30 20 --method lai
      figure hand_features "$shared/articulated/hand_closed.off" 30 20 --method lai
      figure cat_features "$shared/articulated/cat_lowres.off" 30 20 --method lai
      ;;
    *) echo "render_figures: unknown method $method (tierny, mortara, lai)" >&2; exit 2 ;;
  esac
done
