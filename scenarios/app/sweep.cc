#include "scenarios/app/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "estimator/robot_description.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "sim/files.h"

namespace forcesim::scenarios::app {
namespace {

namespace fs = std::filesystem;

std::string YamlText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// 'text' quoted for a POSIX shell.
std::string ShellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// A field written into a CSV header or gnuplot title: commas would split it.
std::string Label(const std::string& text) {
  std::string label = text;
  std::replace(label.begin(), label.end(), ',', ';');
  return label;
}

}  // namespace

namespace {

// {link: value} for each link with mass of the scenario's estimator URDF (or those listed).
void ReadPerLinkValues(robot::Fields& g, const Sweep& sweep, Sweep::Parameter& p) {
  const YAML::Node values = g.Node("per_link");
  if (!values.IsSequence() || values.size() == 0) g.Fail("per_link", "expected a non-empty list of values");
  const estimator::RobotDescription robot =
      estimator::LoadRobotDescription(config::LoadScenarioFile(sweep.scenario, sweep.fixed).estimator.urdf);
  std::vector<std::string> links;
  if (g.Has("links")) {
    links = g.StringList("links");
    if (links.empty()) g.Fail("links", "expected a non-empty list of link names (or no links: every link with mass)");
    for (const std::string& l : links)
      if (robot.FindLink(l) < 0) g.Fail("links", "unknown link '" + l + "' in the scenario's estimator URDF");
  } else {
    for (const estimator::LinkDescription& l : robot.links)
      if (l.mass > 0) links.push_back(l.name);
  }
  for (const std::string& l : links)
    for (const auto& v : values) p.values.push_back("{" + l + ": " + YamlText(v) + "}");
}

void ReadGrid(robot::Fields& f, const std::string& path, Sweep& sweep) {
  const YAML::Node grid = f.Node("grid");
  if (!grid || !grid.IsSequence() || grid.size() == 0) f.Fail("grid", "expected a list of {field, values}");
  for (size_t i = 0; i < grid.size(); ++i) {
    robot::Fields g(grid[i], path, "grid[" + std::to_string(i) + "]");
    Sweep::Parameter p;
    p.field = g.String("field");
    if (g.Has("per_link")) {
      ReadPerLinkValues(g, sweep, p);
    } else {
      const YAML::Node values = g.Node("values");
      if (!values || !values.IsSequence() || values.size() == 0)
        g.Fail("values", "expected a non-empty list of values (or per_link: [...])");
      for (const auto& v : values) p.values.push_back(YamlText(v));
    }
    g.RejectUnknown();
    sweep.grid.push_back(p);
  }
}

bool IsGridField(const Sweep& sweep, const std::string& field) {
  for (const auto& g : sweep.grid)
    if (g.field == field) return true;
  return false;
}

// plot: metrics against one grid field; map: one metric coloured over two grid fields.
void ReadSweepFigures(robot::Fields& f, const std::string& path, Sweep& sweep) {
  if (f.Has("plot")) {
    robot::Fields p(f.Node("plot"), path, "plot");
    sweep.plot_x = p.String("x");
    sweep.plot_y = p.StringList("y");
    if (!IsGridField(sweep, sweep.plot_x)) p.Fail("x", "'" + sweep.plot_x + "' is not a grid field");
    if (sweep.plot_y.empty()) p.Fail("y", "expected at least one metric");
    sweep.plot_by = p.String("by", "");
    if (!sweep.plot_by.empty() && (!IsGridField(sweep, sweep.plot_by) || sweep.plot_by == sweep.plot_x))
      p.Fail("by", "'" + sweep.plot_by + "' is not a grid field other than x");
    for (const std::string& axis : p.Has("log") ? p.StringList("log") : std::vector<std::string>{}) {
      if (axis != "x" && axis != "y") p.Fail("log", "expected the axes on a log scale, x and/or y; got '" + axis + "'");
      (axis == "x" ? sweep.plot_log_x : sweep.plot_log_y) = true;
    }
    p.RejectUnknown();
  }
  if (f.Has("map")) {
    robot::Fields m(f.Node("map"), path, "map");
    sweep.map_x = m.String("x");
    sweep.map_y = m.String("y");
    sweep.map_z = m.String("z");
    for (const std::string* field : {&sweep.map_x, &sweep.map_y})
      if (!IsGridField(sweep, *field))
        m.Fail(field == &sweep.map_x ? "x" : "y", "'" + *field + "' is not a grid field");
    m.RejectUnknown();
  }
}

}  // namespace

Sweep LoadSweepFile(const std::string& path, bool check_points) {
  const YAML::Node root = robot::LoadYamlFile(path, "a sweep YAML file (a map)");
  robot::Fields f(root, path, "");
  Sweep sweep;
  sweep.source = path;
  sweep.name = f.String("name");
  if (sweep.name.empty() || sweep.name.find_first_of("/\\ ") != std::string::npos)
    f.Fail("name", "expected a name without spaces or slashes (it names the runs' folders)");
  const fs::path scenario = f.String("scenario");
  sweep.scenario =
      (scenario.is_absolute() ? scenario : fs::path(path).parent_path() / scenario).lexically_normal().string();
  if (!sim::IsRegularFile(sweep.scenario)) f.Fail("scenario", "file '" + sweep.scenario + "' not found");
  sweep.output = f.String("output", "runs/" + sweep.name);
  if (f.Has("set")) {
    const YAML::Node set = f.Node("set");
    if (!set.IsMap()) f.Fail("set", "expected a map field -> value");
    for (const auto& kv : set) sweep.fixed.push_back({kv.first.as<std::string>(), YamlText(kv.second)});
  }
  // A sweep's runs write run.mat unless its `set` says otherwise: 0.44 of the CSV files' size at
  // 0.64 of their cost on the default run (benchmarks/README.md), and collecting reads metrics.csv.
  bool format_set = false;
  for (const config::ScenarioOverride& o : sweep.fixed) format_set |= o.path == "output.format";
  if (!format_set) sweep.fixed.insert(sweep.fixed.begin(), {"output.format", "mat"});
  ReadGrid(f, path, sweep);
  if (f.Has("flags")) sweep.flags = f.StringList("flags");
  for (const std::string& flag : sweep.flags)
    if (flag == "-o" || flag == "--output" || flag == "--set" || flag.rfind("--set=", 0) == 0)
      f.Fail("flags", "'" + flag + "' is the sweep's own (output and grid); expected other runner options");
  ReadSweepFigures(f, path, sweep);
  f.RejectUnknown();
  // every point must load: a bad field or value is reported now, not by one of the runs
  if (!check_points) return sweep;
  for (const SweepPoint& point : ExpandSweep(sweep)) {
    try {
      config::LoadScenarioFile(sweep.scenario, point.overrides);
    } catch (const robot::InputError& e) {
      throw robot::InputError(path + ": point " + point.name + ": " + e.what());
    }
  }
  return sweep;
}

std::vector<SweepPoint> ExpandSweep(const Sweep& sweep) {
  size_t total = 1;
  for (const auto& p : sweep.grid) total *= p.values.size();
  std::vector<SweepPoint> points;
  for (size_t k = 0; k < total; ++k) {
    SweepPoint point;
    char name[32];
    std::snprintf(name, sizeof(name), "_%03zu", k);
    point.name = sweep.name + name;
    point.overrides = sweep.fixed;
    size_t rest = k;
    std::vector<size_t> index(sweep.grid.size());
    for (size_t g = sweep.grid.size(); g-- > 0;) {  // the last field fastest
      index[g] = rest % sweep.grid[g].values.size();
      rest /= sweep.grid[g].values.size();
    }
    for (size_t g = 0; g < sweep.grid.size(); ++g) {
      point.values.push_back(sweep.grid[g].values[index[g]]);
      point.overrides.push_back({sweep.grid[g].field, point.values.back()});
    }
    point.overrides.push_back({"name", point.name});
    points.push_back(point);
  }
  return points;
}

bool SweepPointCompleted(const Sweep& sweep, const SweepPoint& point) {
  const std::string file = (fs::path(sweep.output) / point.name / "metrics.csv").string();
  if (!sim::IsRegularFile(file)) return false;
  bool completed = false;
  try {
    recording::ReadCsvRows(file, [&](const std::vector<std::string>& f, long) {
      completed |= f.size() == 2 && f[0] == "run.completed" && f[1] == "1";
    });
  } catch (const std::runtime_error&) {
    return false;  // unreadable: run it again
  }
  return completed;
}

std::vector<std::string> SweepCommands(const Sweep& sweep, const std::string& program, bool skip_completed,
                                       int* skipped) {
  std::vector<std::string> commands;
  if (skipped) *skipped = 0;
  for (const SweepPoint& point : ExpandSweep(sweep)) {
    if (skip_completed && SweepPointCompleted(sweep, point)) {
      if (skipped) ++*skipped;
      continue;
    }
    std::string c = ShellQuoted(program) + " run " + ShellQuoted(sweep.scenario);
    for (const config::ScenarioOverride& o : point.overrides) c += " --set " + ShellQuoted(o.path + "=" + o.value);
    c += " -o " + ShellQuoted(sweep.output) + " -q";
    for (const std::string& flag : sweep.flags) c += " " + ShellQuoted(flag);
    commands.push_back(c);
  }
  return commands;
}

namespace {

// Each run's metrics.csv: per point its metric -> value, and every metric's name in first-seen order.
struct SweepMetrics {
  std::vector<std::map<std::string, std::string>> of_point;
  std::vector<std::string> names;
};

SweepMetrics ReadSweepMetrics(const Sweep& sweep, const std::vector<SweepPoint>& points, SweepCollection& collection) {
  SweepMetrics metrics;
  metrics.of_point.resize(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    const std::string file = (fs::path(sweep.output) / points[k].name / "metrics.csv").string();
    if (!sim::IsRegularFile(file)) {
      collection.missing.push_back(points[k].name);
      continue;
    }
    recording::ReadCsvRows(file, [&](const std::vector<std::string>& fields, long line) {
      if (line == 1) return;
      if (fields.size() != 2)
        throw robot::InputError(file + ": line " + std::to_string(line) + ": expected metric,value");
      if (std::find(metrics.names.begin(), metrics.names.end(), fields[0]) == metrics.names.end())
        metrics.names.push_back(fields[0]);
      metrics.of_point[k][fields[0]] = fields[1];
    });
    const auto completed = metrics.of_point[k].find("run.completed");
    if (completed == metrics.of_point[k].end() || completed->second != "1") collection.failed.push_back(points[k].name);
  }
  return metrics;
}

void WriteSweepTable(const Sweep& sweep, const std::vector<SweepPoint>& points, const SweepMetrics& metrics,
                     const std::string& file) {
  std::ofstream csv(file);
  if (!csv) throw robot::InputError(file + ": cannot be written");
  csv << "run";
  for (const auto& p : sweep.grid) csv << "," << Label(p.field);
  for (const auto& m : metrics.names) csv << "," << Label(m);
  csv << "\n";
  for (size_t k = 0; k < points.size(); ++k) {
    csv << points[k].name;
    for (const std::string& v : points[k].values) csv << "," << Label(v);
    for (const auto& m : metrics.names) {
      const auto it = metrics.of_point[k].find(m);
      csv << "," << (it == metrics.of_point[k].end() ? "" : it->second);
    }
    csv << "\n";
  }
}

// The gnuplot column of a grid field or metric in sweep.csv.
int SweepColumn(const Sweep& sweep, const SweepMetrics& metrics, const std::string& name, const std::string& key) {
  int c = 2;
  for (const auto& p : sweep.grid) {
    if (p.field == name) return c;
    ++c;
  }
  for (const auto& m : metrics.names) {
    if (m == name) return c;
    ++c;
  }
  throw robot::InputError(sweep.source + ": " + key + ": no run wrote the metric '" + name + "'");
}

void DrawSweepFigure(const Sweep& sweep, const std::string& script_name, const std::string& body) {
  const std::string script = (fs::path(sweep.output) / script_name).string();
  std::ofstream(script) << "# gnuplot script written by icub_forcesim_run --collect; run from " << sweep.output
                        << ": gnuplot " << script_name << "\n"
                        << "set datafile separator ','\nset terminal pngcairo size 1200,800 font ',10' noenhanced\n"
                           "set grid\n"
                        << body;
  const std::string command = "cd '" + sweep.output + "' && gnuplot " + script_name + " 2> sweep_plot.log";
  if (std::system(command.c_str()) != 0)
    throw robot::InputError(script + ": gnuplot failed (see sweep_plot.log); install Debian's gnuplot-nox");
}

// With `by`: one panel per y metric, one curve per value of the `by` field.
void SweepPanels(const Sweep& sweep, const SweepMetrics& metrics, std::ostream& gp) {
  auto column = [&](const std::string& name, const std::string& key) { return SweepColumn(sweep, metrics, name, key); };
  const int by = column(sweep.plot_by, "plot.by"), x = column(sweep.plot_x, "plot.x");
  const Sweep::Parameter* parameter = nullptr;
  for (const auto& p : sweep.grid)
    if (p.field == sweep.plot_by) parameter = &p;
  gp << "set terminal pngcairo size 1200," << std::max<size_t>(800, 260 * sweep.plot_y.size())
     << " font ',10' noenhanced\nset multiplot layout " << sweep.plot_y.size() << ",1 title '" << Label(sweep.name) << " by "
     << Label(sweep.plot_by) << "'\n";
  for (const std::string& y : sweep.plot_y) {
    gp << "set title '" << Label(y) << "'\nset xlabel '" << Label(sweep.plot_x) << "'\nplot ";
    for (size_t k = 0; k < parameter->values.size(); ++k) {
      const std::string value = Label(parameter->values[k]);
      gp << (k ? ", " : "") << "'sweep.csv' skip 1 using (strcol(" << by << ") eq '" << value << "' ? $" << x
         << " : 1/0):" << column(y, "plot.y") << " with linespoints pt 7 ps 1.2 title '" << value << "'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
}

// Each y metric against the x field, one point per run.
void DrawSweepPlot(const Sweep& sweep, const SweepMetrics& metrics, SweepCollection& collection) {
  auto column = [&](const std::string& name, const std::string& key) { return SweepColumn(sweep, metrics, name, key); };
  std::ostringstream gp;
  gp << "set output 'sweep.png'\nset key top left\n"
     << (sweep.plot_log_x ? "set logscale x\n" : "") << (sweep.plot_log_y ? "set logscale y\n" : "");
  if (!sweep.plot_by.empty()) {
    SweepPanels(sweep, metrics, gp);
  } else {
    gp << "set title '" << Label(sweep.name) << ": metrics against " << Label(sweep.plot_x) << "'\nset xlabel '"
       << Label(sweep.plot_x) << "'\nplot ";
    for (size_t k = 0; k < sweep.plot_y.size(); ++k)
      gp << (k ? ", " : "") << "'sweep.csv' skip 1 using " << column(sweep.plot_x, "plot.x") << ":"
         << column(sweep.plot_y[k], "plot.y") << " with points pt 7 ps 1.2 title '" << Label(sweep.plot_y[k]) << "'";
    gp << "\n";
  }
  DrawSweepFigure(sweep, "sweep.gp", gp.str());
  collection.plot = (fs::path(sweep.output) / "sweep.png").string();
}

// One metric coloured over two grid fields, one square per run.
void DrawSweepMap(const Sweep& sweep, const SweepMetrics& metrics, SweepCollection& collection) {
  auto column = [&](const std::string& name, const std::string& key) { return SweepColumn(sweep, metrics, name, key); };
  std::ostringstream gp;
  gp << "set output 'sweep_map.png'\nset view map\nunset key\nset title '" << Label(sweep.name) << ": "
     << Label(sweep.map_z) << "'\nset xlabel '" << Label(sweep.map_x) << "'\nset ylabel '" << Label(sweep.map_y)
     << "'\nset cblabel '" << Label(sweep.map_z) << "'\nsplot 'sweep.csv' skip 1 using " << column(sweep.map_x, "map.x")
     << ":" << column(sweep.map_y, "map.y") << ":" << column(sweep.map_z, "map.z")
     << " with points pt 5 ps 7 palette, '' skip 1 using " << column(sweep.map_x, "map.x") << ":"
     << column(sweep.map_y, "map.y") << ":" << column(sweep.map_z, "map.z") << ":(sprintf('%.2f', $"
     << column(sweep.map_z, "map.z") << ")) with labels offset 0,2.2 font ',9'\n";
  DrawSweepFigure(sweep, "sweep_map.gp", gp.str());
  collection.map = (fs::path(sweep.output) / "sweep_map.png").string();
}

}  // namespace

SweepCollection CollectSweep(const Sweep& sweep) {
  const std::vector<SweepPoint> points = ExpandSweep(sweep);
  SweepCollection collection;
  const SweepMetrics metrics = ReadSweepMetrics(sweep, points, collection);
  if (points.empty()) throw robot::InputError(sweep.source + ": grid: no point to collect");
  if (collection.missing.size() == points.size())  // an empty table would look like a result
    throw robot::InputError(sweep.source + ": output: none of the " + std::to_string(points.size()) + " runs is in '" +
                            (fs::path(sweep.output) / (points.front().name + "/metrics.csv")).string() +
                            "' and alike (relative to the working folder " + fs::current_path().string() +
                            "); expected the runs of `sweep`, run with the same output (-o)");
  fs::create_directories(sweep.output);
  collection.csv = (fs::path(sweep.output) / "sweep.csv").string();
  WriteSweepTable(sweep, points, metrics, collection.csv);
  if (!sweep.plot_x.empty()) DrawSweepPlot(sweep, metrics, collection);
  if (!sweep.map_x.empty()) DrawSweepMap(sweep, metrics, collection);
  return collection;
}

}  // namespace forcesim::scenarios::app