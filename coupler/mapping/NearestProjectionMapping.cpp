#include "coupler/mapping/NearestProjectionMapping.hpp"

#include "common/Error.hpp"
#include "coupler/mapping/ParallelFor.hpp"
#include "coupler/mesh/FaceIndex.hpp"

#include <algorithm>

namespace systole::mapping {

std::string NearestProjectionMapping::name() const { return "nearest-projection"; }

void NearestProjectionMapping::computeImpl(const mesh::Mesh& from, const mesh::Mesh& to) {
  if (!from.hasFaces()) {
    const bool conservative = constraint() == config::MappingConstraint::Conservative;
    throw DataError("mesh " + from.name +
                    (from.owner.empty() ? "" : " of participant " + from.owner) +
                    " has no faces, but nearest-projection projects " +
                    (conservative ? "the source vertices onto the target's faces (conservative)"
                                  : "the target vertices onto the source's faces") +
                    "; send its edges (2D), triangles or quads, or use nearest-neighbor");
  }
  const mesh::FaceIndex index(from);
  rows_ = mesh::LargeArray<Row>(to.vertexCount());
  parallelFor(to.vertexCount(), 2048, [&](std::size_t begin, std::size_t end) {
    // Consecutive vertices are usually neighbours: the last answer is a good first guess.
    std::size_t hint = mesh::FaceIndex::kNoHint;
    for (std::size_t t = begin; t < end; ++t) {
      const mesh::FaceIndex::Closest c = index.closest(to.vertex(t), hint);
      hint = c.face;
      Row& row = rows_[t];
      for (int k = 0; k < 4; ++k) {
        row.vertices[k] = static_cast<std::uint32_t>(c.vertices[k < c.count ? k : 0]);
        row.weights[k] = k < c.count ? c.weights[k] : 0.0;
      }
    }
  });
}

void NearestProjectionMapping::mapConsistent(std::span<const double> in, std::span<double> out,
                                             int dimension) const {
  if (dimension == 1) {
    for (std::size_t t = 0; t < rows_.size(); ++t) {
      const Row& r = rows_[t];
      out[t] = r.weights[0] * in[r.vertices[0]] + r.weights[1] * in[r.vertices[1]] +
               r.weights[2] * in[r.vertices[2]] + r.weights[3] * in[r.vertices[3]];
    }
    return;
  }
  for (std::size_t t = 0; t < rows_.size(); ++t) {
    const Row& r = rows_[t];
    for (std::size_t c = 0; c < 3; ++c) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += r.weights[k] * in[3 * r.vertices[k] + c];
      out[3 * t + c] = sum;
    }
  }
}

void NearestProjectionMapping::mapConservative(std::span<const double> in, std::span<double> out,
                                               int dimension) const {
  const auto d = static_cast<std::size_t>(dimension);
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t t = 0; t < rows_.size(); ++t) {
    const Row& r = rows_[t];
    for (int k = 0; k < 4; ++k)
      for (std::size_t c = 0; c < d; ++c) out[d * r.vertices[k] + c] += r.weights[k] * in[d * t + c];
  }
}

} // namespace systole::mapping
