#!/usr/bin/env bash
# Writes what the scenario schema table generates (scenarios/config/scenario_schema.cc) into the
# shipped documents: scenarios/scenario.schema.json and the reference in scenarios/README.md
# (between its "BEGIN generated" and "END generated" lines). Run after changing the table or a
# control law's gains; tests/scenarios/config/scenario_schema_test fails until then.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
program="${1:-$root/build/scenarios/icub_forcesim_run}"
"$program" schema > "$root/scenarios/scenario.schema.json"
reference="$(mktemp)"
"$program" schema --markdown > "$reference"
readme="$root/scenarios/README.md"
awk -v reference="$reference" '
  /^<!-- BEGIN generated: icub_forcesim_run schema --markdown -->$/ { print; while ((getline line < reference) > 0) print line; skip = 1; next }
  /^<!-- END generated -->$/ { skip = 0 }
  !skip { print }
' "$readme" > "$readme.new"
mv "$readme.new" "$readme"
rm -f "$reference"
echo "updated scenarios/scenario.schema.json and scenarios/README.md"
