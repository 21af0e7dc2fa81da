#pragma once
// A measurement a scene asks for: sampled after every step, reported into summary.json.
#include <string>

#include "core/output/checkpoint_file.hpp"
#include "core/output/json_writer.hpp"
#include "core/particle_state.hpp"

namespace msph {

template <int Dim>
class Measurement {
 public:
  virtual ~Measurement() = default;
  virtual std::string name() const = 0;
  virtual void sample(const ParticleState<Dim>& s, double t) = 0;
  // True when the figures come from a history sampled after every step (a probe's peaks,
  // periods, arrival times), which the snapshots of a finished run cannot rebuild (`msph
  // measure` skips it); false when they are figures of the state at the time of the report.
  virtual bool needs_every_step() const { return false; }
  virtual void on_reorder(const ParticleState<Dim>& /*s*/) {}
  // Adds the measured figures to the summary (flat keys such as wave_speed_m_s).
  virtual void report(JsonObject& summary) const = 0;
  // Extra result files in the run's output folder (e.g. a profile as CSV), written with the
  // summary at the end of a completed run; none by default.
  virtual void write_files(const std::string& /*out_dir*/) const {}
  // Checkpoints: what the measurement has accumulated (maxima, histories, arrival times),
  // saved under `prefix` and restored before a restarted run continues, with s the restored
  // state (on_reorder(s) follows, so particle indices need not be saved); nothing by default.
  virtual void save(CheckpointData& /*c*/, const std::string& /*prefix*/) const {}
  virtual void restore(const CheckpointData& /*c*/, const std::string& /*prefix*/, const ParticleState<Dim>& /*s*/) {}
};

// Index of the particle whose initial position is nearest to x0 (ties: lowest id).
template <int Dim>
std::size_t nearest_initial(const ParticleState<Dim>& s, const Vec<Dim>& x0) {
  std::size_t best = 0;
  double d2 = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d = (s.x0[i] - x0).squaredNorm();
    if (d < d2 || (d == d2 && s.id[i] < s.id[best])) {
      d2 = d;
      best = i;
    }
  }
  return best;
}

// Current index of the particle with a given id.
template <int Dim>
std::size_t index_of_id(const ParticleState<Dim>& s, Index id) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.id[i] == id) return i;
  return s.size();
}

}  // namespace msph
