#include "apps/sweep_command.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "apps/child_runs.hpp"
#include "apps/data_paths.hpp"
#include "apps/restart_rules.hpp"
#include "apps/scene_builder.hpp"
#include "core/output/atomic_file.hpp"
#include "core/output/json_reader.hpp"
#include "core/scene.hpp"

namespace msph {

namespace fs = std::filesystem;

std::vector<std::string> split_values(const std::string& list, char separator) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : list) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == separator && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

namespace {

// One axis of the cross product. A linked axis varies several keys together ("k1:k2=a1:a2,b1:b2",
// e.g. the spacings of two bodies and of a measurement layer): values[i] holds the ':'-joined
// tuple as written, parts[i] its pieces, one per key.
struct Axis {
  std::string name;               // as written before '=' (the CSV/table column)
  std::vector<std::string> keys;  // name split at ':'
  std::vector<std::string> values;
  std::vector<std::vector<std::string>> parts;
};

struct Point {
  std::vector<std::string> values;     // one per axis
  std::vector<std::string> overrides;  // fixed + varied, in that order
  ChildRun child;
  std::string status = "not run";
};

std::string folder_name(const std::vector<Axis>& axes, const std::vector<std::string>& values) {
  std::string s;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (!s.empty()) s += "__";
    s.append(axes[a].name).append("=").append(values[a]);
  }
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' || c == '-' || c == '_')) c = '_';
  return s.empty() ? "base" : s;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s.append(x).append("\n");
  return s;
}

// A point is complete when its folder holds summary.json written by a run of exactly these overrides.
bool completed(const Point& p) {
  const fs::path dir(p.child.out_dir);
  return fs::is_regular_file(dir / "summary.json") && fs::is_regular_file(dir / "overrides.txt") &&
         read_text(dir / "overrides.txt") == join_lines(p.overrides);
}

// Validates a point's scene (every unfinished point, before anything runs) and says whether its
// folder holds a checkpoint that `msph run --restart` would continue (apps/restart_rules.hpp): a
// point of a stopped sweep, or of one run again with a later simulation.end_time or other output
// intervals. Such a point continues from its checkpoint; any other runs from t = 0.
bool validate_and_can_continue(const std::string& scene_file, const Point& p) {
  Scene scene = Scene::from_file(scene_file);
  for (const auto& o : p.overrides) scene.set(o);
  scene.resolve_presets(data_path("materials/library"));
  validate_scene(scene);
  const double end_time = scene.root().table("simulation").number("end_time", Range::positive());
  return can_continue(scene, end_time, p.child.out_dir, nullptr);
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q(1, '"');
  for (char c : s) {
    if (c == '"') q.push_back('"');
    q.push_back(c);
  }
  q.push_back('"');
  return q;
}

void write_tables(const SweepOptions& opt, const std::string& out, const std::vector<Axis>& axes,
                  const std::vector<Point>& points) {
  const std::vector<std::string> cost = {"particles", "steps", "wall_time_s", "particle_steps_per_s"};
  std::vector<std::optional<JsonValue>> summaries;
  std::set<std::string> numeric;
  for (const auto& p : points) {
    std::optional<JsonValue> s;
    if (p.status == "completed") {
      try {
        s = JsonValue::parse_file(p.child.out_dir + "/summary.json");
        for (const auto& [k, v] : s->members)
          if ((v.kind == JsonValue::Kind::number || v.kind == JsonValue::Kind::boolean) &&
              std::find(cost.begin(), cost.end(), k) == cost.end())
            numeric.insert(k);
      } catch (const std::exception&) {
        s.reset();
      }
    }
    summaries.push_back(s);
  }
  auto value = [&](std::size_t i, const std::string& k) {
    if (!summaries[i]) return std::string();
    auto v = summaries[i]->number(k);
    return v ? fmt::format("{:.9g}", *v) : std::string();
  };
  std::string csv;
  for (const auto& a : axes) csv += csv_cell(a.name) + ",";
  csv += "status,folder";
  for (const auto& k : cost) csv.append(",").append(k);
  for (const auto& k : numeric) csv.append(",").append(k);
  csv += "\n";
  std::string md = fmt::format("# msph sweep of {}\n\nFixed overrides: {}\n\n|", opt.scene,
                               opt.overrides.empty() ? std::string("none") : fmt::format("`{}`", fmt::join(opt.overrides, "`, `")));
  for (const auto& a : axes) md += fmt::format(" {} |", a.name);
  md += " status | particles | steps | wall s | particle-steps/s |";
  for (const auto& k : opt.report) md += fmt::format(" {} |", k);
  md += "\n|";
  for (std::size_t k = 0; k < axes.size() + 5 + opt.report.size(); ++k) md += "---|";
  md += "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    for (const auto& v : p.values) csv += csv_cell(v) + ",";
    csv.append(csv_cell(p.status)).append(",").append(csv_cell(fs::path(p.child.out_dir).filename().string()));
    for (const auto& k : cost) csv.append(",").append(value(i, k));
    for (const auto& k : numeric) csv.append(",").append(value(i, k));
    csv += "\n";
    md += "|";
    for (const auto& v : p.values) md += fmt::format(" `{}` |", v);
    auto shown = [&](const std::string& k) {
      if (!summaries[i]) return std::string("-");
      auto v = summaries[i]->number(k);
      return v ? fmt::format("{:.4g}", *v) : std::string("-");
    };
    md += fmt::format(" {} | {} | {} | {} | {} |", p.status, shown("particles"), shown("steps"), shown("wall_time_s"),
                      shown("particle_steps_per_s"));
    for (const auto& k : opt.report) md += fmt::format(" {} |", shown(k));
    md += "\n";
  }
  write_file_atomically((fs::path(out) / "sweep.csv").string(), csv);
  write_file_atomically((fs::path(out) / "sweep.md").string(), md);
}

}  // namespace

