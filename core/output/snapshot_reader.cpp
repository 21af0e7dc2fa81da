#include "core/output/snapshot_reader.hpp"

#include <fmt/format.h>
#include <hdf5.h>

#include "core/output/hdf5_handle.hpp"

namespace msph {

const std::vector<double>& Snapshot::field(const std::string& name, int components) const {
  const auto it = fields.find(name);
  if (it == fields.end()) throw std::runtime_error(fmt::format("{}: no dataset '{}'", path, name));
  if (it->second.size() != n * static_cast<std::size_t>(components))
    throw std::runtime_error(fmt::format("{}: dataset '{}' holds {} values, expected {} x {}", path, name,
                                         it->second.size(), n, components));
  return it->second;
}

Snapshot read_snapshot(const std::string& path) {
  using hdf5::Handle;
  hdf5::Quiet quiet;
  const std::string bad = fmt::format("snapshot {} is unreadable", path);
  Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw std::runtime_error(bad + ": HDF5 cannot open it");
  Snapshot snap;
  snap.path = path;
  for (const char* name : {"time", "step"}) {
    double v = 0.0;
    Handle a{H5Aopen(file.id, name, H5P_DEFAULT), H5Aclose};
    if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) throw std::runtime_error(fmt::format("{}: no attribute '{}'", bad, name));
    if (name[0] == 't') snap.time = v;
    else snap.step = static_cast<long>(v);
  }
  std::vector<std::string> names;
  if (H5Literate(file.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, hdf5::collect_name, &names) < 0)
    throw std::runtime_error(bad + ": cannot list its datasets");
  for (const std::string& name : names) {
    Handle ds{H5Dopen2(file.id, name.c_str(), H5P_DEFAULT), H5Dclose};
    Handle sp{ds.id >= 0 ? H5Dget_space(ds.id) : -1, H5Sclose};
    if (ds.id < 0 || sp.id < 0) throw std::runtime_error(fmt::format("{}: cannot open dataset '{}'", bad, name));
    hsize_t dims[2] = {0, 1};
    const int rank = H5Sget_simple_extent_ndims(sp.id);
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(sp.id, dims, nullptr) < 0)
      throw std::runtime_error(fmt::format("{}: dataset '{}' is not a list of rows", bad, name));
    if (name == "position") snap.n = dims[0];
    std::vector<double>& v = snap.fields[name];
    v.resize(dims[0] * (rank == 2 ? dims[1] : 1));
    if (!v.empty() && H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      throw std::runtime_error(fmt::format("{}: cannot read dataset '{}'", bad, name));
  }
  if (!snap.has("position")) throw std::runtime_error(bad + ": it has no 'position' dataset");
  return snap;
}

}  // namespace msph
