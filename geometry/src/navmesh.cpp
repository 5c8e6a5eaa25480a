#include "tsd/geometry/navmesh.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>

#include "cgal_types.hpp"

namespace tsd::geometry {
namespace {

using detail::Epick;

struct FaceInfo {
  int nesting = -1;  ///< how many constraints separate the face from the infinite face
  int id = -1;       ///< index into NavMesh::triangles() for faces in the domain
  bool in_domain() const { return nesting % 2 == 1; }
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Epick>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Epick>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Epick, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epick, Tds, CGAL::Exact_predicates_tag>;

/// Flood fill from `start` without crossing constraints, as in CGAL's polygon-triangulation
/// example: faces reached across an odd number of rings are inside the polygon.
void mark_region(Cdt& cdt, Cdt::Face_handle start, int nesting, std::deque<Cdt::Edge>& border) {
  std::deque<Cdt::Face_handle> queue{start};
  while (!queue.empty()) {
    Cdt::Face_handle f = queue.front();
    queue.pop_front();
    if (f->info().nesting != -1) continue;
    f->info().nesting = nesting;
    for (int i = 0; i < 3; ++i) {
      Cdt::Face_handle n = f->neighbor(i);
      if (n->info().nesting != -1) continue;
      if (cdt.is_constrained(Cdt::Edge(f, i))) {
        border.emplace_back(f, i);
      } else {
        queue.push_back(n);
      }
    }
  }
}

void mark_domain(Cdt& cdt) {
  std::deque<Cdt::Edge> border;
  mark_region(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) mark_region(cdt, n, e.first->info().nesting + 1, border);
  }
}

}  // namespace

struct NavMesh::Impl {
  Cdt cdt;
};

NavMesh::NavMesh(const PolygonData& polygon) : impl_(std::make_unique<Impl>()) {
  Cdt& cdt = impl_->cdt;
  for (std::size_t r = 0; r < polygon.ring_count(); ++r) {
    const Ring& ring = polygon.ring(r);
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(ring.size());
    for (Vec2 p : ring) {
      Cdt::Vertex_handle v = cdt.insert(detail::to_epick(p));
      handles.push_back(v);
    }
    for (std::size_t i = 0; i < handles.size(); ++i) {
      if (handles[i] != handles[(i + 1) % handles.size()]) {
        cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
      }
    }
  }
  mark_domain(cdt);
  // Index every vertex, including any the constraints created where rings touch.
  for (Cdt::Vertex_handle v : cdt.finite_vertex_handles()) {
    v->info() = static_cast<int>(vertices_.size());
    vertices_.push_back({v->point().x(), v->point().y()});
  }

  for (Cdt::Face_handle f : cdt.finite_face_handles()) {
    if (f->info().in_domain()) {
      f->info().id = static_cast<int>(triangles_.size());
      triangles_.emplace_back();
    }
  }
  for (Cdt::Face_handle f : cdt.finite_face_handles()) {
    if (!f->info().in_domain()) continue;
    NavTriangle& t = triangles_[static_cast<std::size_t>(f->info().id)];
    for (int i = 0; i < 3; ++i) {
      t.vertex[static_cast<std::size_t>(i)] = f->vertex(i)->info();
      Cdt::Face_handle n = f->neighbor(i);
      const bool open = !cdt.is_infinite(n) && n->info().in_domain() && !cdt.is_constrained({f, i});
      t.neighbor[static_cast<std::size_t>(i)] = open ? n->info().id : -1;
    }
  }
}

NavMesh::~NavMesh() = default;

int NavMesh::locate(Vec2 p) const {
  const Cdt& cdt = impl_->cdt;
  Cdt::Locate_type lt{};
  int li = 0;
  Cdt::Face_handle f = cdt.locate(detail::to_epick(p), lt, li);
  if (f == nullptr || cdt.is_infinite(f) || !f->info().in_domain()) {
    // On an edge or vertex the located face may be outside: try the faces around it.
    if (lt == Cdt::EDGE && f != nullptr) {
      Cdt::Face_handle n = f->neighbor(li);
      if (!cdt.is_infinite(n) && n->info().in_domain()) return n->info().id;
    }
    if (lt == Cdt::VERTEX && f != nullptr) {
      auto fc = cdt.incident_faces(f->vertex(li));
      const auto done = fc;
      do {
        if (!cdt.is_infinite(fc) && fc->info().in_domain()) return fc->info().id;
      } while (++fc != done);
    }
    return -1;
  }
  return f->info().id;
}

}  // namespace tsd::geometry
