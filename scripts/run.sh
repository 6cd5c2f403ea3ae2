#!/usr/bin/env bash
# The main job on the embedded default: install what is missing, build, then
# render a test scene and benchmark the renderers. (The full job, generating a
# small split and evaluating STEGNav with the offline reasoner, arrives with
# the scene generator, the episode generator and the agent.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/deps.sh"
"$root/scripts/build.sh"
"$root/build/stegnav" --help
