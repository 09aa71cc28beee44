#!/usr/bin/env bash
# The main job: a biaxial test of an MH-bonded specimen on built-in defaults (1,500 discs,
# 274 K, 10 MPa water pressure, 1 MPa confining, to 15 % axial strain), loaded by the
# equilibrium driver (strain increments of 1e-4, each held until the unbalanced force ratio is
# below 1e-4: docs/biaxial.md, "Loading"; docs/calibration.md section 4 for why). Extra arguments
# go to the biaxial program (see: build/examples/biaxial --help); with --loading, --strain-rate,
# --check-rate or --resume among them the program's own choice of driver applies (constant rate
# unless told otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target biaxial
out=out/biaxial
args=("$@")
driver=(--loading equilibrium)
for ((k = 0; k < ${#args[@]}; ++k)); do
  case ${args[k]} in
    --out) out=${args[k + 1]} ;;
    --loading | --strain-rate | --check-rate | --resume) driver=() ;;
  esac
done
./build/examples/biaxial --out "$out" "${driver[@]}" "$@"
echo "pictures: $out/stress_strain.png $out/specimen_O.png $out/specimen_B.png $out/specimen_E.png"
