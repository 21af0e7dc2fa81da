#pragma once
// A checkpoint: named arrays (doubles, 64-bit integers, text) that together hold everything a
// run needs to continue bit-identically (core/simulation.hpp saves them; packages, the
// integrator and the measurements add their own under a prefix). Written as one HDF5 file, one
// dataset per entry, with the FNV-1a 64-bit hash of all entries (name, type, length and bytes,
// in name order) in the root attribute "checksum_fnv1a64"; written to NAME.tmp and renamed, so a
// crash while writing leaves the previous checkpoint intact. Reading verifies the checksum and
// refuses (CheckpointError) a file that HDF5 cannot open or read, or whose data do not match it.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace msph {

// A checkpoint that cannot be used: missing, unreadable, corrupted, or from another scene or
// version. The front end reports it as bad input (exit status 2).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointData {
 public:
  void put(const std::string& name, const double* data, std::size_t n);
  void put(const std::string& name, const std::vector<double>& v) { put(name, v.data(), v.size()); }
  void put(const std::string& name, double v) { put(name, &v, 1); }
  void put_integers(const std::string& name, std::vector<std::int64_t> v);
  template <class I>
  void put_integers(const std::string& name, const std::vector<I>& v) {
    put_integers(name, std::vector<std::int64_t>(v.begin(), v.end()));
  }
  void put_integer(const std::string& name, std::int64_t v) { put_integers(name, std::vector<std::int64_t>{v}); }
  void put_text(const std::string& name, const std::string& text);
  // A write-only entry of n doubles at data, not copied: the caller keeps them alive and
  // unchanged until write() (the particle state's arrays: a copy of them was a third of a
  // checkpointed run's peak memory, about 320 bytes per particle in 2D). Read accessors refuse it.
  void put_view(const std::string& name, const double* data, std::size_t n);

  bool has(const std::string& name) const { return entries_.count(name) > 0; }
  void erase(const std::string& name) { entries_.erase(name); }
  // Accessors throw CheckpointError when the entry is missing, of another type or (sized
  // forms) of another length.
  const std::vector<double>& doubles(const std::string& name) const;
  const std::vector<double>& doubles(const std::string& name, std::size_t n) const;
  double number(const std::string& name) const { return doubles(name, 1)[0]; }
  const std::vector<std::int64_t>& integers(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  std::string text(const std::string& name) const;
  // Copies doubles(name, n) into data.
  void get(const std::string& name, double* data, std::size_t n) const;

  std::uint64_t checksum() const;

  void write(const std::string& path) const;  // atomically (NAME.tmp, renamed)
  static CheckpointData read(const std::string& path);

 private:
  enum Type : std::uint8_t { f64 = 0, i64 = 1, text_bytes = 2 };
  struct Entry {
    Type type = f64;
    std::vector<double> d;
    const double* view = nullptr;  // put_view: view_n doubles not owned (d empty)
    std::size_t view_n = 0;
    std::vector<std::int64_t> i;
    std::string s;
  };
  const Entry& entry(const std::string& name, Type type) const;
  std::map<std::string, Entry> entries_;
};

// One entry list, two directions: code that names its entries once, as
// `template <class Io> void entries(Io& io)` calling io.number / integer / text / doubles /
// integers, saves them with CheckpointSave and restores them with CheckpointLoad.
struct CheckpointSave {
  CheckpointData& c;
  void number(const std::string& name, double v) { c.put(name, v); }
  template <class I>
  void integer(const std::string& name, I v) { c.put_integer(name, static_cast<std::int64_t>(v)); }
  void text(const std::string& name, const std::string& v) { c.put_text(name, v); }
  // Not copied: the n doubles at data stay alive and unchanged until c.write() (put_view).
  void doubles(const std::string& name, const double* data, std::size_t n) { c.put_view(name, data, n); }
  template <class I>
  void integers(const std::string& name, const std::vector<I>& v) { c.put_integers(name, v); }
};

struct CheckpointLoad {
  const CheckpointData& c;
  void number(const std::string& name, double& v) { v = c.number(name); }
  template <class I>
  void integer(const std::string& name, I& v) { v = static_cast<I>(c.integer(name)); }
  void text(const std::string& name, std::string& v) { v = c.text(name); }
  void doubles(const std::string& name, double* data, std::size_t n) { c.get(name, data, n); }
  // Into v as sized by the caller; an entry of another length is refused.
  template <class I>
  void integers(const std::string& name, std::vector<I>& v) {
    const auto& d = c.integers(name);
    if (d.size() != v.size()) throw CheckpointError("checkpoint entry '" + name + "' has a bad length");
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = static_cast<I>(d[k]);
  }
};

}  // namespace msph
