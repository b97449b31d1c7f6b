// The folders are the architecture: the estimator and the controllers see only what the robot's
// software sees (no MuJoCo, no truth); the scenarios wire things together without reading
// MuJoCo's state; iCub's names live in its configuration files, not in the libraries' C++. The
// targets are the layers: each links only layers below it (the target graph as CMake built it,
// build/architecture/target_links.txt), and only what draws links the renderer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Hit {
  std::string file, line;
};

// Lines of the folder's .h/.cc files (recursively) that contain any of `words`, comments included.
std::vector<Hit> Find(const std::string& folder, const std::vector<std::string>& words, int* files = nullptr) {
  std::vector<Hit> hits;
  for (const auto& entry : fs::recursive_directory_iterator(std::string(FORCESIM_SOURCE_DIR) + "/" + folder)) {
    const std::string ext = entry.path().extension();
    if (ext != ".h" && ext != ".cc") continue;
    if (files) ++*files;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line))
      for (const auto& w : words)
        if (line.find(w) != std::string::npos) hits.push_back({entry.path().string(), line});
  }
  return hits;
}

void ExpectNone(const std::vector<Hit>& hits, const std::string& rule) {
  for (const Hit& h : hits) ADD_FAILURE() << rule << ": " << h.file << ": " << h.line;
}

TEST(Architecture, EstimatorSeesNeitherMujocoNorTheTruth) {
  int files = 0;
  ExpectNone(Find("estimator", {"mujoco", "mjData", "mjModel", "truth_frame", "TruthFrame", "simulator.h"}, &files),
             "estimator/ sees no simulator and no truth");
  EXPECT_GE(files, 10);
}

TEST(Architecture, ControllersSeeNeitherMujocoNorTheTruth) {
  int files = 0;
  ExpectNone(Find("controllers", {"mujoco", "mjData", "mjModel", "truth_frame", "TruthFrame", "simulator.h"}, &files),
             "controllers/ see measurements and estimates only");
  EXPECT_GE(files, 3);
}

TEST(Architecture, ScenariosNeverReadMujocosState) {
  int files = 0;
  ExpectNone(Find("scenarios",
                  {"mujoco", "mjData", "mjModel", "simulator().data()", "simulator().model()", "simulator.data()",
                   "simulator_.data()", "simulator.model()", "mutable_data"},
                  &files),
             "scenarios/ get what they need from the sensor and truth frames");
  EXPECT_GE(files, 20);
}

TEST(Architecture, IcubNamesLiveInItsConfigurationNotInTheLibraries) {
  // names only iCub has: its sensors, links and model paths
  const std::vector<std::string> icub = {
      "l_arm_ft",   "r_arm_ft",      "l_leg_ft\"",    "r_leg_ft\"", "l_hand_dh_frame", "r_hand_dh_frame", "\"l_sole\"",
      "\"r_sole\"", "\"root_link\"", "\"imu_frame\"", "icub_urdf",  "icub.urdf",       "robot.yaml\""};
  for (const char* folder : {"estimator", "sim", "controllers"}) ExpectNone(Find(folder, icub), "no iCub names");
  std::vector<Hit> hits;
  for (const Hit& h : Find("scenarios", icub))
    if (h.line.find("//") == std::string::npos) hits.push_back(h);  // examples in comments are fine
  // the one default: where the project's iCub configuration is (the scenario schema documents it)
  std::vector<Hit> unexpected;
  for (const Hit& h : hits)
    if (h.file.find("robot_config.cc") == std::string::npos &&
        !(h.file.find("scenario_schema.cc") != std::string::npos &&
          h.line.find("\"icub/robot.yaml\"") != std::string::npos))
      unexpected.push_back(h);
  ExpectNone(unexpected, "iCub names outside robot_config.cc's default path");
}

// The project's targets as the build generated them: its type, folder and direct links.
struct Target {
  std::string type, folder;
  std::vector<std::string> links;
  std::string source;              // a program's first source file, from its folder
  std::vector<std::string> needs;  // programs it needs built
};

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ';');) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.rfind("forcesim::", 0) == 0) item = "forcesim_" + item.substr(10);  // the alias's target
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

std::map<std::string, Target> ReadTargetGraph() {
  std::map<std::string, Target> graph;
  std::ifstream in(std::string(FORCESIM_BINARY_DIR) + "/architecture/target_links.txt");
  std::string line;
  while (std::getline(in, line)) {
    const size_t colon = line.find(':');
    std::istringstream head(line.substr(0, colon));
    std::string name;
    Target t;
    head >> name >> t.type >> t.folder;
    // "<links> | <source> | <needs>"
    const std::string rest = line.substr(colon + 1);
    const size_t bar1 = rest.find(" | "), bar2 = rest.find(" | ", bar1 + 3);
    t.links = SplitList(rest.substr(0, bar1));
    if (bar2 != std::string::npos) {
      t.source = rest.substr(bar1 + 3, bar2 - bar1 - 3);
      t.needs = SplitList(rest.substr(bar2 + 3));
    }
    graph[name] = t;
  }
  return graph;
}

