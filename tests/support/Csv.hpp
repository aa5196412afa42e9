#pragma once
// Output files of a run read back: as text, or CSVs (watch-*.csv, iterations.csv, trajectories)
// by column name or as rows. Shared by every test area.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace systole::test {

/// The whole file as text; REQUIREs it to exist.
inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows; ///< blank lines skipped; "nan"/"inf" read as such
};

/// Header and rows; REQUIREs the file to exist.
inline CsvTable readCsvRows(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) return table;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) table.header.push_back(name);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::strtod(cell.c_str(), nullptr));
    table.rows.push_back(std::move(row));
  }
  return table;
}

/// column name -> values per row; REQUIREs the file to exist.
inline std::map<std::string, std::vector<double>> readCsv(const std::string& path) {
  const CsvTable table = readCsvRows(path);
  std::map<std::string, std::vector<double>> columns;
  for (const auto& row : table.rows)
    for (std::size_t i = 0; i < row.size(); ++i) columns[table.header.at(i)].push_back(row[i]);
  return columns;
}

} // namespace systole::test
