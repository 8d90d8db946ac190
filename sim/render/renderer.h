// Renderer: draws the physics world for one pinhole camera, off-screen on
// OSMesa (llvmpipe), and reads back colour, metric depth and the true label
// image of the same pass.
//
// One pass into a framebuffer with two colour targets: RGBA8 colour and an
// RG16UI integer target holding (material id, TrueClass) of the surface that won
// the depth test, so labels match the colour pixel for pixel. A terrain
// pixel's class is the true map's class of its cell (sim/truth/ground_truth.h:
// slope, solid footprints and impassable vegetation included), so labels and
// map agree on the ground; canopies (OBSTACLE overhead, ignored by the map)
// are the one difference (docs/cameras.md). Depth is
// a 32-bit float buffer, linearized to metres along the optical axis.
//
// Lighting (sim/world/world.h Lighting): one sun with Lambert diffuse, the
// sky's diffuse light (the ambient term, scaled by sky_brightness, tinted by
// sky_color, raised by overcast) and a sky gradient. With shadows on, a
// shadow map of the static scene is drawn once per sun direction (an
// orthographic depth image seen from the sun, over the whole world) and kept
// between frames; each fragment of solids facing the sun (each blade vertex)
// then looks the sun up in it with two bilinear depth comparisons (a soft edge
// `shadow_softness_m` wide), so a frame pays only the look-ups. The terrain,
// most of a frame's pixels, looks up instead the same visibility baked per sun
// into a mipmapped 8-bit x, y texture as fine as the map (from straight
// above, at the finest terrain): one bilinear look-up in a level that suits the
// fragment's footprint, where a look-up in the large map misses llvmpipe's
// texture cache at a distance. The vehicle is not drawn, and so is not in the
// map; its shadow comes from a box given with each view (ShadowCaster, its
// chassis at that frame's pose: sim/render/shadow_caster.h) that every
// fragment facing the sun tests its sun ray against, a few ALU operations
// and no look-up. Appearance comes from seeded procedural
// textures (sim/render/procedural_texture.h) with per-instance colour jitter.
//
// Cost control (llvmpipe draws about 13 ms a frame at 320x240 without it): the
// terrain is chunked with distance-based levels of detail, vegetation is
// instanced blades grouped in tiles, both culled against the camera frustum,
// and distant grass tiles draw a uniform subset of their blades, broadened to
// keep the same coverage. Vegetation tiles are drawn near to far, after the
// solids and the opaque cores of dense brush (which stand in for its hidden
// interior blades), so early depth rejection skips shading what is behind.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/render/render_scene.h"
#include "sim/render/shadow_caster.h"
#include "sim/world/world.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::sim {

class GlContext;

struct RendererOptions {
  double near_m = 0.05;                 // near clip plane
  double far_m = 200.0;                 // far clip plane; beyond it is sky
  int texture_size_px = 256;            // procedural texture side (power of two)
  double ground_texture_m = 2.0;        // one ground texture tile spans this (m)
  double solid_texture_m = 1.0;         // on solids
  double ground_jitter_wavelength_m = 6.0;  // scale of ground colour variation
  double ambient = 0.4;                 // ambient share of the light, 0..1
  int terrain_chunk_cells = 32;         // terrain chunk side in grid cells (power of two)
  double terrain_lod_pixel_edge = 16.0; // coarsest on-screen triangle edge a chunk may have (px)
  double vegetation_tile_m = 4.0;       // blade tile side
  double grass_full_detail_m = 8.0;     // tiles nearer than this draw every blade
  // The same for patches with an opaque core: their blades are a band in front
  // of brush-textured boxes, so thinning shows the core, not the ground behind.
  double cored_full_detail_m = 4.0;
  double grass_min_fraction = 0.03;     // the thinnest a distant tile gets
  int64_t max_blades = 3'000'000;       // densities are thinned beyond this
  bool draw_vegetation = true;
  // Dense impassable patches: boundary band of blades + opaque core (render_scene.h).
  VegetationCoreOptions vegetation_cores;
  int shadow_map_px = 2048;             // shadow map side (and the ground visibility's), with shadows
  double shadow_softness_m = 0.06;      // width of a shadow's soft edge on the ground
  double shadow_bias_m = 0.04;          // depth bias against self-shadowing
  double ground_shadow_fragment_m = 0.0;  // terrain nearer: static shadow per pixel; farther: per vertex

  // Throws ConfigError naming the key and value.
  void Validate() const;
  static const Settings<RendererOptions>& Declaration();
};

