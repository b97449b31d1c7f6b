// Reads a CSV file row by row with libcsv (quoting and line endings handled by the library).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace forcesim::scenarios::recording {

// Calls on_row(fields, line_number) for every row, the header included (line 1). Throws
// std::runtime_error naming the file when it cannot be read or is not valid CSV, and passes on
// whatever on_row throws.
void ReadCsvRows(const std::string& path,
                 const std::function<void(const std::vector<std::string>& fields, long line)>& on_row);

// The quantity part of a column header: "ft.l_arm_ft.force.x [N] {...}" -> "ft.l_arm_ft.force.x".
std::string ColumnQuantity(const std::string& header);

}  // namespace forcesim::scenarios::recording