#!/usr/bin/env bash
# A study chained through the per-stage binaries, the way users script roadgrip.
# Usage: scripts/study.sh [OUT_DIR]   (default: runs/study-<unix time>)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-runs/study-$(date +%s)}"
BIN="${CARGO_TARGET_DIR:-target}/release"
mkdir -p "$OUT"

# --- Stage 1: Prony series of the tread rubber (prony-fit) ---------------------------------
# The synthetic DSR set of the PIARC tread (thesis Table 2.1), default NNLS fit and the
# thesis' staged fit with four terms; material.ron feeds the later stages.
cargo build --release -q -p prony-fit
"$BIN/prony-fit" data/rheology/piarc_sbr_dsr_synthetic.csv --out "$OUT/prony" --tref 30C
"$BIN/prony-fit" data/rheology/piarc_sbr_dsr_synthetic.csv --out "$OUT/prony-staged" \
  --method staged --terms 4 --no-plots
MATERIAL="$OUT/prony/material.ron"
echo "study: material in $MATERIAL"

# --- Stage 3 (static): inflation and footprint of the PIARC tire (tire-static) -------------
# The PIARC preset at its static-footprint mesh density (its static_mesh: 48 segments, 8 mm
# section elements), inflated to 200 kPa and loaded through the thesis' load classes; the rubber is the
# fitted material's relaxed modulus g_inf (the static footprint's rule, docs/validation.md).
cargo build --release -q -p tire-static
"$BIN/tire-static" --preset piarc-165r15 \
  --material "$MATERIAL" --pressure 200kPa --loads 1200,2000,3000,4000N --out "$OUT/static"
echo "study: footprints in $OUT/static/footprints.csv"
# --- Stage 3 (rolling): steady-state rolling of the PIARC tire at 70 km/h (tire-roll steady) ---
# Free rolling on a road of interface mu = 1.0 from the 4 kN footprint (its tire_mesh.ron beside
# it), then a braking sweep by continuation; the rubber is the fitted material at the
# footprint's temperature.
cargo build --release -q --bin tire-roll
# (A point that does not converge stops the stage with its record; the study goes on.)
if "$BIN/tire-roll" steady --footprint "$OUT/static/footprint.ron" --material "$MATERIAL" \
    --speed 70km/h --mu 1.0 --slip-ratios 0,0.05,...,0.2 --out "$OUT/roll"; then
    echo "study: rolling points in $OUT/roll/operating_points.csv"
else
    echo "study: tire-roll stopped; how is recorded in $OUT/roll/rolling.ron"
fi
# --- pave-surface: the four mixes of the thesis on the default patch, then the CT path -------
cargo build --release -q --bin pave-surface
for mix in SMA UTS PA AC-10; do
    "$BIN/pave-surface" --mix "$mix" --seed 1 --size 200x150mm --dx 0.25mm --out "$OUT/pave-$mix"
done
"$BIN/pave-surface" --mix PA --seed 1 --size 50x50mm --dx 0.25mm \
    --write-ct "$OUT/pave-ct-slices" --out "$OUT/pave-PA-ct-source"
"$BIN/pave-surface" --ct "$OUT/pave-ct-slices" --voxel 0.25mm --thresholds 70,155 \
    --out "$OUT/pave-PA-ct"

# --- Stage 3 (transient): the rolling tire at 20 % slip over 60 mm of each mix, and on the smooth
# road (the cross-check against the steady point): friction and its hysteretic part -----------
if [ -f "$OUT/roll/rolling.ron" ]; then
    for mix in SMA UTS PA AC-10; do
        "$BIN/tire-roll" transient --from "$OUT/roll/rolling.ron" \
            --surface "$OUT/pave-$mix/surface.ron" --slip-ratio 0.2 --length 60mm \
            --out "$OUT/roll-transient-$mix" \
            || echo "study: tire-roll transient on $mix stopped; see $OUT/roll-transient-$mix/rolling.ron"
    done
    "$BIN/tire-roll" transient --from "$OUT/roll/rolling.ron" --smooth --slip-ratio 0.2 \
        --length 60mm --out "$OUT/roll-transient-smooth" \
        || echo "study: tire-roll transient on the smooth road stopped"
