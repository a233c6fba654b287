// The run-time files of the viewer and the snapshots (the top-level assets/ folder), found
// relative to the executable: <exe dir>/../share/rfem/assets, as installed and as copied into
// the build tree; $RFEM_ASSETS overrides. No GL.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace rfem::render {

/// The assets folder. Throws std::runtime_error naming where it looked when it is missing.
std::string assetsDirectory();

/// A colour map: stops (position in [0, 1], r, g, b), positions increasing from 0 to 1.
struct ColorMap {
    std::vector<std::array<float, 4>> stops;
    /// The colour at s in [0, 1] (clamped), linear between the stops.
    void colorAt(double s, float rgb[3]) const;
};

/// Reads a colormap.csv (comment lines '#', a header, then position,r,g,b rows). Throws
/// std::runtime_error naming the file and line when it is missing or malformed.
ColorMap loadColorMap(const std::string& path);

/// The colour map fieldColor() uses: the built-in copy of assets/colormap.csv until a
/// program loads the file (useColorMap).
const ColorMap& activeColorMap();
void useColorMap(const ColorMap& map);

/// Loads assets/colormap.csv into use; the message of the error it throws names the file.
void loadAssetsColorMap();

}  // namespace rfem::render
