#pragma once
// The coordinate reference system both GeoJSON outputs declare (the route and the nav2 graph).

namespace tsd::planning::detail {

/// The "crs" member, as GDAL and QGIS read it: EPSG:3857, the one nav2's own route graphs
/// declare. Coordinates stay metres of the robot's map frame; at the CRS's origin its scale is
/// exactly 1, so QGIS measures them as metres (docs/maps.md). Not a place on Earth.
inline constexpr const char* kGeoJsonCrs =
    R"({"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::3857"}})";

}  // namespace tsd::planning::detail