fi

# --- tire-mesh: the tires of the study (thesis 3.3, 7.2) ---------------------------------
# PIARC 165R15 smooth (default mesh), the ASTM E501 rib tire new and worn, the patterned
# passenger tire; each writes tire_mesh.ron, tire2d/3d.vtu, tire2d/3d.inp, summary.csv.
cargo build --release -q --bin tire-mesh
"$BIN/tire-mesh" --preset piarc-165r15 --out "$OUT/tire-piarc"
for depth in 9.8mm 7mm 5mm; do
  "$BIN/tire-mesh" --preset astm-e501 --groove-depth "$depth" --out "$OUT/tire-e501-$depth"
done
"$BIN/tire-mesh" --preset passenger-185-60r15 --out "$OUT/tire-185-60r15"
grep -h "volume_rubber" "$OUT"/tire-*/summary.csv

# --- tire-heat (stage 5): steady temperature at 70 km/h, then warm-up (250 s) and cool-down
# to 2500 s (thesis 4.4.1-4.4.2), on the PIARC 165R15 section. Prescribed region sources
# (W/m^3), the thermal stage alone; the tread rubber from prony-fit (computed sources below).
cargo build --release -q --bin tire-heat
HEAT_SOURCES="TREAD=60000,SHOULDER=60000,BELT=40000,BELT_EDGE=60000,SIDEWALL=20000,APEX=30000,BEAD=10000,LINER=10000"
"$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" --region-source "$HEAT_SOURCES" \
    --material "$MATERIAL" \
    --ambient 21C --pavement 21C --air 36C --speed 70km/h --out "$OUT/tire-heat-steady"
"$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" --region-source "$HEAT_SOURCES" \
    --material "$MATERIAL" \
    --ambient 21C --pavement 21C --air 36C --speed 70km/h \
    --transient --until 2500s --stop-at 250s --out "$OUT/tire-heat-transient"
"$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" --region-source "$HEAT_SOURCES" \
    --material "$MATERIAL" \
    --ambient 21C --pavement 21C --air 36C --speed 70km/h \
    --transient --until 3000s --out "$OUT/tire-heat-warmup"

# --- dissipate (stage 4) and tire-heat on its sources: the rolling tire's heat -----------
# The last rolling point (20 % slip) -> dashpot heat per cell and the friction heat on the
# tread of the PIARC section -> the steady temperature and a 250 s warm-up with cool-down.
if [ -f "$OUT/roll/rolling.ron" ]; then
    cargo build --release -q --bin dissipate
    "$BIN/dissipate" --rolling "$OUT/roll/rolling.ron" --mesh "$OUT/tire-piarc/tire_mesh.ron" \
        --out "$OUT/dissipate"
    "$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" --source "$OUT/dissipate/heat_source.ron" \
        --material "$MATERIAL" --ambient 21C --pavement 21C --air 36C --speed 70km/h \
        --out "$OUT/tire-heat-computed"
    "$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" --source "$OUT/dissipate/heat_source.ron" \
        --material "$MATERIAL" --ambient 21C --pavement 21C --air 36C --speed 70km/h \
        --transient --until 2500s --stop-at 250s --out "$OUT/tire-heat-computed-transient"
fi

