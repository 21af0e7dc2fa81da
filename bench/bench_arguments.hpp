#pragma once
// Command-line numbers of the benchmark programs (bench/bench_*.cpp): a bad argument gives one
// line naming it, what is allowed and the program's usage, and exit status 2 (the project's rule
// for bad input).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace msph::bench {

struct Arguments {
  const char* program;  // e.g. "bench_neighbours"
  const char* usage;    // the whole usage line

  [[noreturn]] void fail(const std::string& what) const {
    std::fprintf(stderr, "%s: %s; %s\n", program, what.c_str(), usage);
    std::exit(2);
  }
  // text as a number > 0 (e.g. a particle count written 1e5).
  double positive_number(const std::string& name, const char* text) const {
    char* end = nullptr;
    const double x = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(x > 0.0) || !std::isfinite(x))
      fail(name + " '" + text + "': expected a number > 0");
    return x;
  }
  // text as a whole number in [least, 1e9] (1e6 is accepted).
  long whole_number(const std::string& name, const char* text, long least = 1) const {
    const double x = positive_number(name, text);
    if (x != std::floor(x) || x < double(least) || x > 1e9)
      fail(name + " '" + text + "': expected a whole number >= " + std::to_string(least));
    return long(x);
  }
};

}  // namespace msph::bench