// Everything `target` links, directly or through what it links.
std::set<std::string> LinkClosure(const std::map<std::string, Target>& graph, const std::string& target) {
  std::set<std::string> seen;
  std::vector<std::string> todo = {target};
  while (!todo.empty()) {
    const std::string t = todo.back();
    todo.pop_back();
    const auto it = graph.find(t);
    if (it == graph.end()) continue;
    for (const std::string& l : it->second.links)
      if (seen.insert(l).second) todo.push_back(l);
  }
  return seen;
}

// The layers, bottom up: a library links only libraries of lower layers.
const std::vector<std::vector<std::string>>& Layers() {
  static const std::vector<std::vector<std::string>> layers = {
      {"forcesim_spatial", "forcesim_actuation", "forcesim_mujoco", "forcesim_kdl"},
      {"forcesim_estimator", "forcesim_sensors"},            // the robot's software; its sensor frame
      {"forcesim_sim", "forcesim_robot", "forcesim_board"},  // the physics; robot.yaml; the motor boards
      {"forcesim_render", "forcesim_controllers", "forcesim_models_tools"},
      {"forcesim_scenario_config"},
      {"forcesim_session"},
      {"forcesim_observer"},
      {"forcesim_grading"},
      {"forcesim_recording"},
      {"forcesim_plots"},
      {"forcesim_experiment_observers", "forcesim_video", "forcesim_offline"},
      {"forcesim_app"},
      {"icub_forcesim_core"}};  // the Python module
  return layers;
}

TEST(Architecture, EachLibraryLinksOnlyLayersBelowIt) {
  const auto graph = ReadTargetGraph();
  ASSERT_GE(graph.size(), 20u) << "build/architecture/target_links.txt missing or short";
  std::map<std::string, int> layer_of;
  for (size_t k = 0; k < Layers().size(); ++k)
    for (const std::string& t : Layers()[k]) layer_of[t] = static_cast<int>(k);
  for (const auto& [name, target] : graph) {
    // forcesim_controllers_whole: the controllers linked whole (their laws register themselves)
    if (target.type == "EXECUTABLE" || name == "forcesim_controllers_whole") continue;
    const auto layer = layer_of.find(name);
    if (layer == layer_of.end()) {
      if (name.rfind("forcesim_", 0) == 0 && target.folder.rfind("tests", 0) != 0)
        ADD_FAILURE() << name << " (" << target.folder << ") is in no layer of this test";
      continue;
    }
    for (const std::string& link : target.links) {
      const auto below = layer_of.find(link);
      if (below == layer_of.end()) continue;  // not the project's
      EXPECT_LT(below->second, layer->second) << name << " links " << link << ", a layer not below its own";
    }
  }
}

TEST(Architecture, TheRobotsSoftwareLinksNoSimulatorAndPhysicsNoRenderer) {
  const auto graph = ReadTargetGraph();
  for (const char* target : {"forcesim_estimator", "forcesim_sensors", "forcesim_actuation", "forcesim_robot",
                             "forcesim_board", "forcesim_controllers"}) {
    ASSERT_TRUE(graph.count(target)) << target;
    const auto closure = LinkClosure(graph, target);
    for (const char* forbidden : {"forcesim_mujoco", "forcesim_sim", "forcesim_render"})
      EXPECT_FALSE(closure.count(forbidden)) << target << " links " << forbidden;
  }
  // only what draws links OSMesa, libav and libpng
  const std::set<std::string> drawing = {"forcesim_render", "forcesim_video", "forcesim_app", "icub_forcesim_core"};
  for (const auto& [name, target] : graph) {
    if (target.type == "EXECUTABLE" || drawing.count(name)) continue;
    const auto closure = LinkClosure(graph, name);
    for (const char* library : {"PkgConfig::OSMESA", "PkgConfig::LIBAV", "PkgConfig::PNG", "forcesim_render"})
      EXPECT_FALSE(closure.count(library)) << name << " links " << library;
  }
  // the MJCF generator reads robot.yaml, not scenarios
  const auto generator = LinkClosure(graph, "forcesim_models_tools");
  EXPECT_TRUE(generator.count("forcesim_robot"));
  for (const char* forbidden : {"forcesim_sim", "forcesim_scenario_config", "forcesim_session"})
    EXPECT_FALSE(generator.count(forbidden)) << forbidden;
}

TEST(Architecture, OnlyTheRendererAndTheVideoObserverIncludeOsmesaOrLibav) {
  std::vector<Hit> hits;
  for (const char* folder : {"estimator", "sim", "controllers", "models", "scenarios"})
    for (const Hit& h : Find(folder, {"#include <GL/", "#include <libav", "#include <png.h>"}))
      if (h.file.find("/sim/render/") == std::string::npos &&
          h.file.find("/scenarios/observers/video/") == std::string::npos)
        hits.push_back(h);
  ExpectNone(hits, "drawing stays in sim/render and scenarios/observers/video");
}