# --- thesis 4.4.1-4.4.2: the free-rolling tire's steady field, then the warm-up at 86 % slip on
# the SMA (the transient's heat over texture), the sources off after 251 s, cool-down to 2551 s,
# at PT 21 C, AT 21 C, CAT 36 C (docs/validation.md, "Warm-up at 86 % slip") ---------------
if [ -f "$OUT/roll/rolling_free.ron" ]; then
    "$BIN/tire-roll" steady --footprint "$OUT/static/footprint.ron" --material "$MATERIAL" \
        --speed 70km/h --mu 1.0 --start "$OUT/roll/rolling_free.ron" \
        --slip-ratios 0.2,0.4,0.6,0.86 --out "$OUT/roll-86" \
        || echo "study: tire-roll steady to 86 % slip stopped; see $OUT/roll-86/rolling.ron"
    "$BIN/tire-roll" transient --from "$OUT/roll-86/rolling.ron" \
        --surface "$OUT/pave-SMA/surface.ron" --slip-ratio 0.86 --length 100mm \
        --out "$OUT/roll-transient-86-SMA" \
        || echo "study: tire-roll transient at 86 % slip stopped"
    cargo build --release -q --bin dissipate
    THESIS_AIR=(--material "$MATERIAL" --ambient 21C --pavement 21C --air 36C --speed 70km/h)
    if "$BIN/dissipate" --rolling "$OUT/roll/rolling_free.ron" \
        --mesh "$OUT/tire-piarc/tire_mesh.ron" --out "$OUT/dissipate-free"; then
        "$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" \
            --source "$OUT/dissipate-free/heat_source.ron" "${THESIS_AIR[@]}" \
            --out "$OUT/tire-heat-free"
    fi
    # a transient that stopped leaves a state dissipate refuses: the study goes on
    if "$BIN/dissipate" --rolling "$OUT/roll-transient-86-SMA/rolling.ron" \
        --mesh "$OUT/tire-piarc/tire_mesh.ron" --out "$OUT/dissipate-86"; then
        "$BIN/tire-heat" --mesh "$OUT/tire-piarc/tire_mesh.ron" \
            --source "$OUT/dissipate-86/heat_source.ron" "${THESIS_AIR[@]}" \
            --transient --until 2551s --stop-at 251s --out "$OUT/tire-heat-86"
    else
        echo "study: no heat of the 86 % slip transient; see $OUT/roll-transient-86-SMA/rolling.ron"
    fi
fi

# --- cornering trends (thesis 5.5): the coarse PIARC mesh on the smooth road at 45 km/h, slip
# angles from free rolling, against load, pressure and speed (docs/validation.md) ------------
corner() { # name pressure load speed last-angle
    [ -f "$OUT/corner-fp-$2-$3/footprint.ron" ] || "$BIN/tire-static" --preset piarc-165r15 \
        --pressure "$2" --loads "$3" --segments 24 --element-size 16mm --material "$MATERIAL" \
        --out "$OUT/corner-fp-$2-$3"
    "$BIN/tire-roll" steady --footprint "$OUT/corner-fp-$2-$3/footprint.ron" --material "$MATERIAL" \
        --speed "$4" --mu 1.0 --slip-angles "0,1,...,$5deg" --out "$OUT/corner-$1" \
        || echo "study: cornering $1 stopped; see $OUT/corner-$1/rolling.ron"
}
corner base 200kPa 4000N 45km/h 10
for load in 1500N 3000N 4500N; do corner "load-$load" 200kPa "$load" 45km/h 5; done
for p in 110kPa 350kPa; do corner "pressure-$p" "$p" 4000N 45km/h 5; done
for v in 25km/h 75km/h; do corner "speed-$v" 200kPa 4000N "$v" 5; done
cargo run --release -q -p roadgrip-chain --example cornering_trends -- "$OUT/cornering-load" 5 \
    "1.5 kN=$OUT/corner-load-1500N" "3 kN=$OUT/corner-load-3000N" "4 kN=$OUT/corner-base" \
    "4.5 kN=$OUT/corner-load-4500N" || echo "study: a cornering run is missing"

