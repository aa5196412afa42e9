#include "WatchPoints.hpp"

#include "coupler/mesh/VertexIndex.hpp"
#include "common/Error.hpp"

namespace systole::io {

WatchPoints::WatchPoints(const config::OutputSettings& output, const std::string& dir,
                         const std::vector<scheme::CouplingData>& data,
                         const std::map<std::string, const mesh::Mesh*>& meshes) {
  for (const auto& w : output.watch) {
    const mesh::Mesh* mesh = meshes.at(w.mesh);
    Watch watch;
    watch.vertex = mesh::VertexIndex(*mesh).nearest(w.point.data());
    const std::string path = dir + "/" + config::watchFile(w.name);
    watch.out = std::make_unique<std::ofstream>(path);
    if (!*watch.out) throw Error("cannot write " + path);
    watch.out->precision(12);
    *watch.out << "window,time";
    for (const auto& d : data) {
      if (d.settings.fromMesh != w.mesh && d.settings.toMesh != w.mesh) continue;
      watch.columns.push_back({&d, d.settings.fromMesh == w.mesh});
      if (d.settings.dimension == 1) *watch.out << ',' << d.settings.data;
      else
        for (const char* axis : {"_x", "_y", "_z"}) *watch.out << ',' << d.settings.data << axis;
    }
    *watch.out << '\n';
    watches_.push_back(std::move(watch));
  }
}

void WatchPoints::write(long window, double time) {
  for (auto& w : watches_) {
    *w.out << window + 1 << ',' << time;
    for (const auto& c : w.columns) {
      const int dim = c.data->settings.dimension;
      if (c.onSource) {
        for (int k = 0; k < dim; ++k) *w.out << ',' << c.data->sent[dim * w.vertex + k];
      } else {
        const auto block = c.data->mappedForReader();
        for (int k = 0; k < dim; ++k) *w.out << ',' << block.values[dim * w.vertex + k];
      }
    }
    *w.out << '\n';
    w.out->flush();
  }
}

} // namespace systole::io