// One namespace per layer, named after it (README: "How it fits together"): the files of a
// layer's folder declare into its namespace alone; nothing is left in a bare forcesim::. Another
// layer's namespace is opened only to forward-declare one of its classes.
std::string LayerNamespace(const std::string& file) {  // file: relative to the source root
  static const std::vector<std::pair<std::string, std::string>> by_prefix = {
      {"estimator/spatial.h", "forcesim::spatial"},
      {"estimator/", "forcesim::estimator"},
      {"sim/sensor_frame.h", "forcesim::sensors"},
      {"sim/actuation_parameters.h", "forcesim::actuation"},
      {"sim/transmission.", "forcesim::actuation"},
      {"sim/brushless_motor.", "forcesim::actuation"},
      {"sim/render/", "forcesim::render"},
      {"sim/", "forcesim::sim"},
      {"controllers/board/", "forcesim::board"},
      {"controllers/", "forcesim::controllers"},
      {"models/robot_config/", "forcesim::robot"},
      {"models/tools/", "forcesim::models"},
      {"scenarios/config/", "forcesim::scenarios::config"},
      {"scenarios/session/", "forcesim::scenarios::session"},
      {"scenarios/observers/grading/", "forcesim::scenarios::grading"},
      {"scenarios/observers/recording/", "forcesim::scenarios::recording"},
      {"scenarios/observers/plots/", "forcesim::scenarios::plots"},
      {"scenarios/observers/experiments/", "forcesim::scenarios::experiments"},
      {"scenarios/observers/video/", "forcesim::scenarios::video"},
      {"scenarios/observers/", "forcesim::scenarios::observer"},
      {"scenarios/offline/", "forcesim::scenarios::offline"},
      {"scenarios/app/", "forcesim::scenarios::app"},
      {"python/", "forcesim::python"}};
  for (const auto& [prefix, ns] : by_prefix)
    if (file.rfind(prefix, 0) == 0) return ns;
  return "";
}

TEST(Architecture, EachLayerDeclaresIntoItsOwnNamespace) {
  const std::string root = std::string(FORCESIM_SOURCE_DIR) + "/";
  int files = 0, opened = 0;
  for (const char* folder : {"estimator", "sim", "controllers", "models", "scenarios", "python"})
    for (const auto& entry : fs::recursive_directory_iterator(root + folder)) {
      const std::string ext = entry.path().extension();
      if (ext != ".h" && ext != ".cc" && ext != ".in") continue;  // .in: a header CMake configures
      const std::string file = entry.path().string().substr(root.size());
      const std::string own = LayerNamespace(file);
      ASSERT_FALSE(own.empty()) << file << " is in no layer of this test";
      ++files;
      std::ifstream in(entry.path());
      std::string line, open;  // open: a named namespace of another layer being read
      while (std::getline(in, line)) {
        if (!open.empty()) {
          if (line == "}  // namespace " + open) {
            open.clear();
          } else if (!line.empty() && !(line.rfind("class ", 0) == 0 || line.rfind("struct ", 0) == 0)) {
            ADD_FAILURE() << file << " declares into " << open << ", not " << own << ": " << line;
          } else if (!line.empty() && line.back() != ';') {
            ADD_FAILURE() << file << " defines a class in " << open << ", not " << own << ": " << line;
          }
          continue;
        }
        if (line.rfind("namespace forcesim", 0) != 0 || line.find(" = ") != std::string::npos) continue;
        const std::string ns = line.substr(10, line.find(" {") - 10);
        if (ns == own) {
          ++opened;
          continue;
        }
        EXPECT_NE(ns, "forcesim") << file << " declares into the bare forcesim::";
        open = ns;  // allowed only for forward declarations (checked line by line above)
      }
    }
  EXPECT_GE(files, 150);
  EXPECT_GE(opened, 140);
}

// A test of tests/<folder>/ links a target of <folder> (the one it tests), or runs the program
// of <folder>; what crosses the layers is in tests/integration/ and tests/fuzz/.
TEST(Architecture, EachTestLinksTheTargetOfItsFolder) {
  const auto graph = ReadTargetGraph();
  int tests = 0;
  for (const auto& [name, target] : graph) {
    if (target.type != "EXECUTABLE" || target.folder.rfind("tests", 0) != 0) continue;
    const std::string source = target.source;  // e.g. sim/render/render_test.cc, from tests/
    const size_t slash = source.rfind('/');
    if (slash == std::string::npos) continue;  // a harness's own main (fuzz/replay_main.cc is below fuzz/)
    const std::string folder = source.substr(0, slash);
    if (folder == "integration" || folder.rfind("fuzz", 0) == 0) continue;
    ++tests;
    bool tested = false;
    for (const std::string& link : target.links) {
      const auto it = graph.find(link);
      tested |= it != graph.end() && it->second.folder == folder;
    }
    for (const std::string& program : target.needs) {
      const auto it = graph.find(program);
      tested |= it != graph.end() && it->second.folder == folder;
    }
    EXPECT_TRUE(tested) << name << " (tests/" << source << ") links no target of " << folder;
  }
  EXPECT_GE(tests, 35);
}

}  // namespace
