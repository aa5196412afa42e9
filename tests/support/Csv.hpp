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

/// Cells as text: for CSVs with names or notes in them (quantities.csv).
struct CsvCells {
  std::vector<std::string> header; ///< empty for a file read without one
  std::vector<std::vector<std::string>> rows; ///< blank lines skipped
};

/// Header (unless `hasHeader` is false) and rows of text cells; REQUIREs the file to exist.
inline CsvCells readCsvCells(const std::string& path, bool hasHeader = true) {
  std::ifstream in(path);
  REQUIRE(in);
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream text(line);
    for (std::string cell; std::getline(text, cell, ',');) cells.push_back(cell);
    return cells;
  };
  CsvCells table;
  std::string line;
  if (hasHeader && std::getline(in, line)) table.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) table.rows.push_back(split(line));
  return table;
}

struct CsvTable {
  std::vector<std::string> header; ///< empty for a file read without one
  std::vector<std::vector<double>> rows; ///< blank lines skipped; "nan"/"inf" read as such
};

/// Header (unless `hasHeader` is false) and rows of numbers; REQUIREs the file to exist.
inline CsvTable readCsvRows(const std::string& path, bool hasHeader = true) {
  CsvCells cells = readCsvCells(path, hasHeader);
  CsvTable table{std::move(cells.header), {}};
  for (const auto& text : cells.rows) {
    std::vector<double> row;
    for (const std::string& cell : text) row.push_back(std::strtod(cell.c_str(), nullptr));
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
