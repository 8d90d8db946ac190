// Uniform rotation-invariant Local Binary Patterns, LBP^riu2_{P,R} of Ojala,
// Pietikäinen and Mäenpää (2002), at two radii: the multi-scale texture the
// paper's closing discussion (§6) asks for, chosen by `perception.texture:
// lbp_riu2_multiscale` in place of the 3x3 LBP of §3.1 step 2.
//
// For a centre g_c and P = 8 samples g_0..g_7 on the circle of radius R (px)
// around it, g_p at (R cos(2 pi p / P), -R sin(2 pi p / P)) (u right, v down:
// p = 0 is right, p = 2 up, circular order), s_p = 1 when g_p >= g_c (Ojala's
// s(x) = [x >= 0]). U = the number of 0/1 changes around the circle. The code is
// sum_p s_p (0..P) when U <= 2 (a "uniform" pattern: a spot, a flat patch, an
// edge, a corner, a line end), else P + 1: P + 2 = 10 codes per radius, each its
// own histogram bin. A flat patch is code P (all ones); turning the image by
// 90 degrees turns the samples by two places and leaves every code unchanged.
//
// Sampling: samples on the axes fall on pixels; the diagonal ones are bilinear
// in fixed point, each axis weight rounded to 1/64 (so the four weights sum to
// exactly 4096 and comparisons are exact integers: a flat patch gives exactly
// g_p = g_c). Radii 1 and 2 px: the diagonal sample of R = 1 blends the centre
// with its 3 neighbours toward the corner, that of R = 2 the 4 pixels at
// offsets 1..2. A pixel needs kRiu2Border_px of image on every side.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace lagr::perception {

inline constexpr int kRiu2Samples = 8;                  // P
inline constexpr int kRiu2Bins = kRiu2Samples + 2;      // codes 0..P uniform, P + 1 the rest
inline constexpr int kRiu2NonUniform = kRiu2Samples + 1;
inline constexpr int kRiu2Radii = 2;
inline constexpr std::array<int, kRiu2Radii> kRiu2Radius_px = {1, 2};
inline constexpr int kRiu2Border_px = 2;                // the largest radius

// The riu2 code of a sign pattern, bit p = s_p in circular order.
uint8_t Riu2CodeOfSigns(uint8_t signs);

// The sign pattern s_0..s_7 (bit p) of the radius kRiu2Radius_px[radius_index]
// around the intensity pixel `centre` of an image with row stride `stride`;
// kRiu2Border_px pixels must exist on every side of it.
uint8_t Riu2Signs(const uint8_t* centre, std::ptrdiff_t stride, int radius_index);

// The codes at both radii (Riu2CodeOfSigns of Riu2Signs).
std::array<uint8_t, kRiu2Radii> Riu2Codes(const uint8_t* centre, std::ptrdiff_t stride);

}  // namespace lagr::perception
