// The tolerance classes of the conformance scenes and why each threshold is
// what it is. Every scene names one of these (scene.h); a new class needs an
// argument from the difference between the two pipelines, not from a run.
//
// The differences that matter (docs/rasterizer.md for ours; llvmpipe's
// lp_setup/lp_rast and gallivm for Mesa):
// - coverage: both sample at pixel centres with the same fill rule (the
//   model follows llvmpipe's: bottom-left in GL window coordinates), and
//   aliased points and lines follow llvmpipe's rules; but we snap vertices
//   to 1/16 pixel (subpixel_bits 4) and llvmpipe to 1/256, so a pixel whose
//   centre is within 1/32 pixel of an edge can flip: on average 1 in 16
//   edge pixels, each a whole colour step;
// - colour: we interpolate in screen space with 8 fraction bits and round
//   the gradient; llvmpipe interpolates in float, perspective-correct;
// - texture: we compute s, t with 16 fraction bits, bilinear weights and
//   LOD per pixel (8 fraction bits); llvmpipe takes 8-bit weights and one
//   LOD per 2x2 quad;
// - fog: our factor is computed per vertex and interpolated; Mesa's fixed-
//   function fragment program evaluates EXP/EXP2 per fragment;
// - smooth points and lines: coverage is computed by different formulas
//   (ours: distance to the centre / axis; Mesa: the draw module's aapoint
//   and aaline stages), so only their rims differ.
#include "scene.h"

namespace conform {

// Exact scenes use colours that are whole bytes (glColor4ub, k/255): a float
// like 0.3 or 0.9 times 255 is a x.5 tie, which llvmpipe's fast float-to-
// unorm conversion and our exact rounding break differently.
const Tolerance kExact{"exact", INFINITY, 0, 0.0,
                       "integer-only path (clears, scissor, masks, flat colours on pixel-aligned rectangles): "
                       "both stacks must produce the same bytes"};
// 2% of a 64x64 frame is 80 pixels, about twice the edge pixels expected to
// flip (1 in 16 of the ~600 edge pixels of a few triangles); a flipped pixel
// costs a whole colour step, so PSNR 20 dB is what 2% at full step leaves.
// Interior pixels may differ by the float-to-8-bit rounding of the colour.
const Tolerance kEdges{"edges", 20.0, 2, 0.02,
                       "flat colours with arbitrary edges: 1/16 vs 1/256 pixel vertex snapping flips pixels "
                       "whose centre is within 1/32 pixel of an edge"};
const Tolerance kSmooth{"smooth", 24.0, 3, 0.03,
                        "Gouraud colour on affine geometry: 8-bit screen-space interpolation with a rounded "
                        "gradient vs float; interior within 3 steps, edges as for 'edges'"};
// Screen-space colour across a triangle whose far/near depth ratio is r is
// off by up to (sqrt(r) - 1) / (sqrt(r) + 1) of its colour range, i.e. 27%
// (68 steps) for r = 3, falling to 0 at the edges: most interior pixels
// may differ by more than 12; the RMS error stays near a third of the
// maximum, which PSNR 18 dB bounds.
const Tolerance kPerspective{"perspective", 18.0, 12, 0.6,
                             "colour interpolated in screen space (ours) vs perspective-correct (Mesa) on "
                             "triangles with a far/near depth ratio up to 3"};
const Tolerance kLit{"lit", 24.0, 3, 0.04,
                     "per-vertex lighting in float on both stacks, rounded to 8 bits and interpolated as "
                     "'smooth'; silhouettes as 'edges'"};
const Tolerance kTexelConvert{"texel_convert", 40.0, 1, 0.0,
                              "nearest texels with texel edges between pixel centres (same texel chosen); "
                              "4/5/6-bit channels widened to 8 bits by replication vs round(x*255/max)"};
const Tolerance kTexFiltered{"tex_filtered", 26.0, 4, 0.05,
                             "bilinear filtering: 16 vs 8 fraction bits in the weights, plus edges"};
const Tolerance kMipmap{"mipmap", 18.0, 24, 0.25,
                        "LOD per pixel with 8 fraction bits (ours) vs one approximate LOD per 2x2 quad "
                        "(llvmpipe): mip level and trilinear weight differ near level boundaries"};
const Tolerance kFog{"fog", 22.0, 10, 0.15,
                     "fog factor per vertex interpolated in screen space (ours) vs per fragment (Mesa)"};
const Tolerance kAntialiased{"antialiased", 16.0, 64, 0.15,
                             "smooth point and line coverage by different formulas: the rims differ, "
                             "the cores agree"};
const Tolerance kDither{"dither", 28.0, 8, 1.0,
                        "RGB565 with dithering: ours applies a 4x4 Bayer offset, llvmpipe does not dither; "
                        "any pixel may be one 5-bit step (8 in 8-bit) apart"};
const Tolerance kSkinned{"skinned", 20.0, 3, 0.03,
                         "OES_matrix_palette on ours vs the same vertices skinned on the CPU in float on Mesa: "
                         "vertex positions agree to float rounding; edges as 'edges'"};

std::span<const Tolerance* const> all_tolerances() {
  static const Tolerance* const kAll[] = {&kExact,        &kEdges,        &kSmooth,  &kPerspective, &kLit,
                                          &kTexelConvert, &kTexFiltered,  &kMipmap,  &kFog,         &kAntialiased,
                                          &kDither,       &kSkinned};
  return kAll;
}

}  // namespace conform
