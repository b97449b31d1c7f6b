// Where the project's data (the models/ and scenarios/ folders) are found at run time, never
// through a path compiled in:
//   1. the folder the environment variable ICUB_FORCESIM_DATA_DIR names, when it is set;
//   2. else share/icub_forcesim/ in the folder of the program or shared library that holds this
//      code, or in one of its parents: <prefix>/bin/icub_forcesim_run finds
//      <prefix>/share/icub_forcesim/ (an installation), build/scenarios/icub_forcesim_run finds
//      build/share/icub_forcesim/ (the build tree, whose models/ and scenarios/ link the source's).
// The folders are returned with their links resolved (the paths that summaries print are the
// files' own). Found once per process; throws std::runtime_error saying where it looked.
#pragma once

#include <string>

namespace forcesim::robot {

// The data folder, holding models/ and scenarios/.
const std::string& DataDirectory();
// DataDirectory()/models: URDFs, MJCF folders, robot configurations, yarpdatadumper mappings.
std::string ModelsDirectory();
// DataDirectory()/scenarios: the shipped scenarios and sweeps.
std::string ShippedScenariosDirectory();

}  // namespace forcesim::robot