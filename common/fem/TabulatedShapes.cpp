#include "common/fem/TabulatedShapes.hpp"

#include "common/fem/ReferenceElement.hpp"

#include <map>
#include <mutex>
#include <utility>

namespace systole::fem {

const TabulatedShapes& TabulatedShapes::of(CellType type, int degree) {
  static std::mutex mutex;
  static std::map<std::pair<CellType, int>, TabulatedShapes> cache;
  const std::lock_guard lock(mutex);
  const auto key = std::make_pair(type, degree);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  TabulatedShapes table;
  table.rule = &quadratureRule(shapeOf(type), degree);
  const auto& reference = ReferenceElement::of(type);
  table.values.resize(table.rule->size());
  table.gradients.resize(table.rule->size());
  for (int q = 0; q < table.rule->size(); ++q)
    reference.evaluate(table.rule->points[q].data(), table.values[q], table.gradients[q]);
  return cache.emplace(key, std::move(table)).first->second;
}

} // namespace systole::fem
