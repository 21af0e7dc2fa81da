#include "core/output/snapshot_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <hdf5.h>

#include "core/output/atomic_file.hpp"
#include "core/output/snapshot_fields.hpp"

namespace msph {

namespace {

// An HDF5 snapshot written straight to PATH.tmp (renamed to PATH by commit()) after a check that
// the file system has room for it. A write that fails anyway (a quota, another process filling
// the disk) is an OutputError like any other: the temporary is removed, and msph's main() turns
// off HDF5's exit clean-up, which crashed after such a failed close (tests/bad_input:
// disk_full_during_run stops at the check, disk_full_inside_hdf5 inside HDF5). Until session 7
// the file was built in memory by the core driver and its image copied out, which held the
// snapshot twice at the peak: 489 bytes per particle at distribution 1, a third of the run's
// peak memory (bench/README.md, memory_per_particle.sh).
class H5File {
 public:
  H5File(const std::string& path, std::uintmax_t data_bytes, std::size_t datasets) : path_(path), tmp_(temporary_name(path)) {
    namespace fs = std::filesystem;
    // HDF5's superblock, root group and one object header per dataset: a few hundred bytes each
    const std::uintmax_t need = data_bytes + 4096 * (datasets + 16);
    // (MSPH_TEST_SKIP_ROOM_CHECK set: no check, so that tests/bad_input can fill a disk while
    // HDF5 writes and see that failure reported too.)
    std::error_code ec;
    const fs::space_info room = fs::space(fs::path(path).parent_path(), ec);
    if (!ec && room.available < need && !std::getenv("MSPH_TEST_SKIP_ROOM_CHECK"))
      throw OutputError(fmt::format("cannot write {} ({}: it needs {:.1f} MiB, the file system has {:.1f} MiB free)", tmp_,
                                    std::strerror(ENOSPC), need / 1048576.0, room.available / 1048576.0));
    id_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0) throw OutputError("cannot create HDF5 file " + tmp_);
  }
  ~H5File() {
    if (id_ >= 0) {  // not committed: an error on the way
      H5Fclose(id_);
      std::remove(tmp_.c_str());
    }
  }
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  // Closes the file and renames PATH.tmp to PATH.
  void commit() {
    const herr_t st = H5Fclose(id_);
    id_ = -1;
    if (st < 0) {
      std::remove(tmp_.c_str());
      throw OutputError("cannot close HDF5 file " + tmp_);
    }
    commit_temporary(path_);
  }
  hid_t id() const { return id_; }

