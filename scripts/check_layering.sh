#!/usr/bin/env bash
# The agent side (agent, mapping, vlm) must never see simulator ground truth:
# no include of a sim, scene, dataset or eval header, in headers or sources.
# Run by ctest ("architecture: ..."); exits 1 listing every offending line.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
status=0
for stage in agent mapping vlm; do
  for dir in "$root/include/stegnav/$stage" "$root/src/$stage"; do
    [ -d "$dir" ] || continue
    if grep -rnE '#include\s*[<"]stegnav/(sim|scene|dataset|eval)/' "$dir"; then
      status=1
    fi
  done
done
# and their CMake libraries link none of those stages
if sed -n '/stegnav_stage_library(\(agent\|mapping\|vlm\))/,/^$/p' "$root/CMakeLists.txt" |
   grep -E 'target_link_libraries\(stegnav_(agent|mapping|vlm)' | grep -qE 'stegnav_(sim|scene|dataset|eval)\b'; then
  echo "CMakeLists.txt: an agent-side library links a ground-truth stage" >&2
  status=1
fi
[ $status -eq 0 ] && echo "layering: agent, mapping and vlm include and link no ground-truth stage"
exit $status
