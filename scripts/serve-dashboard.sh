#!/usr/bin/env bash
# Installs what is missing (scripts/install-tools.sh), builds the dashboard into dist/ and
# serves it on http://127.0.0.1:8080/ (another port: PORT=8000 scripts/serve-dashboard.sh).
# dist/ is a static site: any static file server works as well.
set -euo pipefail
cd "$(dirname "$0")/.."

PORT=${PORT:-8080}
bash scripts/install-tools.sh
bash scripts/trunk-build.sh
echo "The dashboard: http://127.0.0.1:$PORT/ (Ctrl-C stops the server)"
exec python3 -m http.server --bind 127.0.0.1 --directory dist "$PORT"
