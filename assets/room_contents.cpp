#include "assets/room_contents.h"

#include "assets/room_outdoors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace emnav::assets {

namespace {

// Categories of the building itself, not furniture.
bool isBuildingPart(const std::string& c) {
  static const std::set<std::string> parts = {
      "unknown", "wall",    "floor",    "ceiling",  "door",    "window", "slab",    "roof",
      "railing", "column",  "beam",     "covering", "plate",   "member", "footing", "pile",
      "space",   "opening", "stairs",   "ramp",     "terrain", "light",  "lamp",    "chimney",
      "shading", "object",  "painting", "mirror",   "plant",   "rug",    "radiator"};
  return parts.count(c) > 0;
}

// Deeper than this, an outdoor platform is a terrace (balconies project a metre or two).
constexpr double kBalconyDepth = 2.5;
// A door this wide is for a car: house doors are at most 1.8 m (a double door), a single
// garage door 2.1 m or more.
constexpr float kGarageDoorWidth = 2.1f;
// Worktops (depth, height in metres), with the few centimetres exporters and users add; a kitchen
// has at least this much of them (a sink, a hob and the space between: the smallest kitchenettes).
constexpr double kWorktopDepth[2] = {0.55, 0.67}, kWorktopHeight[2] = {0.84, 1.02};
constexpr double kKitchenWorktop = 2.0;
// Every door needs its approach space (about 1.2 x 1.2 m) clear: a room of three doors or more
// with less floor than this per door is a way through, a hall, not a room to stay in.
constexpr double kHallAreaPerDoor = 3.0;
// Under this, a room nobody lives in is a cupboard: the smallest rooms people use (a WC) need
// their fixture, which would have said so.
constexpr double kCupboardArea = 2.5;

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const float len2 = ab.squaredNorm();
  const float t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (p - (a + t * ab)).norm();
}

// Doors whose centre lies within 0.4 m of the room's outline, on its storey; `widest` gets the
// widest one's width (its bounds' longer horizontal side).
int doorsOnOutline(const Scene& scene, const Region& r, float* widest = nullptr) {
  int n = 0;
  if (widest) *widest = 0;
  for (const Object& o : scene.objects) {
    if (o.bounds.empty() || scene.categories[std::size_t(o.category)] != "door") continue;
    const Vec3 c = o.bounds.center();
    if (c.z() < r.floor_z - 0.5f || c.z() > r.floor_z + r.height) continue;
    double d = 1e9;
    for (std::size_t i = 0, j = r.polygon.size() - 1; i < r.polygon.size(); j = i++)
      d = std::min(d, distanceToSegment(Vec2(c.x(), c.y()), r.polygon[j], r.polygon[i]));
    if (d >= 0.4) continue;
    ++n;
    if (widest) *widest = std::max({*widest, o.bounds.size().x(), o.bounds.size().y()});
  }
  return n;
}

// The width and length of the rectangle of the room's area and perimeter: a corridor's, turning
// or not, is narrow.
std::pair<double, double> equivalentRectangle(const Region& r) {
  double perimeter = 0;
  for (std::size_t i = 0, j = r.polygon.size() - 1; i < r.polygon.size(); j = i++)
    perimeter += (r.polygon[i] - r.polygon[j]).norm();
  const double half = perimeter / 2, area = r.area(), disc = std::max(0.0, half * half - 4 * area);
  const double w = (half - std::sqrt(disc)) / 2;
  return {w, half - w};
}

