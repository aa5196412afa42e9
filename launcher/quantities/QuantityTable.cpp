#include "QuantityTable.hpp"

#include "Format.hpp"

#include <algorithm>
#include <cstdio>

namespace systole::quantities {
namespace {

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100.0 * fraction);
  return text;
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

} // namespace

std::string quantityTable(const std::vector<QuantityResult>& results, const std::string& csvPath) {
  const long judged = std::count_if(results.begin(), results.end(), [](const auto& r) { return r.pass.has_value(); });
  const long passed = std::count_if(results.begin(), results.end(), [](const auto& r) { return r.pass == true; });
  std::string text = "  quantities    ";
  text += judged == 0 ? std::to_string(results.size()) + " computed"
                      : std::to_string(passed) + " of " + std::to_string(judged) + " pass";
  text += " (" + csvPath + ")\n";

  std::vector<std::vector<std::string>> rows = {{"name", "value", "reference", "error", "tolerance", "result"}};
  for (const auto& r : results) {
    std::string result = !r.pass ? "-" : *r.pass ? "pass" : "FAIL";
    if (!r.note.empty()) result += ": " + r.note;
    rows.push_back({r.name, r.value ? shortNumber(*r.value) : "-", r.reference ? shortNumber(*r.reference) : "-",
                    r.relativeError ? percent(*r.relativeError) : "-", r.tolerance ? percent(*r.tolerance) : "-",
                    result});
  }
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    std::string line = "    ";
    for (std::size_t c = 0; c + 1 < row.size(); ++c) line += padded(row[c], width[c] + 2);
    text += line + row.back() + '\n';
  }
  return text;
}

} // namespace systole::quantities
