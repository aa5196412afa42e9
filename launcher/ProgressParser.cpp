#include "ProgressParser.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace systole::launcher {
namespace {

constexpr std::string_view prefix = "@systole";

std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> result;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > start) result.push_back(text.substr(start, i - start));
  }
  return result;
}

/// key=value fields after the kind; nullopt (with `reason`) on a word without '=' or a duplicate.
std::optional<std::map<std::string_view, std::string_view>> fields(const std::vector<std::string_view>& w,
                                                                   std::string& reason) {
  std::map<std::string_view, std::string_view> result;
  for (std::size_t i = 2; i < w.size(); ++i) {
    std::size_t eq = w[i].find('=');
    if (eq == std::string_view::npos || eq == 0) {
      reason = "expected key=value, got '" + std::string(w[i]) + "'";
      return std::nullopt;
    }
    if (!result.emplace(w[i].substr(0, eq), w[i].substr(eq + 1)).second) {
      reason = "key '" + std::string(w[i].substr(0, eq)) + "' given twice";
      return std::nullopt;
    }
  }
  return result;
}

/// Reads required fields, remembering the first problem; later reads become no-ops after one fails.
class FieldReader {
public:
  FieldReader(const std::map<std::string_view, std::string_view>& f, std::string& reason) : f_(f), reason_(reason) {}

  long integer(std::string_view key, long min) {
    auto text = find(key);
    long value = 0;
    if (!text) return value;
    auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (ec != std::errc() || end != text->data() + text->size() || value < min)
      fail(key, *text, min == 0 ? "a non-negative integer" : "an integer >= " + std::to_string(min));
    return value;
  }
  double number(std::string_view key) {
    auto text = find(key);
    double value = 0.0;
    if (!text) return value;
    auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (ec != std::errc() || end != text->data() + text->size() || !std::isfinite(value))
      fail(key, *text, "a finite number");
    return value;
  }
  bool ok() const { return reason_.empty(); }

private:
  std::optional<std::string_view> find(std::string_view key) {
    if (!ok()) return std::nullopt;
    auto it = f_.find(key);
    if (it == f_.end()) {
      reason_ = "missing " + std::string(key) + "=";
      return std::nullopt;
    }
    return it->second;
  }
  void fail(std::string_view key, std::string_view text, const std::string& expected) {
    reason_ = std::string(key) + "='" + std::string(text) + "' is not " + expected;
  }

  const std::map<std::string_view, std::string_view>& f_;
  std::string& reason_;
};

CouplerLine parseProgress(FieldReader& r, std::string& reason) {
  Progress p;
  p.window = r.integer("window", 0);
  p.windows = r.integer("windows", 1);
  p.time = r.number("time");
  p.iterations = r.integer("iterations", 0);
  long converged = r.integer("converged", 0);
  if (r.ok() && converged > 1) reason = "converged=" + std::to_string(converged) + " is not 0 or 1";
  if (r.ok() && p.window > p.windows) reason = "window=" + std::to_string(p.window) + " is beyond windows=" + std::to_string(p.windows);
  if (!r.ok()) return Unrecognized{reason};
  p.converged = converged == 1;
  return p;
}

CouplerLine parseSummary(FieldReader& r, std::string& reason) {
  Summary s;
  s.windows = r.integer("windows", 0);
  s.iterations = r.integer("iterations", 0);
  s.unconverged = r.integer("unconverged", 0);
  s.wall = r.number("wall");
  if (r.ok() && s.wall < 0) reason = "wall is negative";
  if (!r.ok()) return Unrecognized{reason};
  return s;
}

// solve.<P>= keys are the participants' (the coupler's order is the words' order).
CouplerLine parseTiming(FieldReader& r, std::string& reason, const std::vector<std::string_view>& w) {
  Timing t;
  t.windows = r.integer("windows", 0);
  t.wall = r.number("wall");
  for (std::size_t i = 2; i < w.size() && r.ok(); ++i) {
    const std::string_view key = w[i].substr(0, w[i].find('='));
    if (key.substr(0, 6) != "solve." || key.size() == 6) continue;
    t.solves.emplace_back(std::string(key.substr(6)), r.number(key));
  }
  t.mapping = r.number("mapping");
  t.acceleration = r.number("acceleration");
  t.convergence = r.number("convergence");
  t.waiting = r.number("waiting");
  const long overlapping = r.integer("overlapping", 0);
  bool negative = t.wall < 0 || t.mapping < 0 || t.acceleration < 0 || t.convergence < 0 || t.waiting < 0;
  for (const auto& [name, seconds] : t.solves) negative = negative || seconds < 0;
  if (r.ok() && negative) reason = "a time is negative";
  if (r.ok() && overlapping > 1) reason = "overlapping=" + std::to_string(overlapping) + " is not 0 or 1";
  if (!r.ok()) return Unrecognized{reason};
  t.overlapping = overlapping == 1;
  return t;
}

} // namespace

CouplerLine ProgressParser::parse(std::string_view line) {
  if (line.substr(0, prefix.size()) != prefix) return PlainLine{};
  auto w = words(line);
  if (w.empty() || w[0] != prefix) return Unrecognized{"unknown tag '" + std::string(w.empty() ? line : w[0]) + "'"};
  if (w.size() < 2) return Unrecognized{"no message kind after @systole"};
  std::string_view kind = w[1];
  if (kind == "listening") {
    if (w.size() != 3) return Unrecognized{"expected exactly one address after 'listening'"};
    return Listening{std::string(w[2])};
  }
  if (kind != "progress" && kind != "summary" && kind != "timing")
    return Unrecognized{"unknown message kind '" + std::string(kind) + "'"};
  std::string reason;
  auto f = fields(w, reason);
  if (!f) return Unrecognized{reason};
  FieldReader reader(*f, reason);
  if (kind == "timing") return parseTiming(reader, reason, w);
  return kind == "progress" ? parseProgress(reader, reason) : parseSummary(reader, reason);
}

} // namespace systole::launcher
