#!/usr/bin/env bash
# Prints the version of the wasm-bindgen library in Cargo.lock: the one source of that version.
# Cargo.toml pins it (=x.y.z) so that the lock cannot drift; install-tools.sh installs the
# wasm-bindgen-cli of this version, trunk-build.sh hands it to trunk (TRUNK_TOOLS_WASM_BINDGEN).
set -euo pipefail
cd "$(dirname "$0")/.."

version=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/"/, "", $3); print $3; exit}' Cargo.lock)
if [ -z "$version" ]; then
  echo "wasm-bindgen-version: no wasm-bindgen in Cargo.lock (run cargo generate-lockfile)" >&2
  exit 1
fi
echo "$version"
