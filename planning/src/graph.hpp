#pragma once
// The one graph type the planners search (Boost.Graph), and its Dijkstra wrapper.

#include <boost/graph/adjacency_list.hpp>

#include <vector>

namespace tsd::planning {

using WeightedGraph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

/// Vertices from `source` to `target` along a shortest path, or empty when unreachable.
/// Deterministic: ties resolve by Boost's vertex order.
std::vector<std::size_t> dijkstra_path(const WeightedGraph& g, std::size_t source,
                                       std::size_t target);

}  // namespace tsd::planning
