#pragma once
// The floating-point fields of a particle state that a snapshot holds, by dataset name: one list
// for SnapshotWriter and load_snapshot (snapshot_reader.hpp), so that what is written is what is
// read back. `vectors(name, field)` gets the fields of Vec<Dim> (stored padded to 3 components),
// `scalars(name, field)` the fields of doubles; `state` may be const (writing) or not (reading).
// The integer fields (body, material, id), the deviatoric stress and the material internal
// variables follow these in the file; each side handles them itself.

namespace msph {

template <class State, class Vectors, class Scalars>
void for_each_snapshot_field(State& state, Vectors&& vectors, Scalars&& scalars) {
  vectors("position", state.x);
  vectors("velocity", state.v);
  vectors("initial_position", state.x0);
  scalars("mass", state.m);
  scalars("density", state.rho);
  scalars("internal_energy", state.e);
  scalars("pressure", state.p);
  scalars("sound_speed", state.cs);
  scalars("smoothing_length", state.h);
}

}  // namespace msph
