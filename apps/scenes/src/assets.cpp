// Draco decoding of the embedded assets; see assets.h.
#include "assets.h"

#include <draco/attributes/attribute_octahedron_transform.h>
#include <draco/attributes/attribute_quantization_transform.h>
#include <draco/compression/attributes/normal_compression_utils.h>
#include <draco/compression/decode.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <stdexcept>

namespace scenes {

namespace {

constexpr uint32_t kMaxPieceVertices = 65536;  // GL_UNSIGNED_SHORT indices

std::runtime_error asset_error(const Asset& a, const std::string& what) {
  return std::runtime_error("asset " + std::string(a.name) + " (" + std::to_string(a.drc.size()) + " bytes): " + what);
}

// One attribute of the decoded mesh, read per point into a piece. The
// decoder leaves quantised attributes quantised (SetSkipAttributeTransform
// in decode_pieces) and this class dequantises them, with the formulas of
// Draco's AttributeQuantizationTransform and its header-only
// OctahedronToolBox: this file is compiled with -ffp-contract=off, while a
// libdraco built with contraction (Debian's arm64 one) fuses q * delta + min
// into one FMA and decodes other bits than x86-64 and armel (docs/CROSS.md).
class Attribute {
 public:
  Attribute(const draco::Mesh& m, draco::GeometryAttribute::Type type, int components, const Asset& asset,
            const char* what, bool required)
      : att_(m.GetNamedAttribute(type)), components_(components), asset_(asset), what_(what) {
    const draco::AttributeTransformData* t = att_ ? att_->GetAttributeTransformData() : nullptr;
    if (t && t->transform_type() == draco::ATTRIBUTE_QUANTIZATION_TRANSFORM && att_->num_components() == components &&
        quantization_.InitFromAttribute(*att_)) {
      delta_ = quantization_.range() / static_cast<float>((1u << quantization_.quantization_bits()) - 1);
      return;
    }
    draco::AttributeOctahedronTransform octahedron;
    if (t && t->transform_type() == draco::ATTRIBUTE_OCTAHEDRON_TRANSFORM && components == 3 &&
        octahedron.InitFromAttribute(*att_) && octahedral_.SetQuantizationBits(octahedron.quantization_bits()))
      return;
    if (!t && att_ && att_->num_components() == components) return;
    if (att_ || required)
      throw asset_error(asset, std::string("no ") + std::to_string(components) + "-component " + what + " attribute");
    att_ = nullptr;  // optional and absent
  }
  bool present() const { return att_ != nullptr; }
  void append(draco::PointIndex p, std::vector<float>* out) const {
    if (!att_) return;
    out->resize(out->size() + components_);
    float* v = &*(out->end() - components_);
    int32_t q[3];
    bool ok;
    if (quantization_.is_initialized()) {
      ok = att_->ConvertValue<int32_t>(att_->mapped_index(p), components_, q);
      for (int c = 0; ok && c < components_; ++c) v[c] = static_cast<float>(q[c]) * delta_ + quantization_.min_value(c);
    } else if (octahedral_.IsInitialized()) {
      ok = att_->ConvertValue<int32_t>(att_->mapped_index(p), 2, q);
      if (ok) octahedral_.QuantizedOctahedralCoordsToUnitVector(q[0], q[1], v);
    } else {
      ok = att_->ConvertValue<float>(att_->mapped_index(p), v);
    }
    if (!ok)
      throw asset_error(asset_, std::string(what_) + " of point " + std::to_string(p.value()) +
                                    " does not convert to float");
  }

 private:
  const draco::PointAttribute* att_;
  int components_;
  const Asset& asset_;
  const char* what_;
  draco::AttributeQuantizationTransform quantization_;
  float delta_ = 0;
  draco::OctahedronToolBox octahedral_;
};

// Quantised normals come back close to, not exactly, unit length; the
// lighting (GL_NORMALIZE off) wants them unit.
void normalize_all(std::vector<float>* normals) {
  for (size_t i = 0; i < normals->size(); i += 3) {
    float* n = &(*normals)[i];
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
      for (int k = 0; k < 3; ++k) n[k] /= len;
  }
}

}  // namespace

std::vector<Mesh> decode_pieces(const Asset& asset) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(asset.drc.data()), asset.drc.size());
  draco::Decoder decoder;
  for (const auto t : {draco::GeometryAttribute::POSITION, draco::GeometryAttribute::NORMAL,
                       draco::GeometryAttribute::TEX_COORD})
    decoder.SetSkipAttributeTransform(t);  // Attribute dequantises
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) throw asset_error(asset, "Draco: " + decoded.status().error_msg_string());
  const std::unique_ptr<draco::Mesh> m = std::move(decoded).value();
  const Attribute position(*m, draco::GeometryAttribute::POSITION, 3, asset, "position", true);
  const Attribute normal(*m, draco::GeometryAttribute::NORMAL, 3, asset, "normal", true);
  const Attribute texcoord(*m, draco::GeometryAttribute::TEX_COORD, 2, asset, "texcoord", false);

  // A point belongs to the current piece when piece_of says so; its index
  // there is slot. A triangle that would take the piece past 65536
  // vertices starts the next one.
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> piece_of(m->num_points(), kNone);
  std::vector<uint16_t> slot(m->num_points(), 0);
  std::vector<Mesh> pieces(1);
  for (draco::FaceIndex f(0); f < m->num_faces(); ++f) {
    const draco::Mesh::Face& face = m->face(f);
    uint32_t current = static_cast<uint32_t>(pieces.size() - 1), missing = 0;
    for (int k = 0; k < 3; ++k) missing += piece_of[face[k].value()] != current;
    if (pieces.back().vertex_count() + missing > kMaxPieceVertices) {
      pieces.emplace_back();
      ++current;
    }
    Mesh& piece = pieces.back();
    for (int k = 0; k < 3; ++k) {
      const draco::PointIndex p = face[k];
      if (piece_of[p.value()] != current) {
        piece_of[p.value()] = current;
        slot[p.value()] = static_cast<uint16_t>(piece.vertex_count());
        position.append(p, &piece.position);
        normal.append(p, &piece.normal);
        texcoord.append(p, &piece.texcoord);
      }
      piece.index.push_back(slot[p.value()]);
    }
  }
  for (Mesh& piece : pieces) normalize_all(&piece.normal);
  return pieces;
}

Mesh decode_mesh(const Asset& asset) {
  std::vector<Mesh> pieces = decode_pieces(asset);
  if (pieces.size() != 1)
    throw asset_error(asset, std::to_string(pieces.size()) + " pieces of <= 65536 vertices where one mesh is drawn");
  return std::move(pieces.front());
}

}  // namespace scenes
