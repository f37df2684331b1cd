// A house's appearance, drawn from its seed: wall paint per room (a house colour plus one or
// two accents, as people paint), floor materials as procedural textures (wood planks,
// tiles, carpet) chosen by room type, and a furniture palette (a wood, fabrics, appliance
// and counter colours). Every paint carries the plain colour name ("green", "white",
// "brown") that instructions use for objects painted with it.
#pragma once

#include "assets/scene.h"
#include "assets/scene_builder.h"
#include "scenes/floor_plan.h"
#include "scenes/rng.h"

#include <map>
#include <string>
#include <vector>

namespace emnav::scenes {

struct Paint {
  std::string name;                    // colour name: "white", "brown", ...
  assets::Vec3 rgb{0.8f, 0.8f, 0.8f};  // albedo multiplier (sRGB 0..1, as the renderer uses it)
  int texture = -1;                    // index into HouseStyle::textures, -1 for none
  float uv_metres = 1.0f;              // one texture repeat spans this many metres
};

enum class FloorKind { kWood, kTile, kCarpet };

// What covers a room's walls (`--walls textured`): paint, a wallpaper, or glazed tiles from the
// floor to `HouseStyle::tile_height` with paint above.
enum class WallFinish { kPaint, kWallpaper, kTiles };
const char* wallFinishName(WallFinish f);  // "paint", "wallpaper", "tiles"

struct HouseStyle {
  std::vector<assets::Texture> textures;  // wood, tile, carpet (128x128, tileable)
  Paint wall_base, wall_accent1, wall_accent2, ceiling;
  Paint wood_floor, tile_floor, carpet_floor;
  Paint wood, wood_dark;       // furniture woods
  std::vector<Paint> fabrics;  // 3 upholstery / bedding colours
  Paint appliance;             // fridge, stove, washing machine
  Paint counter_top;           // kitchen worktops
  Paint cabinet;               // kitchen / bathroom cabinet fronts
  bool carpet_bedrooms = true;
  bool tile_living = false;
  std::vector<Paint> room_walls;  // per room index, filled by assignRoomPaints
  std::vector<FloorKind> room_floors;
  // `--walls textured` only (paintWalls draws them, assignWallFinishes chooses per room; empty
  // otherwise, and every wall is paint): a wallpaper (`wallpaper.texture` holds its pattern) and
  // wall tiles (`wall_tiles`, up to tile_height above the floor).
  Paint wallpaper, wall_tiles;
  float tile_height = 0;
  std::vector<WallFinish> room_finishes;

  const Paint& floorPaint(FloorKind k) const;
};

// Wall paints: "saturated" draws the base and two accents from eleven colours, white-ish ones
// a little more often (the houses before there was a choice); "homes" paints as homes mostly
// are: white or off-white in about three houses of five, pale neutrals or pale tints in most
// of the rest, a full colour in one of twenty, and accent rooms in pale tints; "textured" paints
// as "homes" and papers or tiles some walls (assignWallFinishes).
HouseStyle makeHouseStyle(Rng& rng);
// Repaints the style's walls from `palette` ("homes", "textured"; "saturated" leaves them): drawn
// from its own rng, so that the rest of the style is the same draw.
void paintWalls(HouseStyle& style, const std::string& palette, Rng& rng);
const std::vector<std::string>& wallPaletteNames();  // "saturated", "homes", "textured"
// Chooses each room's wall paint and floor material.
void assignRoomPaints(HouseStyle& style, const FloorPlan& plan, Rng& rng);
// `--walls textured`: bathrooms and toilets tiled (most are: 85 %), to 1.2-2.1 m or to the
// ceiling; in two houses of five a wallpaper on some living rooms, bedrooms, dining rooms,
// offices and hallways (a third of them, at least one). A room's wall colour (what
// instructions name) becomes the paper's, or the tiles' when they rise to 1.5 m or more. Does
// nothing when paintWalls drew no finishes.
void assignWallFinishes(HouseStyle& style, const FloorPlan& plan, Rng& rng);

// Named colour families for furniture details (books, art, clothes) and painted furniture.
Paint namedPaint(const std::string& name, Rng& rng, float jitter = 0.04f);
const std::vector<std::string>& furnitureColorNames();

// Materials for a SceneBuilder, one per distinct paint (textures added on first use).
class MaterialCache {
 public:
  MaterialCache(assets::SceneBuilder& b, const HouseStyle& style) : b_(b), style_(style) {}
  int get(const Paint& p);

 private:
  assets::SceneBuilder& b_;
  const HouseStyle& style_;
  std::map<std::string, int> materials_;
  std::map<int, int> textures_;
};

}  // namespace emnav::scenes
