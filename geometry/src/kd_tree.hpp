#pragma once
// A CGAL kd-tree over point indices (EPICK), shared by the nearest-neighbour searches.

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_adapter.h>

#include <boost/property_map/property_map.hpp>
#include <vector>

#include "cgal_types.hpp"

namespace tsd::geometry::detail {

/// Maps an index to its point, so the tree stores indices into a point list.
struct IndexToPoint {
  using key_type = std::size_t;
  using value_type = Epick::Point_2;
  using reference = const Epick::Point_2&;
  using category = boost::readable_property_map_tag;
  const std::vector<Epick::Point_2>* points = nullptr;
  friend reference get(const IndexToPoint& m, std::size_t i) { return (*m.points)[i]; }
};

using KdTraitsBase = CGAL::Search_traits_2<Epick>;
using KdTraits = CGAL::Search_traits_adapter<std::size_t, IndexToPoint, KdTraitsBase>;
using KdDistance =
    CGAL::Distance_adapter<std::size_t, IndexToPoint, CGAL::Euclidean_distance<KdTraitsBase>>;
using KdSearch = CGAL::Orthogonal_k_neighbor_search<KdTraits, KdDistance>;
using KdTree = KdSearch::Tree;

}  // namespace tsd::geometry::detail
