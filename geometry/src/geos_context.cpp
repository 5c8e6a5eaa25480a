#include "geos_context.hpp"

namespace tsd::geometry::detail {

GeosContext::GeosContext() : handle_(GEOS_init_r()) {
  GEOSContext_setErrorMessageHandler_r(handle_, &GeosContext::on_error, this);
  // GEOS's notices (e.g. "Ring Self-intersection at ...") are not errors: keep them quiet.
  GEOSContext_setNoticeMessageHandler_r(handle_, nullptr, nullptr);
}

GeosContext::~GeosContext() {
  GEOS_finish_r(handle_);
}

std::string GeosContext::take_error() {
  std::string e;
  e.swap(last_error_);
  return e;
}

void GeosContext::on_error(const char* message, void* self) {
  static_cast<GeosContext*>(self)->last_error_ = message != nullptr ? message : "";
}

}  // namespace tsd::geometry::detail
