// `output.quantities:` entries: the keys of each, which of them apply to which reduction, and the
// files they may name.
#include "SceneLoaderDetail.hpp"

#include <algorithm>
#include <optional>

namespace systole::config::detail {
namespace {

using yaml::Range;
using yaml::Settings;

// In the order of config::Reduction.
const std::vector<std::string> kReductions = {"final",     "min",       "max",    "mean",
                                              "amplitude", "frequency", "period", "time-of-max",
                                              "time-of-min", "crossing"};
// In the order of config::CrossingDirection.
const std::vector<std::string> kDirections = {"up", "down", "any"};

template <typename Enum>
Enum enumOf(const std::vector<std::string>& names, const std::string& name, Enum fallback) {
  const auto at = std::find(names.begin(), names.end(), name);
  return at == names.end() ? fallback : static_cast<Enum>(at - names.begin());
}

void loadName(const Settings& name, std::map<std::string, int>& names, QuantitySettings& out) {
  out.name = name.string("");
  if (name.isScalar() && !isPlainName(out.name)) {
    name.error("quantity names may use only letters, digits, '_' and '-' (they are rows of "
               "quantities.csv), got '" +
               out.name + "'");
  } else if (!out.name.empty()) {
    if (auto [first, inserted] = names.emplace(out.name, name.line()); !inserted)
      name.error("quantity '" + out.name + "' is already defined at line " +
                 std::to_string(first->second));
  }
}

// Relative to the output directory. A watch point's file is known before the run, so a misspelled
// one is caught by `systole check` rather than after the run.
void loadFile(const Settings& file, const OutputSettings& output, QuantitySettings& out) {
  out.file = file.string("");
  if (!file.isScalar()) return;
  if (out.file.empty()) {
    file.error("must not be empty");
    return;
  }
  if (out.file.front() == '/') {
    file.error("must be relative to the output directory ($SYSTOLE_OUTPUT_DIR, else output.dir), "
               "e.g. watch-tip.csv or fluid/forces-obstacle.csv, got '" +
               out.file + "'");
    return;
  }
  const std::string prefix = "watch-", suffix = ".csv";
  if (out.file.find('/') != std::string::npos || out.file.rfind(prefix, 0) != 0 ||
      out.file.size() < prefix.size() + suffix.size() ||
      out.file.compare(out.file.size() - suffix.size(), suffix.size(), suffix) != 0)
    return;
  const std::string watch =
      out.file.substr(prefix.size(), out.file.size() - prefix.size() - suffix.size());
  std::vector<std::string> watched;
  for (const auto& w : output.watch) watched.push_back(w.name);
  if (std::find(watched.begin(), watched.end(), watch) == watched.end())
    file.error("the coupler writes " + out.file + " only for a watch point '" + watch + "', and " +
               notIn("watch point", watch, "output.watch", watched));
}

} // namespace

void loadQuantity(const Settings& q, const OutputSettings& output,
                  std::map<std::string, int>& names, std::vector<QuantitySettings>& out) {
  if (!q.isMap()) {
    q.error("expected a mapping with name, file, column and reduce");
    return;
  }
  QuantitySettings quantity;
  quantity.line = q.line();
  loadName(q.required("name"), names, quantity);
  loadFile(q.required("file"), output, quantity);
  const Settings column = q.required("column");
  quantity.column = column.string("");
  if (column.isScalar() && quantity.column.empty()) column.error("must not be empty");

  // "" for a missing or misspelled reduction (reported): what applies to it is then unknown.
  const std::string reduce = q.required("reduce").choice(kReductions, "");
  quantity.reduce = enumOf(kReductions, reduce, Reduction::Final);
  const auto onlyFor = [&](const Settings& key, Reduction reduction,
                           std::optional<Reduction> also = std::nullopt) {
    if (!key.present() || reduce.empty() || quantity.reduce == reduction || quantity.reduce == also)
      return true;
    key.error("applies only to reduce: " + kReductions[static_cast<std::size_t>(reduction)] +
              (also ? " and " + kReductions[static_cast<std::size_t>(*also)] : std::string()) +
              " (this quantity reduces by " + reduce + ")");
    return false;
  };
  // Frequencies and times are in Hz and s whatever the values' unit.
  const bool timeLike = quantity.reduce == Reduction::Frequency || quantity.reduce == Reduction::Period ||
                        quantity.reduce == Reduction::TimeOfMax || quantity.reduce == Reduction::TimeOfMin;

  if (const Settings from = q.child("from"); from.present()) quantity.from = from.number(0.0);
  const Settings scale = q.child("scale");
  if (scale.present() && !reduce.empty() && timeLike) {
    scale.error("does not apply to reduce: " + reduce + " (its result is in " +
                (quantity.reduce == Reduction::Frequency ? "Hz" : "s") +
                " whatever the values' unit)");
  } else {
    quantity.scale = scale.number(1.0);
    if (quantity.scale == 0.0) scale.error("must not be 0 (it multiplies every value)");
  }
  const Settings periods = q.child("periods");
  if (onlyFor(periods, Reduction::Frequency, Reduction::Period))
    quantity.periods = periods.integer(1, Range::atLeast(1));
  const Settings threshold = q.child("threshold");
  if (onlyFor(threshold, Reduction::Crossing)) {
    quantity.threshold = threshold.number(0.0);
    if (quantity.reduce == Reduction::Crossing && !threshold.present())
      q.error("missing required key 'threshold' (reduce: crossing finds the first time the value "
              "crosses it)");
  }
  const Settings direction = q.child("direction");
  if (onlyFor(direction, Reduction::Crossing))
    quantity.direction =
        enumOf(kDirections, direction.choice(kDirections, "any"), CrossingDirection::Any);

  const Settings reference = q.child("reference");
  if (reference.present()) {
    // Fallback 1: a reference that is not a number is reported once, not as 0 as well.
    quantity.reference = reference.number(1.0);
    if (*quantity.reference == 0.0)
      reference.error("must not be 0 (the relative error divides by it)");
  }
  const Settings tolerance = q.child("tolerance");
  if (tolerance.present()) {
    quantity.tolerance = tolerance.number(0.0, Range::nonNegative());
    if (!reference.present())
      tolerance.error("needs a reference: (the tolerance is relative to it)");
  }
  q.finish();
  out.push_back(std::move(quantity));
}

} // namespace systole::config::detail
