#!/usr/bin/env bash
# Builds the dashboard into dist/ (`trunk build --release`, extra arguments passed on) with the
# tools scripts/install-tools.sh puts in place: wasm-bindgen of the version in Cargo.lock, handed
# to trunk as TRUNK_TOOLS_WASM_BINDGEN (Trunk.toml does not repeat it), and npm's wasm-opt on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."

TRUNK_TOOLS_WASM_BINDGEN=$(bash scripts/wasm-bindgen-version.sh)
export TRUNK_TOOLS_WASM_BINDGEN
export PATH="$PWD/tools/node_modules/.bin:$PATH"
exec trunk build --release "$@"
