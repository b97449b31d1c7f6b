// The scenario file's schema, written once: every field with its type, default, unit, constraint
// and meaning (models/robot_config/yaml_schema.h). The loader (scenario.h) checks each field it
// reads against this table; `icub_forcesim_run schema` prints it as a JSON Schema (shipped as
// scenarios/scenario.schema.json, for an editor's YAML support) and `schema --markdown` as the
// reference of scenarios/README.md. Tests fail when either shipped copy is stale.
#pragma once

#include <string>

#include "models/robot_config/yaml_schema.h"

namespace forcesim::scenarios::config {

const robot::YamlSchema& ScenarioSchema();

// The registered control laws and their gains (name, unit, default, minimum, whether a schedule
// may change it, meaning) as Markdown, from the laws' own specifications (controllers/control_law.h).
std::string ControlLawReference();

// The Markdown reference: the field table, then the laws' gains.
std::string ScenarioReference();

}  // namespace forcesim::scenarios::config