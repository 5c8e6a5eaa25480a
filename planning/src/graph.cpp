#include "graph.hpp"

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <algorithm>

namespace tsd::planning {

std::vector<std::size_t> dijkstra_path(const WeightedGraph& g, std::size_t source,
                                       std::size_t target) {
  const std::size_t n = boost::num_vertices(g);
  std::vector<std::size_t> pred(n);
  std::vector<double> dist(n);
  boost::dijkstra_shortest_paths(
      g, source,
      boost::predecessor_map(
          boost::make_iterator_property_map(pred.begin(), boost::get(boost::vertex_index, g)))
          .distance_map(
              boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, g))));
  if (target != source && pred[target] == target) return {};
  std::vector<std::size_t> path{target};
  while (path.back() != source) path.push_back(pred[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace tsd::planning
