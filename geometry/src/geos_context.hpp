#pragma once
// RAII around a reentrant GEOS context that captures GEOS's last error message, so a failing
// call can be reported in one line instead of printed by GEOS's default handler.

#include <geos_c.h>

#include <memory>
#include <string>

namespace tsd::geometry::detail {

class GeosContext {
 public:
  GeosContext();
  ~GeosContext();
  GeosContext(const GeosContext&) = delete;
  GeosContext& operator=(const GeosContext&) = delete;

  GEOSContextHandle_t get() const { return handle_; }
  /// The last error GEOS reported on this context ("" when none), then cleared.
  std::string take_error();

 private:
  static void on_error(const char* message, void* self);
  GEOSContextHandle_t handle_;
  std::string last_error_;
};

/// Owns a GEOSGeometry of a context.
struct GeomDeleter {
  GEOSContextHandle_t ctx;
  void operator()(GEOSGeometry* g) const { GEOSGeom_destroy_r(ctx, g); }
};
using GeomPtr = std::unique_ptr<GEOSGeometry, GeomDeleter>;

/// Owns a prepared geometry of a context.
struct PreparedDeleter {
  GEOSContextHandle_t ctx;
  void operator()(const GEOSPreparedGeometry* g) const { GEOSPreparedGeom_destroy_r(ctx, g); }
};
using PreparedPtr = std::unique_ptr<const GEOSPreparedGeometry, PreparedDeleter>;

}  // namespace tsd::geometry::detail
