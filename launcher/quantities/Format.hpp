#pragma once
// How quantities write numbers: in full for quantities.csv (read back by scripts and studies),
// short for notes and the table a person reads.
#include <cstdio>
#include <string>

namespace systole::quantities {

/// %.10g: enough digits to compare with a reference to 1e-9.
inline std::string fullNumber(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

/// %.6g, for messages and tables.
inline std::string shortNumber(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

} // namespace systole::quantities
