#pragma once
// Small helpers for reading HDF5 files (checkpoints, snapshots): a handle closed on scope exit,
// HDF5's own error printing silenced while a file is read (failures become our exceptions), and
// the names of a group's members.
#include <string>
#include <vector>

#include <hdf5.h>

namespace msph::hdf5 {

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

struct Quiet {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  Quiet() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Quiet() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

// H5Literate callback: appends each member's name to the std::vector<std::string> at `out`.
inline herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

}  // namespace msph::hdf5
