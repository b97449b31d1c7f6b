#include "scenarios/offline/mat_log.h"

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/recording/csv_writer.h"

namespace forcesim::scenarios::offline {
namespace {

namespace fs = std::filesystem;

// An HDF5 handle closed when it goes (groups, datasets, attributes, types, spaces).
class Handle {
 public:
  explicit Handle(hid_t id = -1) : id_(id) {}
  ~Handle() {
    if (id_ >= 0) H5Idec_ref(id_);
  }
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
};

// One channel of the log: its samples (samples x elements, row-major) and their names.
struct Channel {
  std::string path;
  std::vector<double> time, data;
  size_t elements = 0;
  std::vector<std::string> names, units;
  std::string frame;
};

class MatReader {
 public:
  explicit MatReader(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error(path + ": not a MATLAB v7.3 (HDF5) file");
  }
  ~MatReader() { H5Fclose(file_); }

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(path_ + ": " + where + ": " + what);
  }
  bool Exists(const std::string& path) const {
    return H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0 && H5Oexists_by_name(file_, path.c_str(), H5P_DEFAULT) > 0;
  }
  std::vector<double> Numbers(const std::string& path, std::vector<hsize_t>* dims = nullptr) const {
    Handle set(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    if (!set.ok()) Fail(path, "missing; expected a numeric array");
    Handle type(H5Dget_type(set.get()));
    if (H5Tget_class(type.get()) != H5T_FLOAT && H5Tget_class(type.get()) != H5T_INTEGER)
      Fail(path, "not a numeric array");
    Handle space(H5Dget_space(set.get()));
    std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space.get()));
    H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
    size_t n = 1;
    for (hsize_t k : d) n *= k;
    std::vector<double> v(n);
    if (n && H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      Fail(path, "cannot be read");
    if (dims) *dims = d;
    return v;
  }
  std::string Text(hid_t set) const {
    Handle space(H5Dget_space(set));
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    std::vector<uint16_t> units(n);
    if (n > 0) H5Dread(set, H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, units.data());
    return std::string(units.begin(), units.end());
  }
  std::string Text(const std::string& path) const {
    Handle set(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    if (!set.ok()) Fail(path, "missing; expected a char array");
    return Text(set.get());
  }
  // A cell of char arrays (an empty cell, stored as MATLAB's empty marker, gives none).
  std::vector<std::string> Texts(const std::string& path) const {
    Handle set(H5Dopen2(file_, path.c_str(), H5P_DEFAULT));
    if (!set.ok()) return {};
    Handle type(H5Dget_type(set.get()));
    if (H5Tget_class(type.get()) != H5T_REFERENCE) return {};
    Handle space(H5Dget_space(set.get()));
    std::vector<hobj_ref_t> refs(H5Sget_simple_extent_npoints(space.get()));
    if (!refs.empty() && H5Dread(set.get(), H5T_STD_REF_OBJ, H5S_ALL, H5S_ALL, H5P_DEFAULT, refs.data()) < 0)
      Fail(path, "cannot be read");
    std::vector<std::string> texts;
    for (hobj_ref_t& r : refs) {
      Handle element(H5Rdereference2(set.get(), H5P_DEFAULT, H5R_OBJECT, &r));
      if (!element.ok()) Fail(path, "a reference to nothing");
      texts.push_back(Text(element.get()));
    }
    return texts;
  }
  // A struct's field names in MATLAB's order (MATLAB_fields), else in the file's.
  std::vector<std::string> Fields(const std::string& path) const;
  Channel ReadChannel(const std::string& path) const;

 private:
  std::string path_;
  hid_t file_ = -1;
};

std::vector<std::string> MatReader::Fields(const std::string& path) const {
  Handle group(H5Gopen2(file_, path.c_str(), H5P_DEFAULT));
  if (!group.ok()) Fail(path, "missing; expected a struct");
  std::vector<std::string> names;
  if (H5Aexists(group.get(), "MATLAB_fields") > 0) {
    const hid_t attr = H5Aopen(group.get(), "MATLAB_fields", H5P_DEFAULT);
    const hid_t space = H5Aget_space(attr);
    std::vector<hvl_t> seq(H5Sget_simple_extent_npoints(space));
    const hid_t type = H5Aget_type(attr);  // variable-length sequences of one-character strings
    if (H5Tget_class(type) == H5T_VLEN && H5Aread(attr, type, seq.data()) >= 0)
      for (hvl_t& s : seq) names.emplace_back(static_cast<const char*>(s.p), s.len);
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, seq.data());
    H5Tclose(type);
    H5Sclose(space);
    H5Aclose(attr);
    return names;
  }
  H5G_info_t info;
  H5Gget_info(group.get(), &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256];
    H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

Channel MatReader::ReadChannel(const std::string& path) const {
  Channel c;
  c.path = path;
  if (!Exists(path)) Fail(path, "missing; expected a channel (a struct with data and timestamps)");
  c.time = Numbers(path + "/timestamps");
  c.data = Numbers(path + "/data");
  if (c.time.empty()) Fail(path + "/timestamps", "no samples");
  if (c.data.size() % c.time.size() != 0)
    Fail(path + "/data", std::to_string(c.data.size()) + " values for " + std::to_string(c.time.size()) +
                             " timestamps; expected a whole number of elements per sample");
  c.elements = c.data.size() / c.time.size();
  for (size_t s = 1; s < c.time.size(); ++s)
    if (!(c.time[s] >= c.time[s - 1])) Fail(path + "/timestamps", "decrease at sample " + std::to_string(s + 1));
  // a non-finite value in data is a sensor's fault, flagged by the estimator's input checks
  c.names = Texts(path + "/elements_names");
  c.units = Texts(path + "/units_of_measure");
  if (Exists(path + "/frame")) c.frame = Text(path + "/frame");
  return c;
}

// What the log's channels become: one CSV column per element.
struct Column {
  size_t channel, element;
  std::string header;
};

struct Plan {
  std::vector<Channel> channels;  // [0]: the joints, whose timestamps are the rows
  std::vector<Column> columns;
  bool from_start = false;
};

std::string Header(const std::string& quantity, const Channel& c, size_t e) {
  std::string h = quantity;
  if (e < c.units.size() && !c.units[e].empty()) h += " [" + c.units[e] + "]";
  if (!c.frame.empty()) h += " {" + c.frame + "}";
  return h;
}

void AddFt(const MatReader& r, Plan& p, const std::string& path, const std::string& sensor) {
  p.channels.push_back(r.ReadChannel(path));
  Channel& c = p.channels.back();
  if (c.elements != 6) r.Fail(path, std::to_string(c.elements) + " elements; expected 6 (f_x f_y f_z mu_x mu_y mu_z)");
  if (c.units.empty()) c.units = {"N", "N", "N", "N m", "N m", "N m"};
  if (c.frame.empty()) c.frame = sensor + " sensor frame";
  const char* names[] = {"force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"};
  for (size_t e = 0; e < 6; ++e)
    p.columns.push_back({p.channels.size() - 1, e, Header("ft." + sensor + "." + names[e], c, e)});
}

void AddXyz(const MatReader& r, Plan& p, const std::string& path, const std::string& quantity, const char* unit) {
  p.channels.push_back(r.ReadChannel(path));
  Channel& c = p.channels.back();
  if (c.elements != 3) r.Fail(path, std::to_string(c.elements) + " elements; expected 3 (x, y, z)");
  if (c.units.empty()) c.units.assign(3, unit);
  const char* axes[] = {"x", "y", "z"};
  for (size_t e = 0; e < 3; ++e)
    p.columns.push_back({p.channels.size() - 1, e, Header(quantity + "." + axes[e], c, e)});
}

void AddNamed(const MatReader& r, Plan& p, const std::string& path, const std::string& prefix,
              const std::string& suffix, const char* unit) {
  p.channels.push_back(r.ReadChannel(path));
  Channel& c = p.channels.back();
  if (c.names.size() != c.elements)
    r.Fail(path + "/elements_names", std::to_string(c.names.size()) + " names for " + std::to_string(c.elements) +
                                         " elements; expected one per element");
  if (c.units.empty()) c.units.assign(c.elements, unit);
  for (size_t e = 0; e < c.elements; ++e)
    p.columns.push_back({p.channels.size() - 1, e, Header(prefix + c.names[e] + suffix, c, e)});
}

// The only field of a struct (run.mat has one IMU): gyros.<imu> and the like.
std::string OnlyField(const MatReader& r, const std::string& path) {
  const std::vector<std::string> f = r.Fields(path);
  if (f.size() != 1)
    r.Fail(path, std::to_string(f.size()) + " channels; expected one (the head IMU) or a mapping file");
  return path + "/" + f[0];
}

// run.mat's own layout: the sensors in the order sensors.csv has them.
Plan RunMatPlan(const MatReader& r, const std::string& root) {
  Plan p;
  p.channels.reserve(64);  // Column refers to channels by index
  AddNamed(r, p, root + "/joints_state/positions", "q.", "", "rad");
  std::vector<Column> joints = p.columns;
  p.columns.clear();
  for (const std::string& s : r.Fields(root + "/FTs")) AddFt(r, p, root + "/FTs/" + s, s);
  AddXyz(r, p, OnlyField(r, root + "/gyros"), "imu.angular_velocity", "rad/s");
  AddXyz(r, p, OnlyField(r, root + "/accelerometers"), "imu.linear_acceleration", "m/s^2");
  if (r.Exists(root + "/angular_accelerations"))
    AddXyz(r, p, OnlyField(r, root + "/angular_accelerations"), "imu.angular_acceleration", "rad/s^2");
  p.columns.insert(p.columns.end(), joints.begin(), joints.end());
  if (r.Exists(root + "/motors_state/positions")) {
    AddNamed(r, p, root + "/motors_state/positions", "motor.", ".position", "rad");
    AddNamed(r, p, root + "/motors_state/currents", "motor.", ".current", "A");
  }
  return p;
}

Plan MappingPlan(const MatReader& r, const std::string& mapping_file, std::string& root) {
  const YAML::Node node = robot::LoadYamlFile(mapping_file, "a MAT log mapping (models/icub/robot_logger.yaml)");
  robot::Fields f(node, mapping_file, "");
  root = "/" + f.String("root", "robot_logger_device");
  const std::string time = f.String("time", "from_start");
  if (time != "from_start" && time != "as_logged") f.Fail("time", "expected from_start or as_logged");
  Plan p;
  p.channels.reserve(64);
  p.from_start = time == "from_start";
  AddNamed(r, p, root + "/" + f.String("joints"), "q.", "", "rad");
  std::vector<Column> joints = p.columns;
  p.columns.clear();
  const YAML::Node fts = f.Node("ft");
  if (!fts || !fts.IsSequence()) f.Fail("ft", "expected a list of {channel, sensor}");
  for (size_t i = 0; i < fts.size(); ++i) {
    robot::Fields e(fts[i], mapping_file, "ft[" + std::to_string(i) + "]");
    AddFt(r, p, root + "/" + e.String("channel"), e.String("sensor"));
    e.RejectUnknown();
  }
  AddXyz(r, p, root + "/" + f.String("gyro"), "imu.angular_velocity", "rad/s");
  AddXyz(r, p, root + "/" + f.String("accelerometer"), "imu.linear_acceleration", "m/s^2");
  f.RejectUnknown();
  p.columns.insert(p.columns.end(), joints.begin(), joints.end());
  return p;
}

long WriteRows(const Plan& p, recording::CsvWriter& csv) {
  const std::vector<double>& rows = p.channels[0].time;
  std::vector<size_t> at(p.channels.size(), 0);  // per channel: its sample held at the row
  long written = 0;
  double start = 0;
  for (size_t row = 0; row < rows.size(); ++row) {
    const double t = rows[row];
    bool all = true;
    for (size_t k = 0; k < p.channels.size(); ++k) {
      const std::vector<double>& time = p.channels[k].time;
      while (at[k] + 1 < time.size() && time[at[k] + 1] <= t) ++at[k];
      all &= time[at[k]] <= t;
    }
    if (!all) continue;
    if (written == 0) start = p.from_start ? t : 0;
    csv.Add(t - start);
    for (const Column& c : p.columns) {
      const Channel& ch = p.channels[c.channel];
      csv.Add(ch.data[at[c.channel] * ch.elements + c.element]);
    }
    csv.EndRow();
    ++written;
  }
  return written;
}

// run.mat's skin stream as skin.csv: per row the touched link (an index into its labels), the
// contact centroid in the link frame and the number of points. Returns the rows written.
long WriteSkin(const MatReader& r, const std::string& skin, const std::string& path) {
  const std::vector<double> time = r.Numbers(skin + "/timestamps");
  const std::vector<double> link = r.Numbers(skin + "/link/data");
  const std::vector<double> centroid = r.Numbers(skin + "/centroid/data");
  const std::vector<double> points = r.Numbers(skin + "/points/data");
  const std::vector<std::string> labels = r.Texts(skin + "/link/labels");
  if (link.size() != time.size() || centroid.size() != 3 * time.size() || points.size() != time.size())
    r.Fail(skin, "link, centroid (3) and points do not have a sample per timestamp");
  recording::CsvWriter csv(
      path, {"time [s]", "link", "centroid.x [m] {link}", "centroid.y [m] {link}", "centroid.z [m] {link}", "points"});
  for (size_t s = 0; s < time.size(); ++s) {
    const double k = link[s];
    if (!(k >= 1 && k <= labels.size())) r.Fail(skin + "/link/data", "an index outside its labels");
    csv.Add(time[s]).Add(labels[static_cast<size_t>(k) - 1]);
    csv.Add(centroid[3 * s]).Add(centroid[3 * s + 1]).Add(centroid[3 * s + 2]).Add(points[s]);
    csv.EndRow();
  }
  csv.Close();
  return static_cast<long>(time.size());
}

}  // namespace

bool IsMatV73File(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return fs::is_regular_file(path) && H5Fis_hdf5(path.c_str()) > 0;
}

MatLogConversion ConvertMatLog(const std::string& mat_path, const std::string& mapping_file,
                               const std::string& output_dir) {
  const MatReader reader(mat_path);
  std::string root = "/robot_logger_device";
  const Plan plan = mapping_file.empty() ? RunMatPlan(reader, root) : MappingPlan(reader, mapping_file, root);
  MatLogConversion out;
  fs::create_directories(output_dir);
  out.sensors_csv = output_dir + "/sensors.csv";
  std::vector<std::string> header = {"time [s]"};
  for (const Column& c : plan.columns) header.push_back(c.header);
  recording::CsvWriter csv(out.sensors_csv, header);
  out.rows = WriteRows(plan, csv);
  csv.Close();
  if (out.rows < 2) throw std::runtime_error(mat_path + ": fewer than two rows at which every channel has data");
  if (mapping_file.empty() && reader.Exists(root + "/skin/timestamps")) {
    out.skin_csv = output_dir + "/skin.csv";
    WriteSkin(reader, root + "/skin", out.skin_csv);
  }
  if (mapping_file.empty() && reader.Exists(root + "/description/sensors_yaml")) {
    out.sensors_yaml = output_dir + "/sensors.yaml";
    std::ofstream(out.sensors_yaml) << reader.Text(root + "/description/sensors_yaml");
  }
  return out;
}

}  // namespace forcesim::scenarios::offline
