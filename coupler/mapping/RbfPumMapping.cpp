#include "coupler/mapping/RbfPumMapping.hpp"

#include "coupler/mapping/ParallelFor.hpp"
#include "coupler/mesh/VertexIndex.hpp"

#include <algorithm>
#include <cmath>

namespace systole::mapping {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A cluster's weight reaches this fraction of its radius: the outer ring holds data only, so no
// local interpolant is used right at the edge of its data, where it is least accurate (on a
// sphere this cuts the largest error about 4 times, for 1.5 times the clusters).
constexpr double kWeightReach = 0.8;
// First-pass spacing of centres, in covering distances: sparse enough that most points are
// reached by 1 or 2 clusters, not 3 or 4 as with greedy covering alone.
constexpr double kSpread = 1.6;

double squaredDistance(const double* a, const double* b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
         (a[2] - b[2]) * (a[2] - b[2]);
}

// Partition-of-unity weight before normalization, q = distance / weight reach.
double weightOf(double q) {
  if (q >= 1) return 0.0;
  const double s = 1 - q, s2 = s * s;
  return s2 * s2 * (4 * q + 1);
}

// Radius of a ball around a typical vertex holding `count` vertices: the median, over up to 256
// vertices spread over the id range, of the distance to the count-th nearest.
double typicalRadius(const mesh::Mesh& mesh, const mesh::VertexIndex& index, std::size_t count) {
  const std::size_t n = mesh.vertexCount(), samples = std::min<std::size_t>(n, 256);
  std::vector<double> radii(samples);
  parallelFor(samples, 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s) {
      const double* p = mesh.vertex(s * n / samples);
      const std::vector<std::size_t> near = index.nearest(p, count);
      radii[s] = std::sqrt(squaredDistance(p, mesh.vertex(near.back())));
    }
  });
  std::nth_element(radii.begin(), radii.begin() + samples / 2, radii.end());
  return radii[samples / 2];
}

struct Cover {
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<double> centres; ///< x y z per cluster
  std::vector<double> reach;   ///< weight reach per cluster [m]
};

Cover coverVertices(const mesh::Mesh& from, const mesh::VertexIndex& index, double radius,
                    std::size_t clusterSize, double overlap) {
  const std::size_t n = from.vertexCount();
  const double covers = (1 - overlap) * kWeightReach * radius;
  // Even an isolated vertex needs enough neighbours for a meaningful local interpolant.
  const std::size_t fewest = std::max<std::size_t>(5, clusterSize / 3);
  Cover cover;
  std::vector<char> covered(n, 0), spaced(n, 0);
  std::vector<std::size_t> near;
  // Serial: each choice depends on the ones before.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      if (covered[i] || (pass == 0 && spaced[i])) continue;
      const double* c = from.vertex(i);
      const double spread = kSpread * covers;
      index.within(c, std::max(radius, spread), near);
      for (std::size_t j : near)
        if (squaredDistance(c, from.vertex(j)) <= spread * spread) spaced[j] = 1;
      std::erase_if(near, [&](std::size_t j) { return squaredDistance(c, from.vertex(j)) > radius * radius; });
      double scale = 1.0; // this cluster's radius / radius
      if (near.size() < fewest) {
        near = index.nearest(c, clusterSize);
        scale = std::sqrt(squaredDistance(c, from.vertex(near.back()))) / radius * (1 + 1e-9);
      }
      for (std::size_t j : near)
        if (squaredDistance(c, from.vertex(j)) <= covers * covers * scale * scale) covered[j] = 1;
      covered[i] = 1;
      cover.members.emplace_back(near.begin(), near.end());
      cover.centres.insert(cover.centres.end(), c, c + 3);
      cover.reach.push_back(kWeightReach * radius * scale);
    }
  }
  return cover;
}

/// The partition-of-unity weights of one chunk of `to` vertices, in `to` order.
struct WeightChunk {
  std::vector<std::uint32_t> count, cluster; ///< entries per vertex; entries in order
  std::vector<double> weight;
};

