#pragma once
// The page's files from viewer/web/, embedded at build time (cmake/embed_assets.cmake writes
// assets.cpp from them).

namespace tsd::viewer::detail {

extern const char* const kPageHtml;   ///< web/page.html, with @TITLE@ … @SCRIPT@ to fill in
extern const char* const kReplayJs;   ///< web/replay.js
extern const char* const kReplayCss;  ///< web/replay.css

}  // namespace tsd::viewer::detail