  void dataset(const std::string& name, const double* data, std::size_t n, int comps) {
    write(name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, n, comps);
  }
  void dataset(const std::string& name, const std::int32_t* data, std::size_t n) {
    write(name, H5T_NATIVE_INT32, H5T_STD_I32LE, data, n, 1);
  }
  // An n x comps dataset of doubles whose row i fill(i, row) writes, in blocks of rows, so that a
  // field stored otherwise in memory (Vec<2> padded to 3 components, S column-major) needs no
  // copy of the whole field.
  template <class Fill>
  void rows(const std::string& name, std::size_t n, int comps, Fill&& fill) {
    constexpr std::size_t block = 4096;
    hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(comps)};
    hid_t sp = H5Screate_simple(2, dims, nullptr);
    hid_t ds = H5Dcreate2(id_, name.c_str(), H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (ds < 0) {
      H5Sclose(sp);
      throw OutputError("cannot create dataset " + name + " in " + path_);
    }
    std::vector<double> buf(std::min(n, block) * static_cast<std::size_t>(comps));
    herr_t st = 0;
    for (std::size_t i0 = 0; i0 < n && st >= 0; i0 += block) {
      const std::size_t m = std::min(block, n - i0);
      for (std::size_t i = 0; i < m; ++i) fill(i0 + i, buf.data() + i * static_cast<std::size_t>(comps));
      const hsize_t start[2] = {static_cast<hsize_t>(i0), 0}, count[2] = {static_cast<hsize_t>(m), static_cast<hsize_t>(comps)};
      hid_t mem = H5Screate_simple(2, count, nullptr);
      st = H5Sselect_hyperslab(sp, H5S_SELECT_SET, start, nullptr, count, nullptr);
      if (st >= 0) st = H5Dwrite(ds, H5T_NATIVE_DOUBLE, mem, sp, H5P_DEFAULT, buf.data());
      H5Sclose(mem);
    }
    H5Dclose(ds);
    H5Sclose(sp);
    if (st < 0) throw OutputError("cannot write dataset " + name + " to " + path_);
  }
  void attribute(const std::string& name, double v) {
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(id_, name.c_str(), H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = a < 0 ? -1 : H5Awrite(a, H5T_NATIVE_DOUBLE, &v);
    if (a >= 0) H5Aclose(a);
    H5Sclose(sp);
    if (st < 0) throw OutputError("cannot write attribute " + name + " to " + path_);
  }

 private:
  void write(const std::string& name, hid_t mem, hid_t file_type, const void* data, std::size_t n,
             int comps) {
    hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(comps)};
    hid_t sp = H5Screate_simple(comps == 1 ? 1 : 2, dims, nullptr);
    hid_t ds = H5Dcreate2(id_, name.c_str(), file_type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (ds < 0) {
      H5Sclose(sp);
      throw OutputError("cannot create dataset " + name + " in " + path_);
    }
    herr_t st = H5Dwrite(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(ds);
    H5Sclose(sp);
    if (st < 0) throw OutputError("cannot write dataset " + name + " to " + path_);
  }
  std::string path_, tmp_;
  hid_t id_ = -1;
};

template <class T>
std::vector<std::int32_t> as_int32(const std::vector<T>& v) {
  return std::vector<std::int32_t>(v.begin(), v.end());
}

}  // namespace

SnapshotWriter::SnapshotWriter(std::string out_dir) : dir_(std::move(out_dir)) {
  // failures are reported by the exceptions below, not by HDF5 printing its error stack to stderr
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const auto dir = std::filesystem::path(dir_) / "snapshots";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create the folder " + dir.string() + " (" + ec.message() + ")");
}

template <int Dim>
void SnapshotWriter::write(const ParticleState<Dim>& s, double t, long step) {
  entries_.push_back(write_file(s, t, step, fmt::format("snapshots/snap_{:06d}.h5", entries_.size())));
  write_index();
}

template <int Dim>
void SnapshotWriter::write_failed_state(const ParticleState<Dim>& s, double t, long step) {
  const std::vector<Entry> one{write_file(s, t, step, "failed_state.h5")};
  write_file_atomically((std::filesystem::path(dir_) / "failed_state.xdmf").string(), index_text(one));
}

std::string SnapshotWriter::serialise() const {
  std::string o;
  for (const Entry& e : entries_) {
    o += fmt::format("{} {:a} {}", e.file, e.time, e.n);
    for (const Field& f : e.fields) o += fmt::format(" {}:{}:{}", f.name, f.components, f.integer ? 1 : 0);
    o += "\n";
  }
  return o;
}

void SnapshotWriter::restore(const std::string& text) {
  entries_.clear();
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    Entry e;
    std::string time;
    if (!(ls >> e.file >> time >> e.n)) throw std::runtime_error("bad snapshot index line: " + line);
    e.time = std::strtod(time.c_str(), nullptr);
    for (std::string f; ls >> f;) {
      const auto a = f.find(':'), b = f.rfind(':');
      if (a == std::string::npos || a == b) throw std::runtime_error("bad snapshot field: " + f);
      e.fields.push_back({f.substr(0, a), std::stoi(f.substr(a + 1, b - a - 1)), f.substr(b + 1) == "1"});
    }
    entries_.push_back(std::move(e));
  }
  // snapshots written after the checkpoint by the run that was stopped are not part of this one
  namespace fs = std::filesystem;
  for (std::size_t k = entries_.size();; ++k) {
    const fs::path p = fs::path(dir_) / fmt::format("snapshots/snap_{:06d}.h5", k);
    if (!fs::exists(p)) break;
    fs::remove(p);
  }
  write_index();
}

template <int Dim>
SnapshotWriter::Entry SnapshotWriter::write_file(const ParticleState<Dim>& s, double t, long step,
                                                 const std::string& file) {
  Entry e;
  e.file = file;
  e.time = t;
  e.n = s.size();
  const std::string path = (std::filesystem::path(dir_) / e.file).string();
  const std::size_t n = s.size();
  {
    // 3 vectors padded to 3, 6 scalars, 4 integer fields, S (9), the internal fields
    const std::size_t doubles = 9 + 6 + (s.has_stress() ? 9 : 0) + s.internal.size();
    H5File f(path, n * (doubles * sizeof(double) + 4 * sizeof(std::int32_t)), 14 + s.internal.size());
    f.attribute("time", t);
    f.attribute("step", static_cast<double>(step));
    auto vec = [&](const std::string& name, const std::vector<Vec<Dim>>& v) {  // padded to 3 components
      f.rows(name, n, 3, [&](std::size_t i, double* row) {
        for (int a = 0; a < 3; ++a) row[a] = a < Dim ? v[i][a] : 0.0;
      });
      e.fields.push_back({name, 3, false});
    };
    auto scalar = [&](const std::string& name, const std::vector<double>& v) {
      f.dataset(name, v.data(), n, 1);
      e.fields.push_back({name, 1, false});
    };
    auto integer = [&](const std::string& name, const std::vector<std::int32_t>& v) {
      f.dataset(name, v.data(), n);
      e.fields.push_back({name, 1, true});
    };
    for_each_snapshot_field(s, vec, scalar);
    integer("body", as_int32(s.body));
    integer("material", as_int32(s.material));
    integer("id", as_int32(s.id));
    {  // vertex connectivity 0..n-1: ParaView builds one vertex cell per particle from it
      std::vector<std::int32_t> conn(n);
      for (std::size_t i = 0; i < n; ++i) conn[i] = static_cast<std::int32_t>(i);
      f.dataset("vertices", conn.data(), n);
    }
    if (s.has_stress()) {  // S(a, b) at 3 a + b
      f.rows("deviatoric_stress", n, 9, [&](std::size_t i, double* row) {
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) row[3 * a + b] = s.S[i](a, b);
      });
      e.fields.push_back({"deviatoric_stress", 9, false});
    }
    for (const auto& [name, v] : s.internal) scalar(name, v);
    f.commit();
  }
  return e;
}

