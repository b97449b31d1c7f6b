#include "scenarios/observers/recording/csv_reader.h"

#include <csv.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace forcesim::scenarios::recording {
namespace {

struct RowCollector {
  std::vector<std::string> fields;
  const std::function<void(const std::vector<std::string>&, long)>* on_row = nullptr;
  long line = 0;
};

void OnField(void* text, size_t length, void* data) {
  auto* c = static_cast<RowCollector*>(data);
  c->fields.emplace_back(text ? static_cast<const char*>(text) : "", text ? length : 0);
}

void OnRowEnd(int, void* data) {
  auto* c = static_cast<RowCollector*>(data);
  ++c->line;
  (*c->on_row)(c->fields, c->line);
  c->fields.clear();
}

}  // namespace

void ReadCsvRows(const std::string& path,
                 const std::function<void(const std::vector<std::string>& fields, long line)>& on_row) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw std::runtime_error(path + ": file: cannot be opened; expected a CSV file");
  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI) != 0)
    throw std::runtime_error(path + ": cannot start the CSV parser");
  std::unique_ptr<csv_parser, void (*)(csv_parser*)> guard(&parser, csv_free);
  RowCollector collector;
  collector.on_row = &on_row;
  char buffer[1 << 16];
  size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof(buffer), file.get())) > 0) {
    if (csv_parse(&parser, buffer, read, OnField, OnRowEnd, &collector) != read)
      throw std::runtime_error(path + ": line " + std::to_string(collector.line + 1) + ": not valid CSV (" +
                               csv_strerror(csv_error(&parser)) + ")");
  }
  if (csv_fini(&parser, OnField, OnRowEnd, &collector) != 0)
    throw std::runtime_error(path + ": line " + std::to_string(collector.line + 1) + ": not valid CSV (" +
                             csv_strerror(csv_error(&parser)) + ")");
}

std::string ColumnQuantity(const std::string& header) {
  const size_t end = header.find_first_of(" [{");
  return header.substr(0, end);
}

}  // namespace forcesim::scenarios::recording