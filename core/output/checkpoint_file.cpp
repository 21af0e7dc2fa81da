#include "core/output/checkpoint_file.hpp"

#include <cstring>
#include <stdexcept>
#include <filesystem>

#include <fmt/format.h>
#include <hdf5.h>

#include "core/output/atomic_file.hpp"
#include "core/output/hdf5_handle.hpp"

namespace msph {

namespace {

constexpr const char* kChecksumAttribute = "checksum_fnv1a64";

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      h ^= c[k];
      h *= 1099511628211ull;
    }
  }
};

using hdf5::Handle;
using hdf5::collect_name;

}  // namespace

void CheckpointData::put(const std::string& name, const double* data, std::size_t n) {
  Entry e;
  e.type = f64;
  e.d.assign(data, data + n);
  entries_[name] = std::move(e);
}

void CheckpointData::put_view(const std::string& name, const double* data, std::size_t n) {
  Entry e;
  e.type = f64;
  e.view = n > 0 ? data : nullptr;
  e.view_n = n;
  entries_[name] = std::move(e);
}

void CheckpointData::put_integers(const std::string& name, std::vector<std::int64_t> v) {
  Entry e;
  e.type = i64;
  e.i = std::move(v);
  entries_[name] = std::move(e);
}

void CheckpointData::put_text(const std::string& name, const std::string& text) {
  Entry e;
  e.type = text_bytes;
  e.s = text;
  entries_[name] = std::move(e);
}

const CheckpointData::Entry& CheckpointData::entry(const std::string& name, Type type) const {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw CheckpointError(fmt::format("the checkpoint has no entry '{}'", name));
  if (it->second.type != type) throw CheckpointError(fmt::format("checkpoint entry '{}' has the wrong type", name));
  return it->second;
}

const std::vector<double>& CheckpointData::doubles(const std::string& name) const {
  const Entry& e = entry(name, f64);
  if (e.view_n > 0) throw std::logic_error("checkpoint entry '" + name + "' is a write-only view (put_view)");
  return e.d;
}

const std::vector<double>& CheckpointData::doubles(const std::string& name, std::size_t n) const {
  const auto& d = doubles(name);
  if (d.size() != n)
    throw CheckpointError(fmt::format("checkpoint entry '{}' holds {} values, expected {}", name, d.size(), n));
  return d;
}

const std::vector<std::int64_t>& CheckpointData::integers(const std::string& name) const {
  return entry(name, i64).i;
}

std::int64_t CheckpointData::integer(const std::string& name) const {
  const auto& v = integers(name);
  if (v.size() != 1) throw CheckpointError(fmt::format("checkpoint entry '{}' is not one integer", name));
  return v[0];
}

std::string CheckpointData::text(const std::string& name) const { return entry(name, text_bytes).s; }

void CheckpointData::get(const std::string& name, double* data, std::size_t n) const {
  const auto& d = doubles(name, n);
  std::copy(d.begin(), d.end(), data);
}

std::uint64_t CheckpointData::checksum() const {
  Fnv1a f;
  for (const auto& [name, e] : entries_) {
    f.add(name.data(), name.size() + 1);  // with the terminating zero
    f.add(&e.type, 1);
    const std::uint64_t n = e.type == f64 ? e.view_n + e.d.size() : e.type == i64 ? e.i.size() : e.s.size();
    f.add(&n, sizeof n);
    if (e.type == f64) f.add(e.view_n ? e.view : e.d.data(), n * sizeof(double));
    else if (e.type == i64) f.add(e.i.data(), e.i.size() * sizeof(std::int64_t));
    else f.add(e.s.data(), e.s.size());
  }
  return f.h;
}

