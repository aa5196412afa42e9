#include "QuantitiesCsv.hpp"

#include "Format.hpp"
#include "common/Error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace systole::quantities {
namespace {

std::string field(const std::optional<double>& value) { return value ? fullNumber(*value) : ""; }

// RFC 4180: in double quotes, inner quotes doubled.
std::string quoted(const std::string& text) {
  if (text.empty()) return "";
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

} // namespace

std::string quantitiesCsv(const std::vector<QuantityResult>& results) {
  std::string text = "name,value,reference,relative_error,tolerance,pass,note\n";
  for (const auto& r : results) {
    text += r.name + ',' + field(r.value) + ',' + field(r.reference) + ',' + field(r.relativeError) + ',' +
            field(r.tolerance) + ',' + (r.pass ? (*r.pass ? "1" : "0") : "") + ',' + quoted(r.note) + '\n';
  }
  return text;
}

void writeQuantitiesCsv(const std::string& path, const std::vector<QuantityResult>& results) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path + ": " + std::strerror(errno));
  out << quantitiesCsv(results);
  out.flush();
  if (!out) throw Error("writing " + path + " failed (disk full?)");
}

} // namespace systole::quantities