int sweep_command(const SweepOptions& opt) {
  std::vector<Axis> axes;
  std::vector<Point> points;
  const std::string out = opt.out_dir.empty() ? (fs::path("out") / ("sweep_" + fs::path(opt.scene).stem().string())).string()
                                              : opt.out_dir;
  try {
    if (opt.jobs < 1 || opt.threads < 1) throw SceneError("msph sweep: --jobs and --threads must be at least 1");
    for (const auto& v : opt.vary) {
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
        throw SceneError(fmt::format("msph sweep: --vary {}: expected key.path=v1,v2,...", v));
      Axis a;
      a.name = v.substr(0, eq);
      a.keys = split_values(a.name, ':');
      a.values = split_values(v.substr(eq + 1));
      for (const auto& k : a.keys)
        if (k.empty()) throw SceneError(fmt::format("msph sweep: --vary {}: empty key in the ':'-linked list", v));
      for (const auto& x : a.values) {
        if (x.empty()) throw SceneError(fmt::format("msph sweep: --vary {}: empty value in the list", v));
        a.parts.push_back(split_values(x, ':'));
        if (a.parts.back().size() != a.keys.size())
          throw SceneError(fmt::format("msph sweep: --vary {}: value {} has {} ':'-separated parts for {} linked keys", v, x,
                                       a.parts.back().size(), a.keys.size()));
      }
      for (const auto& b : axes)
        for (const auto& k : a.keys)
          if (std::find(b.keys.begin(), b.keys.end(), k) != b.keys.end())
            throw SceneError(fmt::format("msph sweep: --vary {}: key varied twice", k));
      axes.push_back(a);
    }
    // cross product, the last axis fastest
    std::vector<std::size_t> idx(axes.size(), 0);
    for (;;) {
      Point p;
      p.overrides = opt.overrides;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        p.values.push_back(axes[a].values[idx[a]]);
        for (std::size_t k = 0; k < axes[a].keys.size(); ++k)
          p.overrides.push_back(axes[a].keys[k] + "=" + axes[a].parts[idx[a]][k]);
      }
      p.child.scene = opt.scene;
      p.child.out_dir = (fs::path(out) / folder_name(axes, p.values)).string();
      p.child.overrides = p.overrides;
      p.child.threads = opt.threads;
      points.push_back(p);
      std::size_t a = axes.size();
      while (a > 0 && ++idx[a - 1] == axes[a - 1].values.size()) idx[--a] = 0;
      if (a == 0) break;
    }
    if (!opt.collect)
      for (auto& p : points)
        if (!completed(p)) p.child.restart = validate_and_can_continue(opt.scene, p);
  } catch (const SceneError& e) {
    std::cerr << "msph: " << e.what() << "\n";
    return 2;
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << fmt::format("msph: msph sweep: --out {}: cannot create the folder ({})\n", out, ec.message());
    return 2;
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (completed(points[i])) points[i].status = "completed";
    else todo.push_back(i);
  }
  if (opt.print_commands) {
    for (std::size_t i : todo) {
      const std::string dir = shell_quote(points[i].child.out_dir);
      std::string words;
      for (const auto& o : points[i].overrides) words.append(" ").append(shell_quote(o));
      // overrides.txt marks the point complete for a later --collect only once the run succeeded
      std::cout << "mkdir -p " << dir << " && " << child_command_line(points[i].child) << " && printf '%s\\n'" << words
                << " > " << dir << "/overrides.txt\n";
    }
    return 0;
  }
  if (!opt.collect) {
    const auto continued = std::count_if(todo.begin(), todo.end(), [&](std::size_t i) { return points[i].child.restart; });
    std::cout << fmt::format("msph sweep: {} points, {} completed before, {} to run ({} continued from their checkpoints), "
                             "{} at a time, into {}\n",
                             points.size(), points.size() - todo.size(), todo.size(), continued, opt.jobs, out);
    std::vector<ChildRun> children;
    for (std::size_t i : todo) {
      fs::create_directories(points[i].child.out_dir);
      fs::remove(fs::path(points[i].child.out_dir) / "overrides.txt");
      children.push_back(points[i].child);
    }
    std::size_t done = 0;
    run_children(children, opt.jobs, [&](std::size_t k) {
      Point& p = points[todo[k]];
      p.child = children[k];
      if (p.child.status == 0) {
        write_file_atomically(p.child.out_dir + "/overrides.txt", join_lines(p.overrides));
        p.status = "completed";
      } else {
        p.status = fmt::format("failed (exit {})", p.child.status);
      }
      std::cout << fmt::format("  [{}/{}] {}: {} ({:.1f} s)\n", ++done, children.size(), fs::path(p.child.out_dir).filename().string(),
                               p.status, p.child.wall_s);
      std::cout.flush();
    });
  }
  write_tables(opt, out, axes, points);
  const auto ok = std::count_if(points.begin(), points.end(), [](const Point& p) { return p.status == "completed"; });
  std::cout << fmt::format("msph sweep: {} of {} points completed; tables in {}/sweep.csv and sweep.md\n", ok, points.size(), out);
  return ok == static_cast<long>(points.size()) ? 0 : 1;
}

}  // namespace msph