// Per-pixel truth, rows top-down, the same size as the colour image.
struct LabelImage {
  int width = 0;
  int height = 0;
  std::vector<uint16_t> material_id;   // World::materials index, kSkyMaterialId for sky
  std::vector<TrueClass> true_class;
  // Why (TrueCause): the true map's cause on the ground (slope, drop, material,
  // or the footprint of a solid or brush seen on the ground), kSolid on solids,
  // kVegetation on impassable blades. Empty in images not from the renderer.
  std::vector<TrueCause> true_cause;

  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width + u; }
};

struct RenderedView {
  ImageRgb8 rgb;
  ImageF32 depth_m;  // along the optical axis; +infinity where sky
  LabelImage labels;
};

// What Render reads back besides colour. Leaving labels out also drops the
// label target from the pass (one colour target shaded instead of two);
// colour is the same either way.
struct RenderOutputs {
  bool depth = true;
  bool labels = true;
};

struct RenderStats {
  int terrain_chunks_drawn = 0;
  int vegetation_tiles_drawn = 0;
  int64_t blades_drawn = 0;
  int solid_instances = 0;  // drawn instances incl. vegetation core boxes
  int caster_draws = 0;     // draw calls with the shadow caster's test (where its shadow may fall)
};

class Renderer {
 public:
  // Builds the geometry and textures once and uploads them. The world and
  // heightfield are not referenced afterwards.
  Renderer(const World& world, const Heightfield& heightfield, const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the view of a camera at X_WC (OpenCV optical frame: x right, y down,
  // z forward) with pinhole intrinsics K. Level of detail is chosen from
  // `lod_origin_W` (default: the camera's position); a stereo pair passes its
  // midpoint so both eyes see the same blades. Outputs left out stay empty.
  // With shadows on, `caster` (the vehicle's box at this frame, never drawn)
  // shadows what the sun ray from a fragment meets it on, like the static
  // shadow; without shadows, or with no caster, it changes nothing.
  // Draw(0, ...) then ReadBack(0).
  RenderedView Render(const Eigen::Isometry3d& X_WC, const PinholeIntrinsics& K,
                      const std::optional<Eigen::Vector3d>& lod_origin_W = std::nullopt,
                      const RenderOutputs& outputs = {}, const std::optional<ShadowCaster>& caster = std::nullopt);

  // Rendering in two steps, so that several views are in flight: Draw issues a
  // view's draw calls into target `slot` (its own framebuffer) and returns
  // without waiting for the pixels; ReadBack(slot) waits for them and reads
  // them back. llvmpipe bins a view's triangles on the calling thread and
  // rasterizes on its own threads, so drawing view k + 1 while view k is
  // rasterized keeps both cores busy, in one context: the process-wide GL lock
  // (sim/render/gl_context.h) is held from the first Draw until the last view in
  // flight is read back, so no other context draws meanwhile. Hence a
  // renderer's views in flight are drawn and read back on one thread, and a
  // slot is read back before it is drawn again (std::logic_error otherwise);
  // slots are 0 to kMaxDrawSlots - 1. The pixels are those Render gives.
  static constexpr int kMaxDrawSlots = 8;
  void Draw(int slot, const Eigen::Isometry3d& X_WC, const PinholeIntrinsics& K,
            const std::optional<Eigen::Vector3d>& lod_origin_W = std::nullopt, const RenderOutputs& outputs = {},
            const std::optional<ShadowCaster>& caster = std::nullopt);
  RenderedView ReadBack(int slot);

  // The light of the views drawn from now on (the world's course.lighting at
  // construction). A new sun direction with shadows on redraws the shadow
  // map (about as costly as a few frames); only then. Not while views are in
  // flight (std::logic_error).
  void SetLighting(const Lighting& lighting);
  const Lighting& lighting() const;

  const RenderStats& last_stats() const { return stats_; }  // of the last Draw
  int64_t blade_count() const;
  int64_t blades_dropped_for_cores() const;
  int vegetation_core_boxes() const;
  double vegetation_thinning() const;
  const GlContext& context() const { return *context_; }
  const RendererOptions& options() const { return options_; }

 private:
  struct Gpu;
  void HoldGlForDraw();  // takes the GL lock for the first view in flight
  const RendererOptions options_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Gpu> gpu_;
  RenderStats stats_;
  std::unique_lock<std::mutex> gl_;  // held while views are in flight
  std::thread::id gl_holder_;
};

}  // namespace lagr::sim
