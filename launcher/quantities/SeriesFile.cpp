#include "SeriesFile.hpp"

#include "common/yaml/Settings.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace systole::quantities {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::optional<std::size_t> columnIndex(const std::vector<std::string>& header, const std::string& name) {
  const auto at = std::find(header.begin(), header.end(), name);
  if (at == header.end()) return std::nullopt;
  return static_cast<std::size_t>(at - header.begin());
}

std::string noColumn(const std::string& path, const std::string& name, const std::vector<std::string>& header) {
  std::string note = path + " has no column '" + name + "' (it has: " + joined(header) + ")";
  if (const std::string near = yaml::nearest(name, header); !near.empty()) note += "; did you mean '" + near + "'?";
  return note;
}

std::optional<double> parse(const std::string& text) {
  double value = 0.0;
  const char* last = text.data() + text.size();
  auto [end, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || end != last) return std::nullopt;
  return value;
}

// What a reader of "cannot read" wants next: the files that are there (a typo, another name).
std::string whatIsThere(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir.empty() ? fs::path(".") : dir, ec)) return " (there is no directory " + dir.string() + ")";
  std::vector<std::string> csv;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec))
    if (entry.path().extension() == ".csv") csv.push_back(entry.path().filename().string());
  std::sort(csv.begin(), csv.end());
  constexpr std::size_t kListed = 8;
  const std::size_t more = csv.size() > kListed ? csv.size() - kListed : 0;
  csv.resize(std::min(csv.size(), kListed));
  return " (" + dir.string() + " has " + (csv.empty() ? std::string("no .csv files") : joined(csv)) +
         (more ? ", and " + std::to_string(more) + " more" : "") + ")";
}

} // namespace

SeriesRead readSeries(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  if (!in) {
    const int error = errno;
    return {std::nullopt,
            "cannot read " + path + ": " + std::strerror(error) + (error == ENOENT ? whatIsThere(path) : "")};
  }
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty()) return {std::nullopt, path + " is empty (no header line)"};
  const std::vector<std::string> header = cells(line);
  const auto timeAt = columnIndex(header, "time");
  if (!timeAt) return {std::nullopt, noColumn(path, "time", header)};
  const auto valueAt = columnIndex(header, column);
  if (!valueAt) return {std::nullopt, noColumn(path, column, header)};

  Series s;
  for (long number = 2; std::getline(in, line); ++number) {
    if (trimmed(line).empty()) continue;
    const std::vector<std::string> row = cells(line);
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (row.size() != header.size())
      return {std::nullopt,
              where + std::to_string(row.size()) + " cells, the header has " + std::to_string(header.size())};
    double values[2] = {};
    for (int i = 0; i < 2; ++i) {
      const std::string& name = i == 0 ? std::string("time") : column;
      const std::string& cell = row[i == 0 ? *timeAt : *valueAt];
      const auto value = parse(cell);
      if (!value) return {std::nullopt, where + "column '" + name + "' is not a number: '" + cell + "'"};
      if (!std::isfinite(*value)) return {std::nullopt, where + "column '" + name + "' is " + cell};
      values[i] = *value;
    }
    // A time at or before the last one: that part was computed again; the new rows replace it.
    const auto keep = std::lower_bound(s.time.begin(), s.time.end(), values[0]) - s.time.begin();
    s.time.resize(static_cast<std::size_t>(keep));
    s.value.resize(static_cast<std::size_t>(keep));
    s.time.push_back(values[0]);
    s.value.push_back(values[1]);
  }
  if (s.empty()) return {std::nullopt, path + " has no rows (only its header)"};
  return {std::move(s), {}};
}

} // namespace systole::quantities
