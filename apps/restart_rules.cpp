#include "apps/restart_rules.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace msph {

namespace {

std::string read_text_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool is_schedule_key(const std::string& key) {
  return std::find(kScheduleKeys.begin(), kScheduleKeys.end(), key) != kScheduleKeys.end();
}

}  // namespace

RestartChanges restart_changes(const Scene& scene, const CheckpointData& c, const std::string& path,
                               const std::string& scene_hash, double end_time) {
  namespace fs = std::filesystem;
  const double t_checkpoint = c.number("run.t");
  if (end_time < t_checkpoint)
    throw CheckpointError(fmt::format("checkpoint {} is at t = {:.6e} s; simulation.end_time = {:.6e} s is before it", path,
                                      t_checkpoint, end_time));
  const std::string hash = c.text("meta.scene_hash");
  if (hash == scene_hash) return {};
  auto refuse = [&](const std::string& what) {
    throw CheckpointError(fmt::format("checkpoint {} is from a different scene (resolved-scene hash {}, this scene's {}{}): "
                                      "restart with the same scene file and --set options (only simulation.end_time and "
                                      "the output intervals may change)",
                                      path, hash, scene_hash, what));
  };
  RestartChanges result;
  std::string earlier;
  std::string earlier_name = path + ":meta.scene";
  if (c.has("meta.scene")) {
    earlier = c.text("meta.scene");
    // the stored scene must be the one that wrote the checkpoint
    if (Scene::resolved_hash_of(earlier, earlier_name) != hash)
      refuse(fmt::format("; {} does not hash to the checkpoint's scene", earlier_name));
  } else {  // a checkpoint from before meta.scene: the folder's scene file that hashes to it
    const fs::path dir = fs::path(path).parent_path();
    for (const fs::path& p : {dir / "scene.toml", dir / kCheckpointSceneFile}) {
      std::error_code ec;
      if (!fs::exists(p, ec)) continue;
      const std::string text = read_text_file(p);
      if (Scene::resolved_hash_of(text, p.string()) != hash) continue;
      earlier = text;
      earlier_name = p.string();
      result.from_folder_scene = p.filename() == "scene.toml";
      break;
    }
    if (earlier.empty()) refuse(fmt::format("; no scene file in {} hashes to it", dir.string()));
  }
  std::vector<std::string> other;
  for (const auto& k : scene.changes_since(earlier, earlier_name)) {
    if (k.earlier && k.now && is_schedule_key(k.key)) {
      result.schedule.push_back(fmt::format("{}: {} -> {}", k.key, *k.earlier, *k.now));
      result.reschedule.snapshot |= k.key == "output.snapshot_interval";
      result.reschedule.series |= k.key == "output.series_interval";
      result.reschedule.checkpoint |= k.key == "output.checkpoint_interval";
    } else if (!k.earlier && k.defaulted_now) {
      result.keys.push_back(k.key + " = " + *k.now);
    } else {
      other.push_back(fmt::format("{}: {} there, {} here", k.key, k.earlier.value_or("absent"), k.now.value_or("absent")));
    }
  }
  if (other.empty() && result.keys.empty() && result.schedule.empty()) other.push_back("no value differs, yet the hashes do");
  if (!other.empty()) {
    std::string list;
    for (std::size_t i = 0; i < std::min<std::size_t>(3, other.size()); ++i) list += (i ? "; " : "") + other[i];
    if (other.size() > 3) list += fmt::format("; and {} more", other.size() - 3);
    refuse("; " + list);
  }
  return result;
}

bool can_continue(const Scene& scene, double end_time, const std::string& dir, std::string* why) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(dir) / "checkpoint.h5").string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    if (why) *why = "no checkpoint";
    return false;
  }
  try {
    const CheckpointData c = CheckpointData::read(path);
    if (c.text("meta.version") != MSPH_VERSION) throw CheckpointError("written by msph " + c.text("meta.version"));
    restart_changes(scene, c, path, scene.resolved_hash(), end_time);
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
}

}  // namespace msph