/// The clusters reaching every `to` vertex and their normalized weights, chunk by chunk in
/// parallel; a vertex no cluster reaches takes the nearest cluster alone.
std::vector<WeightChunk> weighTargets(const mesh::Mesh& from, const mesh::Mesh& to, const Cover& cover) {
  const mesh::VertexIndex centreIndex(cover.centres, from.name + " cluster centres");
  const double reach = *std::max_element(cover.reach.begin(), cover.reach.end());
  const std::size_t m = to.vertexCount(), chunks = parallelChunks(m, 1024);
  std::vector<WeightChunk> parts(chunks);
  parallelFor(chunks, 1, [&](std::size_t cBegin, std::size_t cEnd) {
    std::vector<std::size_t> found;
    for (std::size_t chunk = cBegin; chunk < cEnd; ++chunk) {
      WeightChunk& part = parts[chunk];
      for (std::size_t t = m * chunk / chunks; t < m * (chunk + 1) / chunks; ++t) {
        const double* x = to.vertex(t);
        centreIndex.within(x, reach, found);
        const std::size_t first = part.cluster.size();
        double sum = 0;
        for (std::size_t c : found) {
          const double q = std::sqrt(squaredDistance(x, &cover.centres[3 * c])) / cover.reach[c];
          if (const double v = weightOf(q); v > 0) {
            part.cluster.push_back(static_cast<std::uint32_t>(c));
            part.weight.push_back(v);
            sum += v;
          }
        }
        if (part.cluster.size() == first) {
          part.cluster.push_back(static_cast<std::uint32_t>(centreIndex.nearest(x)));
          part.weight.push_back(1.0);
          sum = 1.0;
        }
        for (std::size_t e = first; e < part.cluster.size(); ++e) part.weight[e] /= sum;
        part.count.push_back(static_cast<std::uint32_t>(part.cluster.size() - first));
      }
    }
  });
  return parts;
}

} // namespace

RbfPumMapping::RbfPumMapping(config::MappingConstraint constraint, const RadialBasis& basis,
                             bool polynomial, std::size_t clusterSize, double overlap)
    : Mapping(constraint), basis_(basis), polynomial_(polynomial), clusterSize_(clusterSize),
      overlap_(overlap) {}

std::string RbfPumMapping::name() const { return "rbf-pum"; }

double RbfPumMapping::meanCoverage() const {
  const std::size_t n = entryStart_.empty() ? 0 : entryStart_.size() - 1;
  return n == 0 ? 0.0 : static_cast<double>(entryCluster_.size()) / static_cast<double>(n);
}

void RbfPumMapping::computeImpl(const mesh::Mesh& from, const mesh::Mesh& to) {
  Cover cover;
  {
    const mesh::VertexIndex index(from);
    const double radius = typicalRadius(from, index, clusterSize_);
    cover = coverVertices(from, index, radius, clusterSize_, overlap_);
  }
  factorizeClusters(from, cover.members);
  std::vector<WeightChunk> parts = weighTargets(from, to, cover);

  // W as one flat array, in `to` order.
  const std::size_t m = to.vertexCount();
  entryStart_.assign(1, 0);
  entryStart_.reserve(m + 1);
  entryCluster_.clear();
  entryValues_.clear();
  std::vector<double> entryWeight;
  std::size_t valueCount = 0;
  for (const WeightChunk& part : parts) {
    for (std::size_t e = 0; e < part.cluster.size(); ++e) {
      entryCluster_.push_back(part.cluster[e]);
      entryValues_.push_back(valueCount);
      entryWeight.push_back(part.weight[e]);
      valueCount += clusters_[part.cluster[e]]->size();
    }
    for (std::uint32_t k : part.count) entryStart_.push_back(entryStart_.back() + k);
  }
  parts.clear();
  values_ = mesh::LargeArray<double>(valueCount);
  parallelFor(m, 1024, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
      for (std::size_t e = entryStart_[t]; e < entryStart_[t + 1]; ++e)
        clusters_[entryCluster_[e]]->evaluationRow(to.vertex(t), entryWeight[e],
                                                   &values_[entryValues_[e]]);
  });
}

void RbfPumMapping::factorizeClusters(const mesh::Mesh& from,
                                      std::vector<std::vector<std::uint32_t>>& members) {
  // Local systems, factorized in parallel into one arena.
  const std::size_t clusters = members.size();
  std::vector<std::size_t> arenaStart(clusters + 1, 0);
  for (std::size_t c = 0; c < clusters; ++c)
    arenaStart[c + 1] = arenaStart[c] + RbfSystem::capacity(members[c].size());
  factors_ = mesh::LargeArray<double>(arenaStart.back());
  clusters_.clear();
  clusters_.resize(clusters);
  parallelFor(clusters, 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
      clusters_[c] = std::make_unique<RbfSystem>(basis_, polynomial_, from, std::move(members[c]),
                                                 factors_.data() + arenaStart[c]);
  });
  coefficientStart_.assign(1, 0);
  for (const auto& s : clusters_) coefficientStart_.push_back(coefficientStart_.back() + s->size());
}

