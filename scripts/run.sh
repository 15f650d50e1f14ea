#!/usr/bin/env bash
# The run command: installs what is missing, builds, and runs the main job on the shipped sample data — every
# plugin found and checked, then the sample demonstrations validated and summarised. No hardware, no servers.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh
scripts/build.sh build >/dev/null
grasp=build/bin/grasp
sample=examples/postprocess/support_bracket

echo "== plugins found beside grasp (each probed in a child process)"
"$grasp" plugins list
echo
echo "== conformance of the built-in plugins"
"$grasp" conformance build/lib/grasp/plugins/*.so | grep -E "PASSED|FAILED"
echo
echo "== the sample demonstrations: validated against the standard and the registry"
"$grasp" dataset validate "$sample"/file_0.yaml "$sample"/file_1.yaml
"$grasp" dataset info "$sample"/file_0.yaml
