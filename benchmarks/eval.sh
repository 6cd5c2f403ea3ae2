#!/usr/bin/env bash
# Evaluation benchmark (issue 8, "Speed"): end-to-end subtasks per hour of
# `stegnav eval` (STEGNav, offline reasoner, configs/default.json) on generated
# GOAT splits of growing size, and how the cost grows with scene size and
# episode length. Prints Markdown tables; keeps every split and run folder.
#
#   benchmarks/eval.sh [HOUSES...]          (default: 1 2 4)
#   benchmarks/eval.sh --profile [HOUSES]   perf profile of one episode of the
#                                           split of HOUSES houses (default 1),
#                                           --threads 1: shares of the time by stage
#
# Environment: STEGNAV_BUILD (build folder, default build), THREADS (2),
# CONFIG (configs/default.json), AGENT (stegnav), EPISODES_PER_SCENE (2),
# SEED (100: gen-scenes and gen-episodes), BENCH_DIR (where splits and runs
# go, default a new /tmp/stegnav-bench-eval.XXXXXX).
# The load average is printed before and after each run: the figures are
# only comparable at similar load.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${STEGNAV_BUILD:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
stegnav="$build/stegnav"
threads="${THREADS:-2}"
config="${CONFIG:-configs/default.json}"
agent="${AGENT:-stegnav}"
per_scene="${EPISODES_PER_SCENE:-2}"
seed="${SEED:-100}"
bench="${BENCH_DIR:-$(mktemp -d /tmp/stegnav-bench-eval.XXXXXX)}"
profile=0
if [ "${1:-}" = "--profile" ]; then profile=1; shift; fi
houses=("$@")
[ ${#houses[@]} -gt 0 ] || houses=(1 2 4)
[ "$profile" = 0 ] || houses=("${houses[0]}")
[ -x "$stegnav" ] || { echo "eval.sh: $stegnav not built" >&2; exit 1; }
cd "$root"  # stegnav eval reads configs/ from the source tree
mkdir -p "$bench"
echo "eval.sh: $(nproc) cores, threads $threads, config $config, agent $agent, into $bench" >&2

make_split() {  # make_split N: the split of N houses under $bench/housesN
  local split="$bench/houses$1"
  if [ ! -d "$split/episodes/content" ]; then
    "$stegnav" gen-scenes --out "$split" --count "$1" --seed "$seed" >&2
    "$stegnav" gen-episodes --scenes "$split/scenes/val" --out "$split/episodes" --kind goat \
      --episodes-per-scene "$per_scene" --seed "$seed" >&2
  fi
}

if [ "$profile" = 1 ]; then
  command -v perf >/dev/null || { echo "eval.sh: --profile needs perf (apt-get install linux-perf)" >&2; exit 1; }
  make_split "${houses[0]}"
  split="$bench/houses${houses[0]}"
  run="$split/profile-$agent"
  rm -rf "$run"
  echo "eval.sh: load before $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  # 200 samples/s of CPU time with DWARF call stacks (the Release build has no frame pointers)
  perf record -F 200 --call-graph dwarf,16384 -o "$run.perf.data" -- "$stegnav" eval --config "$config" \
    --scenes "$split/scenes" --episodes "$split/episodes" --out "$run" --threads 1 --max-episodes 1 \
    --agent "$agent" >"$run.log" 2>&1
  echo "eval.sh: load after $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  # the classifier: reads `perf script` (a sample = a header line, its frames leaf first, a blank line)
  cat >"$run.classify.py" <<'PY'
import re, sys
from collections import Counter

# perf script -F tid,period,ip,sym,dso --no-inline: a sample is a header line, its frames (leaf first), a blank line
# exclusive buckets: the first rule that matches a frame, from the leaf up, decides the sample
RULES = [
    ("rendering: Embree traversal", lambda s, d: "libembree" in d),
    ("rendering: our shading and packets", lambda s, d: s.startswith("stegnav::sim::") and re.search(r"Render|render|Ray|ray", s)),
    ("mapping: OctoMap", lambda s, d: "liboctomap" in d or "liboctomath" in d or "octomap::" in s),
    ("planning: GridPlanner and frontiers", lambda s, d: re.match(r"stegnav::mapping::(GridPlanner|.*[Ff]rontier)", s)),
    ("mapping: occupancy (ours)", lambda s, d: re.match(r"stegnav::mapping::(OccupancyMap|OccupancyGrid|.*back_project)", s)),
    ("mapping: scene graph and rooms", lambda s, d: re.match(r"stegnav::mapping::(SceneGraph|.*[Rr]oom)", s)),
    ("mapping: map pictures", lambda s, d: re.match(r"stegnav::mapping::.*(picture|draw)", s)),
    ("image resizing (cv::resize)", lambda s, d: "cv::resize" in s or "resizeGeneric" in s or "ResizeArea" in s or "resizeNN" in s),
    ("appearance features", lambda s, d: s.startswith("stegnav::perception::") and re.search(r"appearance|histogram|Appearance", s)),
    ("perception: simulated detector", lambda s, d: s.startswith("stegnav::perception::")),
    ("reasoner: offline VLM", lambda s, d: s.startswith("stegnav::vlm::")),
    ("agent: event graph, prompts, memory", lambda s, d: s.startswith("stegnav::agent::")),
    ("eval: geodesics, embodiment, traces", lambda s, d: s.startswith("stegnav::eval::") or s.startswith("stegnav::dataset::")),
    ("simulator: other", lambda s, d: s.startswith("stegnav::sim::")),
    ("mapping: other", lambda s, d: s.startswith("stegnav::mapping::")),
    ("core: images, JSON, PNG", lambda s, d: s.startswith("stegnav::") or "nlohmann" in s or "libpng" in d or "libz" in d),
]
# inclusive: share of samples with the function anywhere on the stack
INCLUSIVE = [
    ("Renderer/RayCaster (sim)", r"stegnav::sim::[^|]*(Render|render)"),
    ("OccupancyMap (mapping)", r"stegnav::mapping::OccupancyMap"),
    ("SceneGraph (mapping)", r"stegnav::mapping::SceneGraph"),
    ("GridPlanner (mapping)", r"stegnav::mapping::GridPlanner"),
    ("frontiers (mapping)", r"stegnav::mapping::[^|]*[Ff]rontier"),
    ("simulated detector (perception)", r"stegnav::perception::SimulatedDetector"),
    ("appearance features (perception)", r"stegnav::perception::[^|]*(appearance|Appearance)"),
    ("cv::resize", r"cv::resize"),
    ("offline reasoner (vlm)", r"stegnav::vlm::"),
    ("VlmClient (vlm)", r"stegnav::vlm::VlmClient"),
    ("StegnavAgent (agent)", r"stegnav::agent::StegnavAgent"),
    ("event graph (agent)", r"stegnav::agent::EventGraph"),
    ("prompt rendering (agent)", r"stegnav::agent::[^|]*[Pp]rompt"),
    ("SimEmbodiment (eval)", r"stegnav::eval::SimEmbodiment"),
    ("geodesic / nav grid (sim)", r"stegnav::sim::(Geodesic|NavGrid|geodesic)"),
    ("map pictures", r"stegnav::mapping::[^|]*(picture|Picture)"),
    ("write traces / PNG", r"write_rgb_png|write_json_file|png_write"),
]

def samples(stream):
    frames, header = [], None
    for line in stream:
        line = line.rstrip("\n")
        if not line.strip():
            if header is not None:
                yield frames
            frames, header = [], None
            continue
        if not line.startswith((" ", "\t")):
            header = line
            continue
        m = re.match(r"\s*[0-9a-f]+\s+(.*?)\s+\((.*)\)$", line)
        if m:
            sym = re.sub(r"\+0x[0-9a-f]+$", "", m.group(1))
            frames.append((sym, m.group(2)))
    if header is not None:
        yield frames

exclusive, inclusive, leaf_dso, leaf_sym = Counter(), Counter(), Counter(), Counter()
detail, callers = Counter(), Counter()
def short(sym):
    return re.sub(r"\(.*$", "", sym)[:80]
total = 0
for frames in samples(sys.stdin):
    if not frames:
        continue
    total += 1
    bucket = "other (libc, libstdc++, kernel, unresolved)"
    for sym, dso in frames:
        hit = next((name for name, rule in RULES if rule(sym, dso)), None)
        if hit:
            bucket = hit
            break
    exclusive[bucket] += 1
    ours = next((s for s, _ in frames if s.startswith("stegnav::")), "")
    detail[(bucket, short(ours))] += 1
    if bucket in ("appearance features", "image resizing (cv::resize)"):
        owner = next((short(s) for s, _ in frames if re.match(r"stegnav::(vlm|agent|eval)::", s)), "?")
        callers[(bucket, owner)] += 1
    stack = " | ".join(s for s, _ in frames)  # patterns use [^|]* to stay inside one frame
    for name, pattern in INCLUSIVE:
        if re.search(pattern, stack):
            inclusive[name] += 1
    leaf_dso[frames[0][1].split("/")[-1]] += 1
    leaf_sym[frames[0][0][:90]] += 1

print(f"{total} samples")
print()
print("| where the time goes (exclusive: first match from the leaf up) | share |")
print("|---|---|")
for name, n in exclusive.most_common():
    print(f"| {name} | {100 * n / total:.1f} % |")
print()
print("| under (inclusive: anywhere on the stack) | share |")
print("|---|---|")
for name, n in sorted(inclusive.items(), key=lambda kv: -kv[1]):
    print(f"| {name} | {100 * n / total:.1f} % |")
print()
print("| bucket | nearest function of ours | share |")
print("|---|---|---|")
for (bucket, name), n in detail.most_common(30):
    print(f"| {bucket} | `{name}` | {100 * n / total:.1f} % |")
print()
print("| bucket | called from | share |")
print("|---|---|---|")
for (bucket, name), n in callers.most_common(10):
    print(f"| {bucket} | `{name}` | {100 * n / total:.1f} % |")
print()
print("| leaf library | share |")
print("|---|---|")
for name, n in leaf_dso.most_common(8):
    print(f"| {name} | {100 * n / total:.1f} % |")
print()
print("| leaf function | share |")
print("|---|---|")
for name, n in leaf_sym.most_common(15):
    print(f"| `{name}` | {100 * n / total:.1f} % |")
PY
  perf script -i "$run.perf.data" -F tid,period,ip,sym,dso --no-inline 2>/dev/null | python3 "$run.classify.py"
  exit 0
fi

runs=()
for n in "${houses[@]}"; do
  make_split "$n"
  split="$bench/houses$n"
  run="$split/run-$agent-t$threads"
  rm -rf "$run"
  load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
  TIMEFORMAT="%R %U %S"
  # bash's time: wall, user and system seconds of the whole eval process
  { time "$stegnav" eval --config "$config" --scenes "$split/scenes" --episodes "$split/episodes" \
      --out "$run" --threads "$threads" --agent "$agent" >"$run.log" 2>&1; } 2>"$run.time"
  load_after="$(cut -d' ' -f1-3 /proc/loadavg)"
  echo "$load_before|$load_after|$(cat "$run.time")" >"$run.bench"
  runs+=("$run")
done

python3 - "${runs[@]}" <<'PY'
import glob, json, os, sys

def jsonl(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]

print("| houses | rooms | area m² | episodes | subtasks | actions | wall s | CPU s | subtasks/h | s/subtask | ms/action | SR % | SPL % | load before → after |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
per_scene, samples = [], []
for run in sys.argv[1:]:
    split = os.path.dirname(run)
    summary = json.load(open(os.path.join(run, "summary.json")))
    subtasks = jsonl(os.path.join(run, "subtasks.jsonl"))
    episodes = jsonl(os.path.join(run, "episodes.jsonl"))
    before, after, clock = open(run + ".bench").read().strip().split("|")
    wall, user, system = (float(x) for x in clock.split())
    infos = {}
    for path in glob.glob(os.path.join(split, "scenes/val/*/*.scene_info.json")):
        info = json.load(open(path))
        infos[info["scene"]] = info
    rooms = sum(len(i["rooms"]) for i in infos.values())
    area = sum(r["area_m2"] for i in infos.values() for r in i["rooms"])
    actions = sum(s["actions"] for s in subtasks)
    n = len(subtasks)
    print(f"| {len(infos)} | {rooms} | {area:.0f} | {len(episodes)} | {n} | {actions} | {wall:.1f} | {user + system:.1f} "
          f"| {3600 * n / wall:.0f} | {wall / n:.2f} | {1000 * wall / actions:.1f} "
          f"| {100 * summary['success_rate']:.1f} | {100 * summary['spl']:.1f} | {before} → {after} |")
    for name, info in sorted(infos.items()):
        mine = [s for s in subtasks if name in s["scene"]]
        eps = [e for e in episodes if name in e["scene"]]
        if not mine:
            continue
        sub_s = sum(s["wall_seconds"] for s in mine)
        ep_s = sum(e["wall_seconds"] for e in eps)
        per_scene.append((len(infos), name, len(info["rooms"]), sum(r["area_m2"] for r in info["rooms"]),
                          len(info["objects"]), len(eps), len(mine), sum(s["actions"] for s in mine),
                          sum(s["steps"] for s in mine), sub_s, ep_s - sub_s))
    samples += [(s["actions"], s["steps"], s["wall_seconds"]) for s in subtasks]

print()
print("Per scene (thread seconds: the subtasks' own wall time, summed; overhead = episode time outside")
print("its subtasks, the scene's first load included):")
print()
print("| split | scene | rooms | area m² | objects | episodes | subtasks | actions | steps | subtask s | ms/action | s/step | overhead s |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for (split_n, name, rooms, area, objects, eps, n, actions, steps, sub_s, overhead) in per_scene:
    print(f"| {split_n} | {name} | {rooms} | {area:.0f} | {objects} | {eps} | {n} | {actions} | {steps} | {sub_s:.1f} "
          f"| {1000 * sub_s / actions:.1f} | {sub_s / max(steps, 1):.2f} | {overhead:.1f} |")

# episode length: a subtask's time against its actions and high-level steps (least squares)
def fit(xs, ys):
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else 0.0
    a = my - b * mx
    ss = sum((y - my) ** 2 for y in ys)
    r2 = 1 - sum((y - a - b * x) ** 2 for x, y in zip(xs, ys)) / ss if ss else 0.0
    return a, b, r2
a, b, r2 = fit([s[0] for s in samples], [s[2] for s in samples])
c, d, q2 = fit([s[1] for s in samples], [s[2] for s in samples])
print()
print(f"Subtask time against its length, {len(samples)} subtasks: "
      f"{a:.2f} s + {1000 * b:.1f} ms/action (R² {r2:.2f}); {c:.2f} s + {d:.2f} s/step (R² {q2:.2f})")
PY