void RbfPumMapping::mapConsistent(std::span<const double> in, std::span<double> out,
                                  int dimension) const {
  const auto d = static_cast<std::size_t>(dimension);
  // Local coefficients of every cluster, row-major (unknown, component).
  std::vector<double> coefficients(coefficientStart_.back() * d);
  parallelFor(clusters_.size(), 16, [&](std::size_t begin, std::size_t end) {
    Eigen::MatrixXd rhs;
    for (std::size_t c = begin; c < end; ++c) {
      const RbfSystem& s = *clusters_[c];
      rhs.setZero(static_cast<Eigen::Index>(s.size()), dimension);
      for (std::size_t j = 0; j < s.ids().size(); ++j)
        for (std::size_t k = 0; k < d; ++k) rhs(j, k) = in[s.ids()[j] * d + k];
      s.solve(rhs);
      Eigen::Map<RowMajor>(&coefficients[coefficientStart_[c] * d], rhs.rows(), dimension) = rhs;
    }
  });
  const std::size_t m = entryStart_.size() - 1;
  parallelFor(m, 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      double sum[3] = {0, 0, 0};
      for (std::size_t e = entryStart_[t]; e < entryStart_[t + 1]; ++e) {
        const std::size_t c = entryCluster_[e], size = clusters_[c]->size();
        const double* row = &values_[entryValues_[e]];
        const double* a = &coefficients[coefficientStart_[c] * d];
        // Eigen's vectorized reductions: a plain loop would be one chain of dependent adds.
        const auto n = static_cast<Eigen::Index>(size);
        const Eigen::Map<const Eigen::RowVectorXd> r(row, n);
        if (d == 1) {
          sum[0] += r.dot(Eigen::Map<const Eigen::RowVectorXd>(a, n));
        } else {
          const Eigen::RowVector3d v =
              r * Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(a, n, 3);
          for (std::size_t k = 0; k < 3; ++k) sum[k] += v[static_cast<Eigen::Index>(k)];
        }
      }
      for (std::size_t k = 0; k < d; ++k) out[t * d + k] = sum[k];
    }
  });
}

void RbfPumMapping::mapConservative(std::span<const double> in, std::span<double> out,
                                    int dimension) const {
  const auto d = static_cast<std::size_t>(dimension);
  const std::size_t m = entryStart_.size() - 1, unknowns = coefficientStart_.back() * d;
  // y_c = (weighted evaluation rows)^T in, accumulated per chunk of `to` vertices, then added up.
  const std::size_t chunks = parallelChunks(m, 4096);
  std::vector<std::vector<double>> partial(chunks, std::vector<double>(unknowns, 0.0));
  parallelFor(chunks, 1, [&](std::size_t cBegin, std::size_t cEnd) {
    for (std::size_t chunk = cBegin; chunk < cEnd; ++chunk) {
      std::vector<double>& y = partial[chunk];
      for (std::size_t t = m * chunk / chunks; t < m * (chunk + 1) / chunks; ++t)
        for (std::size_t e = entryStart_[t]; e < entryStart_[t + 1]; ++e) {
          const std::size_t c = entryCluster_[e], size = clusters_[c]->size();
          const double* row = &values_[entryValues_[e]];
          double* yc = &y[coefficientStart_[c] * d];
          for (std::size_t j = 0; j < size; ++j)
            for (std::size_t k = 0; k < d; ++k) yc[j * d + k] += row[j] * in[t * d + k];
        }
    }
  });
  for (std::size_t chunk = 1; chunk < chunks; ++chunk)
    for (std::size_t i = 0; i < unknowns; ++i) partial[0][i] += partial[chunk][i];
  std::vector<double>& y = partial[0];
  parallelFor(clusters_.size(), 16, [&](std::size_t begin, std::size_t end) {
    Eigen::MatrixXd z;
    for (std::size_t c = begin; c < end; ++c) {
      Eigen::Map<RowMajor> yc(&y[coefficientStart_[c] * d],
                              static_cast<Eigen::Index>(clusters_[c]->size()), dimension);
      z = yc;
      clusters_[c]->solve(z);
      yc = z;
    }
  });
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t c = 0; c < clusters_.size(); ++c) {
    const RbfSystem& s = *clusters_[c];
    const double* z = &y[coefficientStart_[c] * d];
    for (std::size_t j = 0; j < s.ids().size(); ++j)
      for (std::size_t k = 0; k < d; ++k) out[s.ids()[j] * d + k] += z[j * d + k];
  }
}

} // namespace systole::mapping
