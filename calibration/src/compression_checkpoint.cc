#include "calibration/compression_checkpoint.h"

#include <cstring>

#include "bond_model/sha256.h"

namespace bpm {
namespace {

void HashDoubles(Sha256* h, std::initializer_list<double> values) {
  for (double v : values) h->Update(&v, sizeof v);
}

}  // namespace

std::string CompressionRunKey(const Block& block, const BondParameters& b,
                              const CompressionOptions& o) {
  Sha256 h;
  for (const Vec3& x : block.positions) HashDoubles(&h, {x.x(), x.y(), x.z()});
  for (double r : block.radii) HashDoubles(&h, {r});
  for (const auto& p : block.bonds) h.Update(p.data(), sizeof(int) * 2);
  HashDoubles(&h, {b.normal_stiffness_per_area, b.shear_stiffness_per_area,
                   b.critical_normal_stress, b.critical_shear_stress, b.disk_radius,
                   b.disk_scale, b.contact_radius, b.contact_radius_scale, b.creation_time});
  HashDoubles(&h, {o.platen_speed, o.speed_factor, o.density_scale, o.trigger_force,
                   o.max_displacement, o.drop_fraction, o.sample_displacement, o.dt,
                   o.gravity ? 1.0 : 0.0,
                   o.method == CompressionMethod::kAccelerated ? 1.0 : 0.0});
  h.Update(o.platen_material);
  return "compress:" + h.HexDigest();
}

void SaveCompressionState(const CompressionResult& r, const CompressionLoopState& loop,
                          CheckpointData* c) {
  c->PutDoubles("compression.time", r.time_s);
  c->PutDoubles("compression.displacement", r.displacement_m);
  c->PutDoubles("compression.force", r.force_N);
  c->PutDouble("compression.peak_force", r.peak_force);
  c->PutDouble("compression.time_at_peak", r.time_at_peak);
  c->PutDouble("compression.displacement_at_peak", r.displacement_at_peak);
  c->PutDouble("compression.travel_at_trigger", loop.travel_at_trigger);
  c->PutDouble("compression.last_report", loop.last_report);
}

void RestoreCompressionState(const CheckpointData& c, CompressionResult* r,
                             CompressionLoopState* loop) {
  r->time_s = c.Doubles("compression.time");
  r->displacement_m = c.Doubles("compression.displacement");
  r->force_N = c.Doubles("compression.force");
  c.ExpectSize("compression.displacement", r->displacement_m.size(), r->time_s.size());
  c.ExpectSize("compression.force", r->force_N.size(), r->time_s.size());
  r->peak_force = c.Double("compression.peak_force");
  r->time_at_peak = c.Double("compression.time_at_peak");
  r->displacement_at_peak = c.Double("compression.displacement_at_peak");
  loop->travel_at_trigger = c.Double("compression.travel_at_trigger");
  loop->last_report = c.Double("compression.last_report");
}

}  // namespace bpm
