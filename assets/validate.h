// Checks an imported scene for input that cannot be a house in metres.
#pragma once

#include "assets/scene.h"

#include <string>
#include <vector>

namespace emnav::assets {

constexpr float kMaxSceneSize = 10000.0f;  // metres; larger is an error (wrong units or garbage)
constexpr float kSuspectLarge = 300.0f;    // metres; larger warns (centimetres? millimetres?)
constexpr float kSuspectSmall = 0.5f;      // metres; smaller warns (kilometres? a normalised model?)

// Throws emnav::Error("FILE: ...") for no triangles, non-finite vertices or a scene larger
// than kMaxSceneSize (the message suggests the --scale that would fix it). Appends
// suspected-unit warnings (with the fix) to `warnings`.
void validateScene(const Scene& scene, const std::string& file, std::vector<std::string>& warnings);

// The --scale that brings a scene of largest extent `size` metres to house size, or 0 if
// none of cm/mm/km fits.
float suggestScale(float size);

}  // namespace emnav::assets
