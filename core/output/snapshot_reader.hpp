#pragma once
// Reads a snapshot that SnapshotWriter wrote back into memory, and into the particle state of a
// run built from the same scene, so that a finished run's measurements can be evaluated again at
// each of its snapshot times (`msph measure`, apps/commands.cpp).
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/output/snapshot_fields.hpp"
#include "core/particle_state.hpp"

namespace msph {

struct Snapshot {
  std::string path;
  double time = 0.0;
  long step = 0;
  std::size_t n = 0;                                  // particles (eroded ones are not in it)
  std::map<std::string, std::vector<double>> fields;  // every dataset as doubles, n x components row by row

  bool has(const std::string& name) const { return fields.count(name) != 0; }
  // The dataset `name`, checked to hold n x components values; throws std::runtime_error.
  const std::vector<double>& field(const std::string& name, int components) const;
};

// Reads every dataset and the time and step attributes of one snapshot file; throws
// std::runtime_error naming the file when it cannot.
Snapshot read_snapshot(const std::string& path);

// Makes `s`, a state built from the run's scene, hold the snapshot: its particles (matched by
// id; particles removed before the snapshot are dropped from s) in the snapshot's order, with
// every field the snapshot holds: positions, velocities, initial positions, mass, density,
// internal energy, pressure, sound speed, smoothing length, deviatoric stress and the material
// internal variables. The velocity gradient L, which snapshots do not hold, is left as it was.
// Throws std::runtime_error when the snapshot does not belong to this state (an id it lacks, a
// missing field).
template <int Dim>
void load_snapshot(ParticleState<Dim>& s, const Snapshot& snap) {
  const std::vector<double>& id = snap.field("id", 1);
  std::unordered_map<Index, std::size_t> where;
  where.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) where.emplace(s.id[i], i);
  std::vector<Index> order(snap.n);
  for (std::size_t k = 0; k < snap.n; ++k) {
    const auto it = where.find(static_cast<Index>(id[k]));
    if (it == where.end())
      throw std::runtime_error(snap.path + ": particle id " + std::to_string(static_cast<long long>(id[k])) +
                               " is not in the run's state, or appears twice (a snapshot of another scene?)");
    order[k] = static_cast<Index>(it->second);
    where.erase(it);
  }
  s.reorder(ParticleOrder(std::move(order), s.size()));
  auto vectors = [&](const std::string& name, std::vector<Vec<Dim>>& v) {
    const std::vector<double>& d = snap.field(name, 3);
    for (std::size_t i = 0; i < snap.n; ++i)
      for (int a = 0; a < Dim; ++a) v[i][a] = d[3 * i + a];
  };
  auto scalars = [&](const std::string& name, std::vector<double>& v) { v = snap.field(name, 1); };
  for_each_snapshot_field(s, vectors, scalars);
  const std::vector<double>& body = snap.field("body", 1);
  const std::vector<double>& material = snap.field("material", 1);
  for (std::size_t i = 0; i < snap.n; ++i) {
    s.body[i] = static_cast<std::uint16_t>(body[i]);
    s.material[i] = static_cast<std::uint16_t>(material[i]);
  }
  if (s.has_stress()) {
    const std::vector<double>& S = snap.field("deviatoric_stress", 9);
    for (std::size_t i = 0; i < snap.n; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) s.S[i](a, b) = S[9 * i + 3 * a + b];
  }
  for (auto& [name, f] : s.internal) scalars(name, f);
}

}  // namespace msph
