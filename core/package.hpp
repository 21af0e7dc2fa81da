#pragma once
// A physics package (after Spheral's Physics): one piece of the model that states what it does
// at each stage of a time step. The integrator loops over the packages of a run in order:
//
//   prepare(state, t)          refresh what later packages read (neighbours, pressure, ...)
//   evaluate(state, t, rates)  add this package's contribution to the time derivatives
//   finish_stage(state, t, dt, kick_only)  pointwise corrections after the fields were advanced
//                              (return map, damage, prescribed velocities); kick_only says that
//                              only v and e changed (a leapfrog kick)
//   vote_dt(state)             the largest stable step this package allows, and who set it
//
// A package never knows which integrator or which other packages run.
#include <limits>
#include <string>
#include <vector>

#include "core/output/checkpoint_file.hpp"
#include "core/particle_state.hpp"

namespace msph {

struct TimeStepVote {
  double dt = std::numeric_limits<double>::infinity();
  long particle = -1;       // particle id (ParticleState::id) that set it, -1 if none
  std::string reason;       // e.g. "CFL h/(c+|v|)"
};

template <int Dim>
class Package {
 public:
  virtual ~Package() = default;
  virtual std::string name() const = 0;
  virtual void prepare(ParticleState<Dim>& /*state*/, double /*t*/) {}
  virtual void evaluate(ParticleState<Dim>& /*state*/, double /*t*/, Rates<Dim>& /*rates*/) {}
  virtual void finish_stage(ParticleState<Dim>& /*state*/, double /*t*/, double /*dt*/, bool /*kick_only*/) {}
  virtual TimeStepVote vote_dt(const ParticleState<Dim>& /*state*/) const { return {}; }
  // Called when the particle order changes (see ParticleState::reorder).
  virtual void on_reorder(const ParticleOrder& /*order*/) {}

  // Extra series.csv columns of this package (names once, values at each series row).
  virtual void series_header(std::vector<std::string>& /*names*/) const {}
  virtual void series_values(std::vector<double>& /*values*/) const {}

  // Checkpoints: what this package keeps from one step to the next beyond the particle state,
  // saved under `prefix` and restored before a restarted run continues (nothing by default).
  virtual void save(CheckpointData& /*c*/, const std::string& /*prefix*/) const {}
  virtual void restore(const CheckpointData& /*c*/, const std::string& /*prefix*/) {}

  // Guarded runs: the number of particles whose derivative correction fell back below the level
  // they asked for at the last evaluation, and in `example` the index of one of them; -1 for a
  // package without a correction (everything but MSPH).
  virtual long correction_fallbacks(std::size_t& /*example*/) const { return -1; }

  // Wall time spent in this package's prepare/evaluate/finish_stage (kept by the integrator).
  double seconds = 0.0;
};

}  // namespace msph
