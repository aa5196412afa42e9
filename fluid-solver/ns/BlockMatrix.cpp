#include "fluid-solver/ns/BlockMatrix.hpp"

#include "common/Error.hpp"

#include <algorithm>

namespace systole::fluid::ns {

namespace {

// Reverse Cuthill–McKee order of a symmetric graph (each component from a low-degree node far
// from where a breadth-first search from its lowest-degree node ends).
std::vector<int> reverseCuthillMcKee(const std::vector<std::vector<int>>& neighbours) {
  const int n = static_cast<int>(neighbours.size());
  std::vector<int> order, level(n, -1);
  order.reserve(n);
  std::vector<int> byDegree(n);
  for (int a = 0; a < n; ++a) byDegree[a] = a;
  const auto degree = [&](int a) { return neighbours[a].size(); };
  std::stable_sort(byDegree.begin(), byDegree.end(),
                   [&](int a, int b) { return degree(a) < degree(b); });
  std::vector<char> placed(n, 0);
  const auto search = [&](int start, std::vector<int>& visit) { // BFS, neighbours by degree
    visit.assign(1, start);
    std::vector<char> seen(n, 0); // per component; the meshes have one
    seen[start] = 1;
    std::vector<int> next;
    for (std::size_t head = 0; head < visit.size(); ++head) {
      next.clear();
      for (const int b : neighbours[visit[head]])
        if (!seen[b] && !placed[b]) seen[b] = 1, next.push_back(b);
      std::stable_sort(next.begin(), next.end(), [&](int a, int b) { return degree(a) < degree(b); });
      visit.insert(visit.end(), next.begin(), next.end());
    }
  };
  std::vector<int> visit;
  for (const int first : byDegree) {
    if (placed[first]) continue;
    search(first, visit);
    search(visit.back(), visit); // restart from the far end: a narrower band
    for (const int a : visit) placed[a] = 1;
    order.insert(order.end(), visit.begin(), visit.end());
  }
  std::reverse(order.begin(), order.end());
  return order;
}

} // namespace

BlockMatrix::BlockMatrix(const std::vector<std::vector<int>>& neighbours, int fields)
    : fields_(fields) {
  const int n = static_cast<int>(neighbours.size());
  node_ = reverseCuthillMcKee(neighbours);
  position_.assign(n, -1);
  for (int r = 0; r < n; ++r) position_[node_[r]] = r;
  rowStart_.reserve(n + 1);
  rowStart_.push_back(0);
  for (int r = 0; r < n; ++r) {
    const auto begin = columns_.size();
    for (const int b : neighbours[node_[r]]) columns_.push_back(position_[b]);
    std::sort(columns_.begin() + begin, columns_.end());
    rowStart_.push_back(static_cast<int>(columns_.size()));
  }
  count_ = columns_.size() * fields_ * fields_;
  own_.assign(count_, 0.0);
  values_ = own_.data();
}

void BlockMatrix::useStorage(double* storage) {
  if (storage == values_) return;
  std::copy(values_, values_ + count_, storage);
  values_ = storage;
  own_.clear();
  own_.shrink_to_fit();
}

void BlockMatrix::detach() {
  if (values_ == own_.data() && !own_.empty()) return;
  own_.assign(values_, values_ + count_);
  values_ = own_.data();
}

int BlockMatrix::block(int a, int b) const {
  const int r = position_[a], c = position_[b];
  const auto begin = columns_.begin() + rowStart_[r], end = columns_.begin() + rowStart_[r + 1];
  const auto found = std::lower_bound(begin, end, c);
  if (found == end || *found != c)
    throw Error("fluid: block pattern misses a node coupling (internal error)");
  return static_cast<int>(found - columns_.begin());
}

void BlockMatrix::setZero() { std::fill(values_, values_ + count_, 0.0); }

namespace {

// y = A x with x and y node-interleaved in block-row order (xb[r·F + g]).
template <int F>
void multiplyFixed(const std::vector<int>& rowStart, const std::vector<int>& columns,
                   const double* values, const double* xb, double* yb, int n) {
  for (int r = 0; r < n; ++r) {
    double sum[F] = {};
    for (int k = rowStart[r]; k < rowStart[r + 1]; ++k) {
      const double* block = values + static_cast<std::size_t>(k) * F * F;
      const double* xc = xb + static_cast<std::size_t>(columns[k]) * F;
      for (int g = 0; g < F; ++g)
        for (int f = 0; f < F; ++f) sum[f] += block[g * F + f] * xc[g];
    }
    for (int f = 0; f < F; ++f) yb[static_cast<std::size_t>(r) * F + f] = sum[f];
  }
}

} // namespace

void BlockMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  const int n = nodes(), F = fields_;
  Eigen::VectorXd xb(rows()), yb = Eigen::VectorXd::Zero(rows());
  for (int f = 0; f < F; ++f)
    for (int a = 0; a < n; ++a) xb[static_cast<std::size_t>(position_[a]) * F + f] = x[f * n + a];
  if (F == 4) multiplyFixed<4>(rowStart_, columns_, values_, xb.data(), yb.data(), n);
  else if (F == 3) multiplyFixed<3>(rowStart_, columns_, values_, xb.data(), yb.data(), n);
  else
    for (int r = 0; r < n; ++r)
      for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k) {
        const double* block = values_ + static_cast<std::size_t>(k) * F * F;
        for (int g = 0; g < F; ++g)
          for (int f = 0; f < F; ++f) yb[r * F + f] += block[g * F + f] * xb[columns_[k] * F + g];
      }
  y.resize(rows());
  for (int f = 0; f < F; ++f)
    for (int a = 0; a < n; ++a) y[f * n + a] = yb[static_cast<std::size_t>(position_[a]) * F + f];
}

void BlockMatrix::setIdentityRow(int unknown, double diagonal) {
  const int n = nodes(), F = fields_, f = unknown / n, r = position_[unknown % n];
  for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k) {
    double* block = values_ + static_cast<std::size_t>(k) * F * F;
    for (int g = 0; g < F; ++g) block[g * F + f] = 0.0;
    if (columns_[k] == r) block[f * F + f] = diagonal;
  }
}

void BlockMatrix::appendRow(int unknown, std::vector<double>& out) const {
  const int n = nodes(), F = fields_, f = unknown / n, r = position_[unknown % n];
  for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k) {
    const double* block = values_ + static_cast<std::size_t>(k) * F * F;
    for (int g = 0; g < F; ++g) out.push_back(block[g * F + f]);
  }
}

double BlockMatrix::savedRowProduct(int unknown, const double*& row, const Eigen::VectorXd& x) const {
  const int n = nodes(), F = fields_, r = position_[unknown % n];
  double sum = 0.0;
  for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k)
    for (int g = 0; g < F; ++g) sum += *row++ * x[g * n + node_[columns_[k]]];
  return sum;
}

} // namespace systole::fluid::ns
