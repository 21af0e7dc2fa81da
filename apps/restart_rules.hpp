#pragma once
// What a restart may change (`msph run --restart DIR`): the rules shared by `msph run`, which
// refuses a checkpoint it may not continue, and `msph sweep`, which continues an unfinished point
// from its checkpoint when the rules allow it and runs it from t = 0 when not.
//
// A restart continues the same run, so the checkpoint's resolved scene (stored in it; in a folder
// whose checkpoint predates that, the scene.toml its run wrote) must be this one, value by value,
// with two exceptions:
// - keys that a later program version added: absent from the checkpoint's scene and filled in here
//   by their defaults (a new key's default keeps the behaviour of the version without it; README,
//   "Long runs across program versions");
// - the schedule keys (kScheduleKeys): when the run ends and how often it writes output, not what a
//   step computes (README, "Running on past the end time"). The end time may not lie before the
//   checkpoint's time.
#include <array>
#include <string>
#include <vector>

#include "core/output/checkpoint_file.hpp"
#include "core/scene.hpp"
#include "core/simulation.hpp"

namespace msph {

inline constexpr std::array<const char*, 4> kScheduleKeys = {"simulation.end_time", "output.snapshot_interval",
                                                             "output.series_interval", "output.checkpoint_interval"};

// A checkpoint written before checkpoints kept their scene (meta.scene) is matched with the
// folder's scene.toml, which a restart then replaces: the old one is kept under this name first.
inline constexpr const char* kCheckpointSceneFile = "scene_of_checkpoint.toml";

struct RestartChanges {
  std::vector<std::string> keys;      // added since the checkpoint's version, as "key = default"
  std::vector<std::string> schedule;  // schedule keys changed, as "key: old -> new"
  OutputReschedule reschedule;        // the output intervals among them
  bool from_folder_scene = false;     // matched with scene.toml, which the restart will replace
};

// The differences between `scene` (resolved, with its defaults filled in by the scene builder;
// hash scene_hash) and the scene of checkpoint `c` read from `path`. Throws a CheckpointError
// naming up to three keys for any difference the rules above refuse, and for an end time before
// the checkpoint's time. None when the hashes agree.
RestartChanges restart_changes(const Scene& scene, const CheckpointData& c, const std::string& path,
                               const std::string& scene_hash, double end_time);

// Whether the run folder `dir` holds a checkpoint that `msph run --restart dir` with this scene
// would continue (the same program version, and restart_changes accepts it); `why` says why not.
bool can_continue(const Scene& scene, double end_time, const std::string& dir, std::string* why);

}  // namespace msph