// The floor area the room's stairs take, from their bounds clipped to the room's.
double stairFootprint(const Scene& scene, int region) {
  const Region& r = scene.regions[std::size_t(region)];
  Vec2 lo = r.polygon[0], hi = r.polygon[0];
  for (const Vec2& p : r.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double a = 0;
  for (const Object& o : scene.objects) {
    if (o.region != region || o.bounds.empty() || scene.categories[std::size_t(o.category)] != "stairs") continue;
    const double w = std::min(hi.x(), o.bounds.max.x()) - std::max(lo.x(), o.bounds.min.x());
    const double d = std::min(hi.y(), o.bounds.max.y()) - std::max(lo.y(), o.bounds.min.y());
    a += std::max(0.0, w) * std::max(0.0, d);
  }
  return a;
}

// The length of worktop the room's pieces of no named use make: boxes as deep and high as kitchen
// worktops are built (EN 1116: 600 mm deep, 850-950 mm high; US counters 25 in). Homes drawn
// with plain boxes for their kitchen cabinets (Sweet Home 3D's texturable box) say no more.
double worktopLength(const Scene& scene, int region) {
  double run = 0;
  for (const Object& o : scene.objects) {
    const std::string& c = scene.categories[std::size_t(o.category)];
    if (o.region != region || o.bounds.empty() || (c != "furniture" && c != "cabinet")) continue;
    const Vec3 s = o.bounds.size();
    const double depth = std::min(s.x(), s.y()), length = std::max(s.x(), s.y());
    if (depth >= kWorktopDepth[0] && depth <= kWorktopDepth[1] && s.z() >= kWorktopHeight[0] &&
        s.z() <= kWorktopHeight[1])
      run += length;
  }
  return run;
}

// Whether the file draws the house's sanitary and kitchen fixtures anywhere: then a room it leaves
// empty is empty, not a room whose fixtures were left out (IFC models often hold no furniture).
bool drawsFixtures(const Scene& scene) {
  static const std::set<std::string> fixtures = {"toilet", "bathtub", "shower", "washbasin", "stove", "sink"};
  for (const Object& o : scene.objects)
    if (fixtures.count(scene.categories[std::size_t(o.category)])) return true;
  return false;
}

}  // namespace

int furnitureCount(const Scene& scene, int region) {
  int n = 0;
  for (const Object& o : scene.objects)
    if (o.region == region && !isBuildingPart(scene.categories[std::size_t(o.category)])) ++n;
  return n;
}

std::map<std::string, int> furnitureCategoryCounts(const Scene& scene, int region) {
  std::map<std::string, int> n;
  for (const Object& o : scene.objects) {
    const std::string& c = scene.categories[std::size_t(o.category)];
    if (o.region == region && !isBuildingPart(c)) ++n[c];
  }
  return n;
}

std::string roomTypeFromContents(const Scene& scene, int region) {
  const Region& r = scene.regions[std::size_t(region)];
  const std::map<std::string, int> n = furnitureCategoryCounts(scene, region);
  auto has = [&](const char* c) { return n.count(c) ? n.at(c) : 0; };
  const double area = r.area();
  const auto [width, length] = equivalentRectangle(r);
  if (isOutdoors(scene, region)) return width < kBalconyDepth ? "balcony" : "terrace";
  float widest_door = 0;
  const int doors = doorsOnOutline(scene, r, &widest_door);
  if (has("car") || widest_door >= kGarageDoorWidth) return "garage";
  if (has("bathtub") || has("shower")) return "bathroom";
  if (has("toilet")) return area < 4.0 ? "toilet" : "bathroom";
  const int cooking = has("stove") + has("fridge") + has("dishwasher") + has("sink") + (has("kitchen cabinet") >= 2);
  const bool lounging = has("sofa") || has("tv");
  if (cooking > 0 && !has("washbasin")) return lounging ? "living room" : "kitchen";
  if (has("washbasin") && !has("bed")) return "bathroom";
  if (has("bed")) return "bedroom";
  const int total = furnitureCount(scene, region);
  const int storage = has("wardrobe") + has("dresser") + has("shelf") + has("bookshelf") + has("cabinet") +
                      has("shoe rack") + has("coat rack") + has("laundry basket");
  if (total > 0 && storage == total && area < 8.0 && doors <= 1) return "closet";
  const int study = 2 * has("desk") + has("bookshelf");
  const int living =
      2 * (has("sofa") + has("tv") + has("fireplace") + has("piano")) + has("armchair") + has("coffee table");
  if ((has("desk") || has("bookshelf") >= 2) && study >= living) return "office";  // a desk, or a library
  if (living > 0) return "living room";
  if (has("dining table") && has("chair") + has("stool") >= 2) return "dining room";
  if (has("washing machine") || has("dryer")) return "laundry room";
  if (has("exercise machine")) return "gym";
  const double stair = stairFootprint(scene, region);
  if (stair >= 0.5 * area) return "stairs";
  if (width < 2.0 && length >= 2.5 * width && doors >= 3) return "hallway";
  if (stair > 0 && total == 0) return "hallway";  // stairs rise from halls and landings
  // What is left said nothing by its categories; its shape and its boxes still do.
  if (worktopLength(scene, region) >= kKitchenWorktop) return "kitchen";
  if (doors >= 3 && area < kHallAreaPerDoor * doors) return "hallway";
  if (total == 0 && doors <= 1 && area < kCupboardArea && drawsFixtures(scene)) return "closet";
  return "";
}

}  // namespace emnav::assets
