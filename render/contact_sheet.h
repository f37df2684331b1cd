// A 12 x 3 contact sheet of a 36-view panorama, laid out as people look around: columns are
// headings 0, 30, ..., 330 degrees from left to right, the top row looks up (+30 degrees,
// views 24-35), the middle row is the horizon (12-23), the bottom row looks down (-30,
// views 0-11). Cells are separated by `gap` pixels of dark grey.
#pragma once

#include "render/image.h"
#include "render/panorama.h"

#include <vector>

namespace emnav::render {

// Cell (column, row) of view v: column = v % 12, row = 2 - v / 12.
inline int contactSheetColumn(int view) { return view % kHeadings; }
inline int contactSheetRow(int view) { return kElevations - 1 - view / kHeadings; }

// `views`: 36 images (3 channels) of one size, in viewIndex order. labels: view index in the
// corner of each cell.
ImageRGB contactSheet(const std::vector<const ImageRGB*>& views, int gap = 2, bool labels = false);
ImageRGB contactSheet(const Panorama& pano, int gap = 2, bool labels = false);  // its RGB views

// Depth (metres) as a grey image for looking at: near is bright, `max_depth` and beyond
// dark, no depth black.
ImageRGB depthToRgb(const ImageF& depth, float max_depth = 10.0f);

}  // namespace emnav::render
