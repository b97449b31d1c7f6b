#include "scenarios/observers/recording/mat_channels.h"

#include <cctype>
#include <map>
#include <set>
#include <stdexcept>

namespace forcesim::scenarios::recording {
namespace {

std::vector<std::string> Split(const std::string& name) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t dot; (dot = name.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(name.substr(start, dot - start));
  parts.push_back(name.substr(start));
  return parts;
}

// parts[0, n) joined by '.', without parts[skip].
std::string Joined(const std::vector<std::string>& parts, size_t n, int skip) {
  std::string s;
  for (size_t i = 0; i < n; ++i)
    if (static_cast<int>(i) != skip) s += (s.empty() ? "" : ".") + parts[i];
  return s;
}

// The one position where a and b differ (-1: none or several, other units or frames, or names of
// one part, which would leave the channel no name).
int OnlyDifference(const ColumnHeader& a, const ColumnHeader& b) {
  if (a.parts.size() < 2 || a.parts.size() != b.parts.size() || a.unit != b.unit || a.frame != b.frame) return -1;
  int where = -1;
  for (size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i] != b.parts[i]) {
      if (where >= 0) return -1;
      where = static_cast<int>(i);
    }
  return where;
}

MatChannel OneColumn(const ColumnHeader& h, int column, bool label) {
  MatChannel c;
  c.path = h.parts;
  c.elements = {h.parts.back()};
  c.units = {h.unit};
  c.frame = h.frame;
  c.first_column = column;
  c.count = 1;
  c.labels = label;
  return c;
}

}  // namespace

ColumnHeader ParseColumnHeader(const std::string& column) {
  ColumnHeader h;
  const size_t end = column.find(' ');
  h.parts = Split(column.substr(0, end));
  const size_t open = column.find('['), close = column.find(']');
  if (open != std::string::npos && close != std::string::npos && close > open)
    h.unit = column.substr(open + 1, close - open - 1);
  const size_t brace = column.find('{'), last = column.rfind('}');
  if (brace != std::string::npos && last != std::string::npos && last > brace)
    h.frame = column.substr(brace + 1, last - brace - 1);
  return h;
}

std::vector<MatChannel> PlanChannels(const std::vector<std::string>& columns, const std::vector<bool>& labels) {
  if (columns.empty() || columns[0] != "time [s]")
    throw std::logic_error("a MAT table's first column is \"time [s]\", not \"" +
                           (columns.empty() ? std::string() : columns[0]) + "\"");
  if (labels.size() != columns.size()) throw std::logic_error("a MAT table's label mask has the wrong size");
  std::vector<ColumnHeader> h;
  for (const std::string& c : columns) h.push_back(ParseColumnHeader(c));
  std::vector<MatChannel> channels;
  for (size_t i = 1; i < columns.size();) {
    int where = i + 1 < columns.size() && !labels[i] && !labels[i + 1] ? OnlyDifference(h[i], h[i + 1]) : -1;
    if (where == 0) where = -1;  // the first part varying: other quantities, not elements of one
    size_t end = i + 1;
    while (where > 0 && end < columns.size() && !labels[end] && OnlyDifference(h[i], h[end]) == where) ++end;
    // a channel's name that is a struct of other columns too: those are one channel each
    if (where > 0) {
      const std::string name = Joined(h[i].parts, h[i].parts.size(), where);
      for (size_t k = 1; k < columns.size() && where > 0; ++k)
        if ((k < i || k >= end) && Joined(h[k].parts, h[k].parts.size(), -1).rfind(name + ".", 0) == 0) where = -1;
    }
    if (where < 0) {
      channels.push_back(OneColumn(h[i], static_cast<int>(i), labels[i]));
      ++i;
      continue;
    }
    MatChannel c;
    c.path = h[i].parts;
    c.path.erase(c.path.begin() + where);
    c.frame = h[i].frame;
    c.first_column = static_cast<int>(i);
    for (size_t j = i; j < end; ++j) {
      c.elements.push_back(h[j].parts[where]);
      c.units.push_back(h[j].unit);
    }
    c.count = static_cast<int>(end - i);
    channels.push_back(c);
    i = end;
  }
  return channels;
}

std::vector<MatChannel> PlanSensorChannels(const std::vector<std::string>& columns, const std::vector<bool>& labels) {
  std::vector<MatChannel> generic = PlanChannels(columns, labels), lab;
  const std::map<std::string, std::pair<std::string, std::vector<std::string>>> imu = {
      {"angular_velocity", {"gyros", {"omega_x", "omega_y", "omega_z"}}},
      {"linear_acceleration", {"accelerometers", {"a_x", "a_y", "a_z"}}},
      {"angular_acceleration", {"angular_accelerations", {"domega_x", "domega_y", "domega_z"}}}};
  for (size_t i = 0; i < generic.size(); ++i) {
    MatChannel c = generic[i];
    const std::vector<std::string>& p = c.path;
    if (p.size() == 3 && p[0] == "ft" && p[2] == "force" && i + 1 < generic.size() &&
        generic[i + 1].path == std::vector<std::string>{"ft", p[1], "torque"}) {
      c.path = {"FTs", p[1]};
      c.elements = {"f_x", "f_y", "f_z", "mu_x", "mu_y", "mu_z"};
      c.units.insert(c.units.end(), generic[i + 1].units.begin(), generic[i + 1].units.end());
      c.count += generic[i + 1].count;
      ++i;
    } else if (p.size() == 2 && p[0] == "imu" && imu.count(p[1])) {
      c.elements = imu.at(p[1]).second;
      c.path = {imu.at(p[1]).first, c.frame};
    } else if (p == std::vector<std::string>{"q"}) {
      c.path = {"joints_state", "positions"};
    } else if (p == std::vector<std::string>{"motor", "position"}) {
      c.path = {"motors_state", "positions"};
    } else if (p == std::vector<std::string>{"motor", "current"}) {
      c.path = {"motors_state", "currents"};
    }
    lab.push_back(c);
  }
  return lab;
}

std::string MatFieldName(const std::string& text) {
  std::string name;
  for (char ch : text) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) name = "x" + name;
  return name.substr(0, 63);
}

}  // namespace forcesim::scenarios::recording
