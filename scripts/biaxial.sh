#!/usr/bin/env bash
# The main job: a biaxial test of an MH-bonded specimen on built-in defaults (1,500 discs,
# 274 K, 10 MPa water pressure, 1 MPa confining, strain rate 0.0625 1/s, to 15 % axial strain).
# Extra arguments go to the biaxial program (see: build/examples/biaxial --help).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target biaxial
out=out/biaxial
args=("$@")
for ((k = 0; k < ${#args[@]}; ++k)); do [[ ${args[k]} == --out ]] && out=${args[k + 1]}; done
./build/examples/biaxial --out "$out" "$@"
echo "pictures: $out/stress_strain.png $out/specimen_O.png $out/specimen_B.png $out/specimen_E.png"
