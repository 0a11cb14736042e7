// The page of `fineplan view` (issue 15): one self-contained HTML file with
// three.js and its OrbitControls inlined (Debian's libjs-three, read at write
// time) and the scene of io/view_scene.h; nothing is loaded at view time.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace fineplan {

// three.js is not where it was looked for (what() says where, and the
// package that puts it there).
struct ViewerAssetsMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Where three.js is looked for: $FINEPLAN_THREE_DIR, else Debian's
// /usr/share/javascript/three (build/three.min.js and
// examples/js/controls/OrbitControls.js under it).
std::string three_directory();

// three.js and its OrbitControls, read from three_dir (three_directory());
// throws ViewerAssetsMissing.
struct ViewerAssets {
  std::string three, orbit;
};
ViewerAssets viewer_assets(const std::string& three_dir);

// The page for the scene.
std::string view_html(const nlohmann::json& scene, const ViewerAssets& assets);

}  // namespace fineplan
