#pragma once
// The viewer's page, style and scripts, compiled into the program
// (experiment/viewer/, embedded by embed_assets.cmake; three.js and its
// OrbitControls from Debian's libjs-three).

#include <string_view>

namespace palpate::experiment::viewer_assets {

/// viewer.html: the page, with @TITLE@, @STYLE@, @THREE@, @ORBIT_CONTROLS@,
/// @DATA@ and @VIEWER@ to fill in.
extern const std::string_view kPage;
extern const std::string_view kStyle;
extern const std::string_view kViewerScript;
extern const std::string_view kThreeScript;
extern const std::string_view kOrbitControlsScript;

}  // namespace palpate::experiment::viewer_assets
