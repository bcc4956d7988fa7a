#include "bond_model/io/run_h5_writer.h"

#include <cstdio>

#include "bond_model/io/hdf5_io.h"
#include "bond_model/io/run_h5_layout.h"

namespace bpm {
namespace {

bool IsStatic(const Wall& w) {
  return w.motion.velocity.isZero(0.0) && w.motion.angular_speed == 0.0;
}

struct ActiveParticles {
  std::vector<int> id, material, group;
  std::vector<Vec3> x, v, w, f;
  std::vector<double> radius;
  std::vector<int> row;  // per particle of the Simulation: its row in this frame, -1 if inactive
};

ActiveParticles GatherActive(const Particles& p) {
  ActiveParticles a;
  a.row.assign(p.size(), -1);
  for (int i = 0; i < p.size(); ++i) {
    if (!p.active[i]) continue;
    a.row[i] = static_cast<int>(a.id.size());
    a.id.push_back(i);
    a.material.push_back(p.material[i]);
    a.group.push_back(p.group[i]);
    a.x.push_back(p.x[i]);
    a.v.push_back(p.v[i]);
    a.w.push_back(p.w[i]);
    a.f.push_back(p.f[i]);
    a.radius.push_back(p.radius[i]);
  }
  return a;
}

// The bonds to draw in a frame: intact, both spheres in it; as pairs of the frame's rows (the
// point indices of the XDMF particle grid), flattened.
std::vector<int> IntactBondRows(const std::vector<BondState>& bonds, const std::vector<int>& row) {
  std::vector<int> rows;
  for (const BondState& b : bonds)
    if (!b.broken && row[b.i] >= 0 && row[b.j] >= 0) rows.insert(rows.end(), {row[b.i], row[b.j]});
  return rows;
}

}  // namespace

std::string FrameName(int index) {
  char name[16];
  std::snprintf(name, sizeof(name), "%06d", index);
  return name;
}

RunH5Writer::RunH5Writer(const std::filesystem::path& path, const Simulation& sim,
                         const std::string& command, std::vector<std::string> wall_keys,
                         bool wall_meshes)
    : file_(path.string(), H5F_ACC_TRUNC),
      wall_keys_(std::move(wall_keys)),
      wall_meshes_(wall_meshes),
      static_wall_vertices_(sim.walls().size()) {
  WriteRunH5Root(file_, command, sim.options().dt);
  h5::CreateGroup(file_, "/frames");
  if (wall_meshes_) h5::CreateGroup(file_, "/walls");
  file_->flush(H5F_SCOPE_GLOBAL);
}

XdmfFrame RunH5Writer::WriteFrame(int index, const Simulation& sim) {
  const std::string name = "/frames/" + FrameName(index);
  H5::Group g = h5::CreateGroup(file_, name);
  h5::SetAttribute(g, "time", sim.time());
  h5::SetAttribute(g, "step", sim.step_count());
  const ActiveParticles a = GatherActive(sim.particles());
  h5::WriteInts(g, "id", a.id, "1");
  h5::WriteVec3s(g, "position", a.x, "m");
  h5::WriteVec3s(g, "velocity", a.v, "m/s");
  h5::WriteVec3s(g, "angular_velocity", a.w, "rad/s");
  h5::WriteDoubles(g, "radius", a.radius, "m");
  h5::WriteInts(g, "material", a.material, "1");
  h5::WriteVec3s(g, "force", a.f, "N");
  h5::WriteInts(g, "group", a.group, "1");
  WriteVertexIndex(g, name, a.id.size());
  XdmfFrame frame{sim.time(), name, static_cast<long long>(a.id.size()), {}};
  frame.group_ids = true;
  frame.bonds = WriteIntactBonds(g, name, IntactBondRows(sim.bonds(), a.row));
  if (wall_meshes_) {
    H5::Group walls = h5::CreateGroup(g, "walls");
    for (int k = 0; k < static_cast<int>(sim.walls().size()); ++k)
      if (sim.walls()[k].type == WallType::kMesh)
        frame.meshes.push_back(WriteWallMesh(walls, name, k, sim));
  }
  file_->flush(H5F_SCOPE_GLOBAL);
  return frame;
}

// Polyvertex connectivity 0..N-1 for the XDMF readers: written when N changes, hard-linked from
// the previous frame otherwise.
void RunH5Writer::WriteVertexIndex(const H5::Group& frame, const std::string& frame_name,
                                   std::size_t n) {
  if (!vertex_index_.empty() && vertex_index_size_ == n) {
    h5::HardLink(file_, vertex_index_, frame_name + "/vertex_index");
    return;
  }
  std::vector<int> index(n);
  for (std::size_t k = 0; k < n; ++k) index[k] = static_cast<int>(k);
  h5::WriteInts(frame, "vertex_index", index, "1");
  vertex_index_ = frame_name + "/vertex_index";
  vertex_index_size_ = n;
}

// The intact bonds as (B, 2) rows: hard-linked from the previous frame's when equal (no bond
// broke and no sphere came or went), so a run with a quiet bond network stores them once.
long long RunH5Writer::WriteIntactBonds(const H5::Group& frame, const std::string& frame_name,
                                        std::vector<int> rows) {
  const long long count = static_cast<long long>(rows.size() / 2);
  if (!intact_bonds_.empty() && rows == intact_bond_rows_) {
    h5::HardLink(file_, intact_bonds_, frame_name + "/intact_bonds");
    return count;
  }
  h5::WriteInts(frame, "intact_bonds", rows, {rows.size() / 2, 2}, "1");
  intact_bonds_ = frame_name + "/intact_bonds";
  intact_bond_rows_ = std::move(rows);
  return count;
}

// The wall's triangles are written once, under /walls/<key>/triangles, and hard-linked into
// each frame; its vertices are the reference vertices moved by Wall::ToWorld at the frame's
// time (and hard-linked too when the wall never moves).
XdmfMesh RunH5Writer::WriteWallMesh(const H5::Group& frame_walls, const std::string& frame_name,
                                    int k, const Simulation& sim) {
  const Wall& wall = sim.walls()[k];
  const TriMesh& mesh = *wall.mesh;
  const std::string key = wall_keys_[k];
  const std::string group = frame_name + "/walls/" + key;
  H5::Group g = h5::CreateGroup(frame_walls, key);
  const std::string shared = "/walls/" + key;
  if (!file_->nameExists(shared)) {
    H5::Group s = h5::CreateGroup(file_, shared);
    std::vector<int> tris;
    for (const auto& t : mesh.triangles) tris.insert(tris.end(), t.begin(), t.end());
    h5::WriteInts(s, "triangles", tris, {mesh.triangles.size(), 3}, "1");
  }
  h5::HardLink(file_, shared + "/triangles", group + "/triangles");
  if (!static_wall_vertices_[k].empty()) {
    h5::HardLink(file_, static_wall_vertices_[k], group + "/vertices");
  } else {
    std::vector<Vec3> world;
    world.reserve(mesh.vertices.size());
    for (const Vec3& x0 : mesh.vertices) world.push_back(wall.ToWorld(x0, sim.time()));
    h5::WriteVec3s(g, "vertices", world, "m");
    if (IsStatic(wall)) static_wall_vertices_[k] = group + "/vertices";
  }
  return {wall.name.empty() ? key : wall.name, group, static_cast<long long>(mesh.vertices.size()),
          static_cast<long long>(mesh.triangles.size())};
}

void RunH5Writer::AppendSeries(const Simulation& sim) {
  time_.push_back(sim.time());
  kinetic_energy_.push_back(sim.kinetic_energy());
  bond_energy_.push_back(sim.bond_energy());
  contacts_.push_back(sim.contact_count());
  broken_bonds_.push_back(sim.broken_bond_count());
  for (const WallLoad& load : sim.wall_loads()) {
    wall_force_.push_back(load.force);
    wall_torque_.push_back(load.torque);
  }
}

void RunH5Writer::WriteBonds(const Simulation& sim) {
  H5::Group g = h5::CreateGroup(file_, "/bonds");
  std::vector<int> pairs;
  std::vector<double> radius, normal, twist;
  std::vector<std::uint8_t> broken;
  std::vector<Vec3> shear, bending;
  for (const BondState& b : sim.bonds()) {
    pairs.insert(pairs.end(), {b.i, b.j});
    radius.push_back(b.disk_radius);
    broken.push_back(b.broken ? 1 : 0);
    normal.push_back(b.normal_force);
    shear.push_back(b.shear_force);
    twist.push_back(b.twist_moment);
    bending.push_back(b.bending_moment);
  }
  h5::WriteInts(g, "pairs", pairs, {sim.bonds().size(), 2}, "1");
  h5::WriteDoubles(g, "disk_radius", radius, "m");
  h5::WriteBytes(g, "broken", broken, {broken.size()}, "1");
  h5::WriteDoubles(g, "normal_force", normal, "N");
  h5::WriteVec3s(g, "shear_force", shear, "N");
  h5::WriteDoubles(g, "twist_moment", twist, "N m");
  h5::WriteVec3s(g, "bending_moment", bending, "N m");
}

void RunH5Writer::WriteBreakage(const Simulation& sim) {
  H5::Group g = h5::CreateGroup(file_, "/breakage");
  std::vector<double> time, sigma, tau;
  std::vector<int> bond, i, j;
  std::vector<Vec3> position;
  std::vector<std::uint8_t> mode;
  for (const BreakageEvent& e : sim.breakage_log()) {
    time.push_back(e.time);
    bond.push_back(e.bond);
    i.push_back(e.i);
    j.push_back(e.j);
    position.push_back(e.position);
    mode.push_back(static_cast<std::uint8_t>(e.mode));
    sigma.push_back(e.sigma);
    tau.push_back(e.tau);
  }
  h5::WriteDoubles(g, "time", time, "s");
  h5::WriteInts(g, "bond", bond, "1");
  h5::WriteInts(g, "i", i, "1");
  h5::WriteInts(g, "j", j, "1");
  h5::WriteVec3s(g, "position", position, "m");
  h5::WriteBytes(g, "mode", mode, {mode.size()}, "1");
  h5::SetAttribute(g.openDataSet("mode"), "meaning",
                   std::string("1 = tension_bending, 2 = shear_twist"));
  h5::WriteDoubles(g, "sigma", sigma, "Pa");
  h5::WriteDoubles(g, "tau", tau, "Pa");
}

static std::vector<double> Flatten(const std::vector<Vec3>& v) {
  std::vector<double> flat;
  for (const Vec3& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  return flat;
}

void RunH5Writer::WriteWalls(const Simulation& sim) {
  H5::Group g = wall_meshes_ ? file_->openGroup("/walls") : h5::CreateGroup(file_, "/walls");
  std::vector<std::string> names;
  for (const Wall& w : sim.walls()) names.push_back(w.name);
  h5::SetAttribute(g, "names", names);
  h5::SetAttribute(g, "keys", wall_keys_);
  const std::vector<hsize_t> dims = {time_.size(), sim.walls().size(), 3};
  h5::WriteDoubles(g, "time", time_, "s");
  h5::WriteDoubles(g, "force", Flatten(wall_force_), dims, "N");
  h5::WriteDoubles(g, "torque", Flatten(wall_torque_), dims, "N m");
}

void RunH5Writer::WriteTimeSeries() {
  H5::Group g = h5::CreateGroup(file_, "/timeseries");
  h5::WriteDoubles(g, "time", time_, "s");
  h5::WriteDoubles(g, "kinetic_energy", kinetic_energy_, "J");
  h5::WriteDoubles(g, "bond_energy", bond_energy_, "J");
  h5::WriteInts(g, "contacts", contacts_, "1");
  h5::WriteInts(g, "broken_bonds", broken_bonds_, "1");
}

void RunH5Writer::Finish(const Simulation& sim, int frame_count,
                         const std::vector<RunH5Table>& extra) {
  WriteBonds(sim);
  WriteBreakage(sim);
  WriteWalls(sim);
  WriteTimeSeries();
  WriteRunH5Tables(file_, extra);
  MarkRunH5Complete(file_, frame_count);
  file_->flush(H5F_SCOPE_GLOBAL);
  file_.Close();
}

}  // namespace bpm