# --- Stage 6: hydroplaning (hydroplane) -----------------------------------------------------
# Empirical speeds at the PIARC inflation pressure over a 5 mm film; the dam break at two
# resolutions (front convergence and Martin & Moyce); still water; the rigid tire
# over a 7 mm film: the loaded FE tire of the static stage (its footprint state) and, for
# comparison, the geometric plane-cut PIARC 165R15; the deforming FE tire in the film (hydro II,
# `hydroplane tire`), free rolling and locked, and the ASTM E524 NASA set (coarse mesh, 4.8 kN,
# 110-260 kPa) of docs/validation.md.
cargo build --release -q -p hydroplane
"$BIN/hydroplane" empirical --pressure 200kPa --water-depth 5mm --mtd 1mm --tread-depth 8mm \
  --footprint-aspect 0.66 --out "$OUT/hydro-empirical"
for n in 24 48; do
  "$BIN/hydroplane" dambreak --cells-per-a "$n" --until-t 3.0 --quiet --out "$OUT/hydro-dambreak-$n"
done
"$BIN/hydroplane" still-water --dim 2 --quiet --out "$OUT/hydro-still-water-2d"
"$BIN/hydroplane" still-water --dim 3 --width 0.1m --until 0.5s --quiet --out "$OUT/hydro-still-water-3d"
"$BIN/hydroplane" rigid-tire --geometry piarc-165r15 --load 4kN --pressure 200kPa \
  --water-depth 7mm --speeds 40,60,80,100,120km/h --cell 4mm --quiet --out "$OUT/hydro-rigid-tire"
"$BIN/hydroplane" rigid-tire --footprint "$OUT/static/footprint.ron" \
  --water-depth 7mm --speeds 40,60,80,100,120km/h --cell 4mm --quiet --out "$OUT/hydro-rigid-tire-fe"
"$BIN/hydroplane" tire --footprint "$OUT/static/footprint.ron" --material "$MATERIAL" \
  --water-depth 7mm --speeds 60,70,80km/h --cell 4mm --quiet --out "$OUT/hydro-tire" \
  || echo "study: hydroplane tire stopped; see $OUT/hydro-tire/hydro.ron"
"$BIN/hydroplane" tire --footprint "$OUT/static/footprint.ron" --material "$MATERIAL" \
  --water-depth 7mm --speeds 50,60,70km/h --slip-ratio 1 --cell 4mm --quiet \
  --out "$OUT/hydro-tire-locked" || echo "study: hydroplane tire (locked) stopped"
cargo build --release -q -p tire-static
for p in 110 140 170 230 260; do
  "$BIN/tire-static" --preset astm-e524 --pressure ${p}kPa --loads 4800N --segments 24 \
    --element-size 16mm --quiet --out "$OUT/static-e524-$p"
  nasa=$(awk -v p="$p" 'BEGIN { printf "%.0f", 6.36 * sqrt(p) }')
  "$BIN/hydroplane" tire --footprint "$OUT/static-e524-$p/footprint.ron" --material "$MATERIAL" \
    --water-depth 7mm --speeds "$((nasa * 3 / 4)),$((nasa * 9 / 10)),${nasa}km/h" --cell 4mm \
    --max-iterations 6 --tolerance 0.03 --quiet --out "$OUT/hydro-tire-e524-$p" \
    || echo "study: hydroplane tire on the E524 at $p kPa stopped"
done
# the trends with the water depth and the slip ratio on the E524 at 200 kPa (thesis 7.3)
"$BIN/tire-static" --preset astm-e524 --pressure 200kPa --loads 4800N --segments 24 \
  --element-size 16mm --quiet --out "$OUT/static-e524-200"
for trend in "5mm 0" "7mm 0" "10mm 0" "7mm 0.2"; do
  set -- $trend
  "$BIN/hydroplane" tire --footprint "$OUT/static-e524-200/footprint.ron" --material "$MATERIAL" \
    --water-depth "$1" --speeds 60,70,80km/h --slip-ratio "$2" --cell 4mm --max-iterations 6 \
    --tolerance 0.03 --quiet --out "$OUT/hydro-tire-e524-200-$1-slip$2" \
    || echo "study: hydroplane tire on the E524 ($1 of water, slip $2) stopped"
done
echo "study: hydro results in $OUT/hydro-*"