void SnapshotWriter::write_index() const {
  write_file_atomically((std::filesystem::path(dir_) / "snapshots.xdmf").string(), index_text(entries_));
}

std::string SnapshotWriter::index_text(const std::vector<Entry>& entries) {
  std::string x = "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  x += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n <Domain>\n";
  x += "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Entry& e = entries[k];
    auto item = [&](const Field& f) {
      const std::string dims = f.components == 1 ? fmt::format("{}", e.n) : fmt::format("{} {}", e.n, f.components);
      return fmt::format(
          "<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}:/{}</DataItem>",
          dims, f.integer ? "Int" : "Float", f.integer ? 4 : 8, e.file, f.name);
    };
    x += fmt::format("   <Grid Name=\"step_{}\" GridType=\"Uniform\">\n", k);
    x += fmt::format("    <Time Value=\"{:.17g}\"/>\n", e.time);
    x += fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">\n"
                     "     <DataItem Dimensions=\"{}\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">{}:/vertices</DataItem>\n"
                     "    </Topology>\n", e.n, e.n, e.file);
    for (const Field& f : e.fields) {
      if (f.name == "position") {
        x += "    <Geometry GeometryType=\"XYZ\">\n     " + item(f) + "\n    </Geometry>\n";
      }
    }
    for (const Field& f : e.fields) {
      if (f.name == "position") continue;
      const char* type = f.components == 1 ? "Scalar" : f.components == 3 ? "Vector" : "Tensor";
      x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n     {}\n    </Attribute>\n",
                       f.name, type, item(f));
    }
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x;
}

template void SnapshotWriter::write<1>(const ParticleState<1>&, double, long);
template void SnapshotWriter::write<2>(const ParticleState<2>&, double, long);
template void SnapshotWriter::write<3>(const ParticleState<3>&, double, long);
template void SnapshotWriter::write_failed_state<1>(const ParticleState<1>&, double, long);
template void SnapshotWriter::write_failed_state<2>(const ParticleState<2>&, double, long);
template void SnapshotWriter::write_failed_state<3>(const ParticleState<3>&, double, long);

}  // namespace msph
