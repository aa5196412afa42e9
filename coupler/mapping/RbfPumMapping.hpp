#pragma once
// RBF partition-of-unity mapping, for large interfaces: the `from` vertices are covered by
// overlapping balls ("clusters") of about cluster-size vertices each; each cluster has its own
// small RBF interpolant (RbfSystem), and at a `to` vertex x the local interpolants s_c are
// blended with smooth weights,
//     s(x) = sum_c w_c(x) s_c(x),   w_c = psi(|x - c| / r_c) / sum_k psi(|x - k| / r_k),
// psi(q) = (1 - q)^4 (4 q + 1) (Wendland C2, zero for q >= 1). The w_c sum to 1, so where each
// s_c reproduces constant and linear fields (with the linear polynomial), so does s.
//
// Clusters: the radius r holds cluster-size vertices around a typical vertex (median over a
// sample of vertices); a cluster's data are the vertices within r of its centre, its weight
// reaches rho = 0.8 r (so no local interpolant is used at the very edge of its data, where it is
// least accurate). Centres are vertices, picked greedily in id order in two passes: first a
// sparse, even spread of centres at least 1.6 (1 - overlap) rho apart, then every vertex still
// farther than (1 - overlap) rho from all centres becomes one. So every vertex has a weight
// bounded away from 0, with about 1.7 clusters per point (one pass at the covering distance
// alone gives 3 to 4, and map() costs in proportion). A cluster holding too few vertices (an
// outlying patch) takes instead its cluster-size nearest vertices, with radii to match. A `to`
// vertex that no cluster reaches (far off the `from` mesh) takes the nearest cluster's
// interpolant.
//
// Cost: compute O(n_from log n_from + clusters * cluster-size^3 + n_to * coverage *
// cluster-size), map about 2 n_to * coverage * cluster-size flops plus a small solve per
// cluster (coverage: clusters per point, about 1.7), in parallel. Memory: about
// 8 (cluster-size + 4) (n_to * coverage + clusters * (cluster-size + 4)) bytes.
#include "coupler/mesh/LargeArray.hpp"
#include "coupler/mapping/Mapping.hpp"
#include "coupler/mapping/RadialBasis.hpp"
#include "coupler/mapping/RbfSystem.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace systole::mapping {

class RbfPumMapping final : public Mapping {
public:
  /// clusterSize >= 5, overlap in (0, 0.9] (SceneLoader checks both).
  RbfPumMapping(config::MappingConstraint constraint, const RadialBasis& basis, bool polynomial,
                std::size_t clusterSize, double overlap);
  std::string name() const override;

  /// After compute(): clusters made, and the mean number of clusters per `to` vertex.
  std::size_t clusterCount() const { return clusters_.size(); }
  double meanCoverage() const;

protected:
  void computeImpl(const mesh::Mesh& from, const mesh::Mesh& to) override;
  void mapConsistent(std::span<const double> in, std::span<double> out,
                     int dimension) const override;
  void mapConservative(std::span<const double> in, std::span<double> out,
                       int dimension) const override;

private:
  /// One RbfSystem per cluster of `members` (moved from), all in the arena factors_.
  void factorizeClusters(const mesh::Mesh& from, std::vector<std::vector<std::uint32_t>>& members);

  RadialBasis basis_;
  bool polynomial_;
  std::size_t clusterSize_;
  double overlap_;
  mesh::LargeArray<double> factors_; ///< every cluster's factorization, one arena
  std::vector<std::unique_ptr<RbfSystem>> clusters_;
  std::vector<std::size_t> coefficientStart_; ///< cluster c's unknowns start here (prefix sums)
  // W, `to` vertex major: the entries of vertex t are entryStart_[t] .. entryStart_[t+1]; each
  // names a cluster and where its weighted evaluation row (cluster size() values) starts.
  std::vector<std::size_t> entryStart_;
  std::vector<std::uint32_t> entryCluster_;
  std::vector<std::size_t> entryValues_;
  mesh::LargeArray<double> values_;
};

} // namespace systole::mapping
