#include "common/fem/Partition.hpp"

#include <algorithm>
#include <numeric>

namespace systole::fem {
namespace {

struct Item {
  Eigen::Vector3d centre;
  int block, cell;
};

void bisect(std::vector<Item>::iterator begin, std::vector<Item>::iterator end, int firstPart,
            int parts, std::vector<std::vector<int>>& owner) {
  if (parts == 1) {
    for (auto it = begin; it != end; ++it) owner[it->block][it->cell] = firstPart;
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (auto it = begin; it != end; ++it) lo = lo.cwiseMin(it->centre), hi = hi.cwiseMax(it->centre);
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int left = parts / 2;
  const auto middle = begin + (end - begin) * left / parts;
  std::nth_element(begin, middle, end,
                   [axis](const Item& a, const Item& b) { return a.centre[axis] < b.centre[axis]; });
  bisect(begin, middle, firstPart, left, owner);
  bisect(middle, end, firstPart + left, parts - left, owner);
}

} // namespace

std::vector<std::vector<int>> partitionCells(const Mesh& mesh, int parts) {
  std::vector<std::vector<int>> owner(mesh.cells.size());
  std::vector<Item> items;
  for (int b = 0; b < static_cast<int>(mesh.cells.size()); ++b) {
    const auto& block = mesh.cells[b];
    owner[b].assign(block.size(), 0);
    for (int c = 0; c < block.size(); ++c) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int a = 0; a < cornerCountOf(block.type); ++a) centre += mesh.point(block.cell(c)[a]);
      items.push_back({centre / cornerCountOf(block.type), b, c});
    }
  }
  if (parts > 1 && !items.empty()) bisect(items.begin(), items.end(), 0, parts, owner);
  return owner;
}

} // namespace systole::fem
