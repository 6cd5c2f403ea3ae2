// Measuring a GOAT-Bench-format split the way `dataset compare` reports it.
#include "stegnav/dataset/split_compare.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/strings.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/dataset/unmodelled_fields.hpp"
#include "stegnav/dataset/text_file.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "stegnav/sim/semantic_txt.hpp"

namespace stegnav::dataset {
namespace {

constexpr double kStoreyGap_m = 1.0;  // heights this far apart or more are different storeys

// The word lists a description is measured with (English, not any writer's template).
const char* const kColourWords[] = {"red",   "orange", "yellow", "green",  "blue",  "purple", "violet", "pink",
                                    "brown", "black",  "white",  "gray",   "grey",  "beige",  "tan",    "cream",
                                    "gold",  "golden", "silver", "maroon", "navy",  "teal",   "turquoise",
                                    "ivory", "bronze", "copper", "colorful", "colourful"};
const char* const kRoomWords[] = {"room",    "kitchen", "bedroom",  "bathroom", "restroom", "washroom", "hallway",
                                  "hall",    "corridor", "office",  "study",    "laundry",  "garage",   "closet",
                                  "basement", "attic",  "foyer",    "entryway", "lounge",   "nursery",  "pantry",
                                  "porch",   "balcony", "lobby",    "library"};
const char* const kLeftRight[] = {"left", "right"};
const char* const kAboveBelow[] = {"above", "below", "under", "underneath", "beneath", "over"};
const char* const kNear[] = {"near", "nearby", "beside", "next to", "close to", "by", "adjacent"};
const char* const kOn[] = {"on", "on top of"};

std::string lower(const std::string& text) {
  std::string out = text;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Whole words (or a phrase of them) of `list` in `text`.
template <size_t N>
bool says_any(const std::string& text, const char* const (&list)[N]) {
  for (const char* phrase : list) {
    const std::string p = phrase;
    for (size_t at = text.find(p); at != std::string::npos; at = text.find(p, at + 1)) {
      const bool starts = at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
      const size_t end = at + p.size();
      const bool ends = end >= text.size() || !std::isalnum(static_cast<unsigned char>(text[end]));
      if (starts && ends) return true;
    }
  }
  return false;
}

// Heights into storeys: sorted, a new storey where the gap is kStoreyGap_m or more.
std::vector<double> storey_floors(std::vector<double> heights) {
  std::sort(heights.begin(), heights.end());
  std::vector<double> floors;
  for (size_t i = 0; i < heights.size(); ++i) {
    if (i == 0 || heights[i] - heights[i - 1] >= kStoreyGap_m) floors.push_back(heights[i]);
  }
  return floors;
}

// The storey index of a height among the storeys' lowest heights.
int storey_of(const std::vector<double>& floors, double y) {
  int k = 0;
  for (size_t i = 0; i < floors.size(); ++i) {
    if (y >= floors[i] - 0.5 * kStoreyGap_m) k = static_cast<int>(i);
  }
  return k;
}

double share(size_t part, size_t whole) { return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole); }

struct SceneSample {
  std::vector<Vec3f> starts;
  std::vector<std::vector<Vec3f>> first_goals;  // by episode
};

void measure_scenes(const std::map<std::string, SceneSample>& scenes, const std::string& scenes_dir,
                    SplitProfile* out) {
  std::vector<double> objects, rooms, area, geodesic;
  for (const auto& [scene_id, sample] : scenes) {
    const std::string mesh = resolve_scene_mesh(scenes_dir, scene_id);
    const std::string txt = sim::semantic_txt_path(mesh);
    sim::SemanticAnnotations annotations;
    if (std::filesystem::is_regular_file(txt)) annotations = sim::read_semantic_txt(txt);
    std::set<int> regions;
    for (const sim::SemanticObject& o : annotations.objects()) {
      if (o.region_id >= 0) regions.insert(o.region_id);
    }
    objects.push_back(static_cast<double>(annotations.objects().size()));
    rooms.push_back(static_cast<double>(regions.size()));
    sim::SceneLoadOptions load;
    load.load_semantics = false;
    load.load_textures = false;
    const sim::SceneAssetPtr asset = sim::load_scene(mesh, load);
    const std::shared_ptr<const sim::NavMesh> navmesh =
        sim::navmesh_for_scene(asset->mesh, mesh, asset->name, sim::goat_navmesh_settings(),
                               sim::NavMeshSource::automatic)
            .navmesh;
    area.push_back(navmesh->navigable_area_m2());
    sim::NavMeshQuery query(navmesh);
    for (size_t e = 0; e < sample.starts.size(); ++e) {
      const std::optional<double> d = query.distance_to_nearest(sample.starts[e], sample.first_goals[e]);
      if (d) {
        geodesic.push_back(*d);
      } else {
        ++out->unreachable_first_goals;
      }
    }
  }
  out->scenes_read = true;
  out->objects_per_scene = quartiles_of(objects);
  out->rooms_per_scene = quartiles_of(rooms);
  out->navigable_area_m2 = quartiles_of(area);
  out->start_goal_geodesic_m = quartiles_of(geodesic);
}

std::string fixed(double v, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

std::string quartile_text(const Quartiles& q, int digits) {
  if (q.n == 0) return "--";
  return cat(fixed(q.median, digits), " (", fixed(q.q1, digits), "–", fixed(q.q3, digits), "; ", fixed(q.min, digits),
             "–", fixed(q.max, digits), ")");
}

std::string percent_text(double fraction) { return fixed(100.0 * fraction, 1) + " %"; }

nlohmann::json to_json(const Quartiles& q) {
  return {{"n", q.n}, {"min", q.min}, {"q1", q.q1}, {"median", q.median}, {"q3", q.q3}, {"max", q.max}};
}

}  // namespace

Quartiles quartiles_of(std::vector<double> values) {
  Quartiles q;
  q.n = values.size();
  if (values.empty()) return q;
  std::sort(values.begin(), values.end());
  // the inclusive method: linear interpolation at (n - 1) p
  const auto at = [&](double p) {
    const double x = p * static_cast<double>(values.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(x));
    const double f = x - static_cast<double>(i);
    return i + 1 < values.size() ? values[i] + f * (values[i + 1] - values[i]) : values[i];
  };
  q.min = values.front();
  q.q1 = at(0.25);
  q.median = at(0.5);
  q.q3 = at(0.75);
  q.max = values.back();
  return q;
}

SplitProfile profile_split(const std::string& path, const std::string& scenes_dir) {
  SplitProfile p;
  p.path = path;
  std::vector<double> lengths, instances_per_scene, words, euclid, storeys, coverage, view_points;
  std::map<Modality, size_t> per_modality;
  std::set<std::string> categories, scene_ids;
  std::set<std::string> descriptions;
  size_t distractors = 0, multi_storey = 0, one_storey_episodes = 0;
  std::map<std::string, SceneSample> samples;
  for (const std::string& file_path : episode_files(path)) {
    const nlohmann::json json = read_json_text_file(file_path);
    if (!json.is_object() || !json.contains("goals") || json.contains("goals_by_category")) {
      throw Error(cat(file_path, ": not a GOAT-Bench episode file (dataset compare reads GOAT-Bench splits)"));
    }
    const GoatFile file = goat_from_json(json, file_path);
    for (const auto& [field, count] : unmodelled_fields(json)) p.unmodelled_fields[field] += count;
    // the file's goals: instances per scene, view points, storeys
    std::map<std::string, std::set<std::string>> instances_of_scene;
    std::map<std::string, std::vector<double>> heights_of_scene;
    for (const auto& [key, instances] : file.goals) {
      for (const GoalInstance& instance : instances) {
        view_points.push_back(static_cast<double>(instance.view_points.size()));
        for (const ViewPoint& v : instance.view_points) {
          for (const GoatEpisode& e : file.episodes) {
            if (goal_key(e.scene_id, instance.object_category) == key) {
              heights_of_scene[e.scene_id].push_back(v.agent_state.position_m.y());
              instances_of_scene[e.scene_id].insert(instance.object_id.str());
              break;
            }
          }
        }
      }
    }
    for (const GoatEpisode& episode : file.episodes) heights_of_scene[episode.scene_id].push_back(episode.start.position_m.y());
    std::map<std::string, std::vector<double>> floors_of_scene;
    for (const auto& [scene_id, heights] : heights_of_scene) {
      if (scene_ids.count(scene_id)) continue;  // a scene split over files: counted once
      floors_of_scene[scene_id] = storey_floors(heights);
      storeys.push_back(static_cast<double>(floors_of_scene[scene_id].size()));
      multi_storey += floors_of_scene[scene_id].size() > 1;
      instances_per_scene.push_back(static_cast<double>(instances_of_scene[scene_id].size()));
    }
    for (const GoatEpisode& episode : file.episodes) {
      scene_ids.insert(episode.scene_id);
      ++p.episodes;
      lengths.push_back(static_cast<double>(episode.tasks.size()));
      const std::vector<double>& floors = floors_of_scene[episode.scene_id];
      const int start_storey = storey_of(floors, episode.start.position_m.y());
      bool one_storey = true;
      for (size_t t = 0; t < episode.tasks.size(); ++t) {
        const Subtask& task = episode.tasks[t];
        ++p.subtasks;
        ++per_modality[task.modality];
        categories.insert(task.object_category);
        const std::vector<const GoalInstance*> accepted = accepted_instances(file, episode, t);
        const std::vector<Vec3f> points = view_point_positions(accepted);
        one_storey = one_storey && std::any_of(points.begin(), points.end(), [&](const Vec3f& v) {
                       return storey_of(floors, v.y()) == start_storey;
                     });
        if (t == 0) {
          double best = std::numeric_limits<double>::infinity();
          for (const Vec3f& v : points) best = std::min(best, static_cast<double>((v - episode.start.position_m).norm()));
          if (std::isfinite(best)) euclid.push_back(best);
          samples[episode.scene_id].starts.push_back(episode.start.position_m);
          samples[episode.scene_id].first_goals.push_back(points);
        }
        if (task.modality == Modality::object) continue;
        ++p.instance_subtasks;
        const auto same = file.goals.find(goal_key(episode.scene_id, task.object_category));
        distractors += same != file.goals.end() && same->second.size() >= 2;
        const GoalInstance& instance = *accepted.front();
        if (task.modality == Modality::description) {
          descriptions.insert(instance.lang_desc);
        } else {
          coverage.push_back(instance.image_goals.at(static_cast<size_t>(task.image_index)).frame_coverage);
        }
      }
      one_storey_episodes += one_storey;
    }
  }
  if (p.subtasks == 0) throw Error(cat(path, ": no subtask to compare"));
  size_t colour = 0, room = 0, left_right = 0, above_below = 0, near = 0, on = 0;
  for (const std::string& d : descriptions) {
    const std::string text = lower(d);
    words.push_back(static_cast<double>(word_count(text)));
    colour += says_any(text, kColourWords);
    room += says_any(text, kRoomWords);
    left_right += says_any(text, kLeftRight);
    above_below += says_any(text, kAboveBelow);
    near += says_any(text, kNear);
    on += says_any(text, kOn);
  }
  p.scenes = scene_ids.size();
  p.subtasks_per_episode = quartiles_of(lengths);
  for (Modality m : kModalities) p.modality_share[m] = share(per_modality[m], p.subtasks);
  p.categories = categories.size();
  p.goal_instances_per_scene = quartiles_of(instances_per_scene);
  p.distractor_share = share(distractors, p.instance_subtasks);
  p.description_words = quartiles_of(words);
  p.colour_share = share(colour, descriptions.size());
  p.room_share = share(room, descriptions.size());
  p.left_right_share = share(left_right, descriptions.size());
  p.above_below_share = share(above_below, descriptions.size());
  p.near_share = share(near, descriptions.size());
  p.on_share = share(on, descriptions.size());
  p.start_goal_euclidean_m = quartiles_of(euclid);
  p.storeys_per_scene = quartiles_of(storeys);
  p.multi_storey_scene_share = share(multi_storey, storeys.size());
  p.one_storey_episode_share = share(one_storey_episodes, p.episodes);
  p.image_frame_coverage = quartiles_of(coverage);
  p.view_points_per_instance = quartiles_of(view_points);
  if (!scenes_dir.empty()) measure_scenes(samples, scenes_dir, &p);
  return p;
}

nlohmann::json to_json(const SplitProfile& p) {
  nlohmann::json modality = nlohmann::json::object();
  for (const auto& [m, s] : p.modality_share) modality[std::string(to_string(m))] = s;
  nlohmann::json j = {{"path", p.path},
                      {"unmodelled_fields", p.unmodelled_fields},
                      {"scenes", p.scenes},
                      {"episodes", p.episodes},
                      {"subtasks", p.subtasks},
                      {"subtasks_per_episode", to_json(p.subtasks_per_episode)},
                      {"modality_share", modality},
                      {"categories", p.categories},
                      {"goal_instances_per_scene", to_json(p.goal_instances_per_scene)},
                      {"instance_subtasks", p.instance_subtasks},
                      {"distractor_share", p.distractor_share},
                      {"description_words", to_json(p.description_words)},
                      {"description_says",
                       {{"colour", p.colour_share},
                        {"room", p.room_share},
                        {"left_right", p.left_right_share},
                        {"above_below", p.above_below_share},
                        {"near", p.near_share},
                        {"on", p.on_share}}},
                      {"start_goal_euclidean_m", to_json(p.start_goal_euclidean_m)},
                      {"storeys_per_scene", to_json(p.storeys_per_scene)},
                      {"multi_storey_scene_share", p.multi_storey_scene_share},
                      {"one_storey_episode_share", p.one_storey_episode_share},
                      {"image_frame_coverage", to_json(p.image_frame_coverage)},
                      {"view_points_per_instance", to_json(p.view_points_per_instance)}};
  if (p.scenes_read) {
    j["scene_facts"] = {{"objects_per_scene", to_json(p.objects_per_scene)},
                        {"rooms_per_scene", to_json(p.rooms_per_scene)},
                        {"navigable_area_m2", to_json(p.navigable_area_m2)},
                        {"start_goal_geodesic_m", to_json(p.start_goal_geodesic_m)},
                        {"unreachable_first_goals", p.unreachable_first_goals}};
  }
  return j;
}

std::string compare_markdown(const SplitProfile& real, const SplitProfile& synth) {
  std::ostringstream out;
  out << "| quantity | " << real.path << " | " << synth.path << " |\n|---|---|---|\n";
  const auto row = [&](const std::string& name, const std::string& a, const std::string& b) {
    out << "| " << name << " | " << a << " | " << b << " |\n";
  };
  row("scenes / episodes / subtasks", cat(real.scenes, " / ", real.episodes, " / ", real.subtasks),
      cat(synth.scenes, " / ", synth.episodes, " / ", synth.subtasks));
  row("subtasks per episode, median (quartiles; range)", quartile_text(real.subtasks_per_episode, 1),
      quartile_text(synth.subtasks_per_episode, 1));
  for (Modality m : kModalities) {
    row(cat(to_string(m), " subtasks"), percent_text(real.modality_share.at(m)), percent_text(synth.modality_share.at(m)));
  }
  row("target categories", cat(real.categories), cat(synth.categories));
  row("goal instances per scene", quartile_text(real.goal_instances_per_scene, 1),
      quartile_text(synth.goal_instances_per_scene, 1));
  row("description and image subtasks with >= 2 same-category instances", percent_text(real.distractor_share),
      percent_text(synth.distractor_share));
  row("description words (distinct descriptions)", quartile_text(real.description_words, 1),
      quartile_text(synth.description_words, 1));
  row("descriptions with a colour word", percent_text(real.colour_share), percent_text(synth.colour_share));
  row("... a room word", percent_text(real.room_share), percent_text(synth.room_share));
  row("... left / right", percent_text(real.left_right_share), percent_text(synth.left_right_share));
  row("... above / below", percent_text(real.above_below_share), percent_text(synth.above_below_share));
  row("... near / next to / beside", percent_text(real.near_share), percent_text(synth.near_share));
  row("... on", percent_text(real.on_share), percent_text(synth.on_share));
  row("start to first goal, Euclidean (m)", quartile_text(real.start_goal_euclidean_m, 2),
      quartile_text(synth.start_goal_euclidean_m, 2));
  row("storeys per scene (starts and view points)", quartile_text(real.storeys_per_scene, 1),
      quartile_text(synth.storeys_per_scene, 1));
  row("scenes with several storeys", percent_text(real.multi_storey_scene_share),
      percent_text(synth.multi_storey_scene_share));
  row("episodes on their start's storey", percent_text(real.one_storey_episode_share),
      percent_text(synth.one_storey_episode_share));
  row("image goals: frame covered by the object", quartile_text(real.image_frame_coverage, 3),
      quartile_text(synth.image_frame_coverage, 3));
  row("view points per instance", quartile_text(real.view_points_per_instance, 1),
      quartile_text(synth.view_points_per_instance, 1));
  if (real.scenes_read || synth.scenes_read) {
    const auto scene_text = [](const SplitProfile& p, const Quartiles& q, int digits) {
      return p.scenes_read ? quartile_text(q, digits) : std::string("(no scenes)");
    };
    row("annotated objects per scene", scene_text(real, real.objects_per_scene, 0),
        scene_text(synth, synth.objects_per_scene, 0));
    row("rooms (regions) per scene", scene_text(real, real.rooms_per_scene, 0), scene_text(synth, synth.rooms_per_scene, 0));
    row("navigable area (m²)", scene_text(real, real.navigable_area_m2, 1), scene_text(synth, synth.navigable_area_m2, 1));
    row("start to first goal, geodesic (m)", scene_text(real, real.start_goal_geodesic_m, 2),
        scene_text(synth, synth.start_goal_geodesic_m, 2));
  }
  return out.str();
}

}  // namespace stegnav::dataset
