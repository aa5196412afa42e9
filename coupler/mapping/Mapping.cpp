#include "coupler/mapping/Mapping.hpp"

#include "common/Error.hpp"
#include "coupler/mapping/ParallelFor.hpp"
#include "coupler/mesh/VertexAreas.hpp"

#include <cassert>
#include <cmath>
#include <functional>
#include <sstream>

namespace systole::mapping {
namespace {

// Neumaier's compensated sum of component c of `values` (dimension d), weighted if `weights`
// is not empty: totals must not lose digits to the summation itself.
double total(std::span<const double> values, std::size_t d, std::size_t c,
             const std::vector<double>& weights = {}) {
  double sum = 0, compensation = 0;
  for (std::size_t i = 0; i * d + c < values.size(); ++i) {
    const double x = weights.empty() ? values[i * d + c] : weights[i] * values[i * d + c];
    const double t = sum + x;
    compensation += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  return sum + compensation;
}

void requireFaces(const mesh::Mesh& mesh) {
  if (mesh.hasFaces()) return;
  throw DataError("mesh " + mesh.name +
                  (mesh.owner.empty() ? "" : " of participant " + mesh.owner) +
                  " has no faces, but constraint scaled-consistent integrates over the surface; "
                  "send its edges (2D), triangles or quads, or use constraint: consistent");
}

} // namespace

Mapping::Mapping(config::MappingConstraint constraint) : constraint_(constraint) {}
Mapping::~Mapping() = default;

void Mapping::compute(const mesh::Mesh& source, const mesh::Mesh& target) {
  computed_ = false; // stays so if anything below throws: never map with a stale result
  // Both checks at once: for 10^6-vertex meshes they are a good part of the setup time.
  parallelFor(2, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) (k == 0 ? source : target).validate();
  });
  sourceName_ = source.name;
  targetName_ = target.name;
  sourceVertices_ = source.vertexCount();
  targetVertices_ = target.vertexCount();
  defectWeights_.clear();
  sourceAreas_.clear();
  targetAreas_.clear();
  switch (constraint_) {
  case config::MappingConstraint::Consistent: computeImpl(source, target); break;
  case config::MappingConstraint::ScaledConsistent:
    requireFaces(source);
    requireFaces(target);
    computeImpl(source, target);
    sourceAreas_ = mesh::vertexAreas(source);
    targetAreas_ = mesh::vertexAreas(target);
    break;
  case config::MappingConstraint::Conservative: {
    computeImpl(target, source);
    const std::vector<double> ones(sourceVertices_, 1.0);
    defectWeights_.assign(targetVertices_, 0.0);
    mapConservative(ones, defectWeights_, 1);
    double sum = total(defectWeights_, 1, 0);
    if (!(std::abs(sum) > 0)) { // cannot happen for a W that reproduces constants; be safe
      defectWeights_.assign(targetVertices_, 1.0);
      sum = static_cast<double>(targetVertices_);
    }
    for (double& a : defectWeights_) a /= sum;
    break;
  }
  }
  computed_ = true;
}

void Mapping::map(std::span<const double> source, std::span<double> target, int dimension) const {
  if (!computed_)
    throw Error(name() + " mapping: map() called before compute(); compute the mapping once both "
                         "meshes are known");
  const std::string label = "mapping " + sourceName_ + " -> " + targetName_;
  if (dimension != 1 && dimension != 3)
    throw DataError(label + ": data dimension " + std::to_string(dimension) +
                    " is not supported; use 1 (scalar) or 3 (vector)");
  const auto checkSize = [&](std::size_t got, std::size_t vertices, const char* side) {
    const std::size_t expected = static_cast<std::size_t>(dimension) * vertices;
    if (got == expected) return;
    std::ostringstream out;
    out << label << ": got " << got << ' ' << side << " values, expected " << expected << " ("
        << dimension << " x " << vertices << ")";
    throw DataError(out.str());
  };
  checkSize(source.size(), sourceVertices_, "source");
  checkSize(target.size(), targetVertices_, "target");
  // std::less_equal: a total order even for pointers into different arrays.
  [[maybe_unused]] const std::less_equal<const double*> notAfter;
  assert(notAfter(source.data() + source.size(), target.data()) ||
         notAfter(target.data() + target.size(), source.data()));
  const auto d = static_cast<std::size_t>(dimension);
  switch (constraint_) {
  case config::MappingConstraint::Consistent: mapConsistent(source, target, dimension); break;
  case config::MappingConstraint::Conservative:
    mapConservative(source, target, dimension);
    for (std::size_t c = 0; c < d; ++c) {
      const double defect = total(source, d, c) - total(target, d, c);
      for (std::size_t t = 0; t < targetVertices_; ++t) target[t * d + c] += defectWeights_[t] * defect;
    }
    break;
  case config::MappingConstraint::ScaledConsistent:
    mapConsistent(source, target, dimension);
    for (std::size_t c = 0; c < d; ++c) {
      const double onTarget = total(target, d, c, targetAreas_);
      if (onTarget == 0) continue; // nothing to scale (a zero field stays zero)
      const double factor = total(source, d, c, sourceAreas_) / onTarget;
      for (std::size_t t = 0; t < targetVertices_; ++t) target[t * d + c] *= factor;
    }
    break;
  }
}

} // namespace systole::mapping