void CheckpointData::write(const std::string& path) const {
  const std::string tmp = temporary_name(path);
  {
    hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) throw std::runtime_error("cannot create checkpoint " + tmp);
    Handle fh{file, H5Fclose};
    for (const auto& [name, e] : entries_) {
      if (name.find('/') != std::string::npos) throw std::logic_error("checkpoint entry names hold no '/': " + name);
      const hsize_t n = e.type == f64 ? e.view_n + e.d.size() : e.type == i64 ? e.i.size() : e.s.size();
      const hid_t file_type = e.type == f64 ? H5T_IEEE_F64LE : e.type == i64 ? H5T_STD_I64LE : H5T_STD_U8LE;
      const hid_t mem_type = e.type == f64 ? H5T_NATIVE_DOUBLE : e.type == i64 ? H5T_NATIVE_INT64 : H5T_NATIVE_UCHAR;
      const void* data = e.type == f64 ? static_cast<const void*>(e.view_n ? e.view : e.d.data())
                         : e.type == i64 ? static_cast<const void*>(e.i.data())
                                         : static_cast<const void*>(e.s.data());
      Handle sp{H5Screate_simple(1, &n, nullptr), H5Sclose};
      Handle ds{H5Dcreate2(file, name.c_str(), file_type, sp.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
      if (ds.id < 0) throw std::runtime_error("cannot create checkpoint dataset " + name);
      if (n > 0 && H5Dwrite(ds.id, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        throw std::runtime_error("cannot write checkpoint dataset " + name);
    }
    const std::uint64_t sum = checksum();
    Handle sp{H5Screate(H5S_SCALAR), H5Sclose};
    Handle a{H5Acreate2(file, kChecksumAttribute, H5T_STD_U64LE, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    if (a.id < 0 || H5Awrite(a.id, H5T_NATIVE_UINT64, &sum) < 0)
      throw std::runtime_error("cannot write the checkpoint checksum");
    if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("cannot flush checkpoint " + tmp);
  }
  commit_temporary(path);
}

CheckpointData CheckpointData::read(const std::string& path) {
  if (!std::filesystem::exists(path)) throw CheckpointError(fmt::format("no checkpoint {}", path));
  hdf5::Quiet quiet;
  const std::string bad = fmt::format("checkpoint {} is unreadable (truncated or corrupted)", path);
  Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw CheckpointError(bad + ": HDF5 cannot open it");
  std::uint64_t stored = 0;
  {
    if (H5Aexists(file.id, kChecksumAttribute) <= 0) throw CheckpointError(bad + ": it has no checksum");
    Handle a{H5Aopen(file.id, kChecksumAttribute, H5P_DEFAULT), H5Aclose};
    if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_UINT64, &stored) < 0) throw CheckpointError(bad + ": cannot read its checksum");
  }
  std::vector<std::string> names;
  if (H5Literate(file.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names) < 0)
    throw CheckpointError(bad + ": cannot list its datasets");
  CheckpointData c;
  for (const std::string& name : names) {
    Handle ds{H5Dopen2(file.id, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (ds.id < 0) throw CheckpointError(fmt::format("{}: cannot open dataset {}", bad, name));
    Handle type{H5Dget_type(ds.id), H5Tclose};
    Handle sp{H5Dget_space(ds.id), H5Sclose};
    const hssize_t n = H5Sget_simple_extent_npoints(sp.id);
    if (type.id < 0 || sp.id < 0 || n < 0) throw CheckpointError(fmt::format("{}: dataset {}", bad, name));
    const H5T_class_t cls = H5Tget_class(type.id);
    const std::size_t size = H5Tget_size(type.id);
    Entry e;
    herr_t st = 0;
    if (cls == H5T_FLOAT && size == 8) {
      e.type = f64;
      e.d.resize(n);
      if (n) st = H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.d.data());
    } else if (cls == H5T_INTEGER && size == 8) {
      e.type = i64;
      e.i.resize(n);
      if (n) st = H5Dread(ds.id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.i.data());
    } else if (cls == H5T_INTEGER && size == 1) {
      e.type = text_bytes;
      e.s.resize(n);
      if (n) st = H5Dread(ds.id, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, e.s.data());
    } else {
      throw CheckpointError(fmt::format("{}: dataset {} has an unknown type", bad, name));
    }
    if (st < 0) throw CheckpointError(fmt::format("{}: cannot read dataset {}", bad, name));
    c.entries_[name] = std::move(e);
  }
  if (c.checksum() != stored)
    throw CheckpointError(fmt::format("checkpoint {} is corrupted: its data do not match the stored checksum "
                                      "(FNV-1a {:016x}, computed {:016x})", path, stored, c.checksum()));
  return c;
}

}  // namespace msph
