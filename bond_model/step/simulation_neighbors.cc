// Neighbour search: a Verlet list with a skin, rebuilt from a cell grid when any sphere (or wall
// point) has moved far enough to bring a new pair within contact. Cost O(N) per build.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "bond_model/geometry/triangle_geometry.h"
#include "bond_model/step/cell_grid.h"
#include "bond_model/step/simulation.h"
#include "util/error.h"

namespace bpm {

// Triangles of one mesh wall binned in the wall's body frame (the mesh is rigid, so this is built
// once per run and queried with body-frame positions).
struct Simulation::MeshIndex {
  Vec3 lo = Vec3::Zero();
  double cell = 1.0;
  int n[3] = {1, 1, 1};
  std::vector<int> start, items;
  double reach = 0.0;  // m, largest distance of a vertex from the rotation point

  void Build(const TriMesh& mesh, double cell_size, const Vec3& rotation_point) {
    Vec3 hi = Vec3::Constant(-1e300);
    lo = Vec3::Constant(1e300);
    for (const Vec3& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      reach = std::max(reach, (v - rotation_point).norm());
    }
    cell = cell_size;
    const Vec3 ext = hi - lo;
    while ((std::floor(ext[0] / cell) + 1) * (std::floor(ext[1] / cell) + 1) *
               (std::floor(ext[2] / cell) + 1) > 2e6)
      cell *= 1.25;
    for (int a = 0; a < 3; ++a) n[a] = static_cast<int>(std::floor(ext[a] / cell)) + 1;
    const int ncell = n[0] * n[1] * n[2];
    std::vector<std::vector<int>> bins(ncell);
    for (int t = 0; t < static_cast<int>(mesh.size()); ++t) {
      Vec3 tlo = mesh.Vertex(t, 0), thi = tlo;
      for (int k = 1; k < 3; ++k) {
        tlo = tlo.cwiseMin(mesh.Vertex(t, k));
        thi = thi.cwiseMax(mesh.Vertex(t, k));
      }
      int a0[3], a1[3];
      Cell(tlo, a0);
      Cell(thi, a1);
      for (int z = a0[2]; z <= a1[2]; ++z)
        for (int y = a0[1]; y <= a1[1]; ++y)
          for (int x = a0[0]; x <= a1[0]; ++x) bins[(z * n[1] + y) * n[0] + x].push_back(t);
    }
    start.assign(ncell + 1, 0);
    for (int c = 0; c < ncell; ++c) start[c + 1] = start[c] + static_cast<int>(bins[c].size());
    items.clear();
    items.reserve(start[ncell]);
    for (auto& b : bins) items.insert(items.end(), b.begin(), b.end());
  }

  void Cell(const Vec3& p, int c[3]) const {
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo[a]) / cell)), 0, n[a] - 1);
  }

  // Triangles whose binned cells intersect the cube of half-width r around p, ascending, unique.
  void Query(const Vec3& p, double r, std::vector<int>* out) const {
    out->clear();
    int a0[3], a1[3];
    Cell(p - Vec3::Constant(r), a0);
    Cell(p + Vec3::Constant(r), a1);
    for (int a = 0; a < 3; ++a)  // entirely outside the mesh box on this axis
      if (p[a] + r < lo[a] || p[a] - r > lo[a] + n[a] * cell) return;
    for (int z = a0[2]; z <= a1[2]; ++z)
      for (int y = a0[1]; y <= a1[1]; ++y)
        for (int x = a0[0]; x <= a1[0]; ++x) {
          const int c = (z * n[1] + y) * n[0] + x;
          out->insert(out->end(), items.begin() + start[c], items.begin() + start[c + 1]);
        }
    std::sort(out->begin(), out->end());
    out->erase(std::unique(out->begin(), out->end()), out->end());
  }
};

// A degenerate triangle gets the zero normal (Eigen's normalized() of a zero vector): its plane
// distance is then 0, so the test never skips it.
std::vector<Simulation::TrianglePlane> Simulation::TrianglePlanes(const TriMesh& mesh) {
  std::vector<TrianglePlane> planes(mesh.size());
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const Vec3 a = mesh.Vertex(t, 0);
    const Vec3 n = (mesh.Vertex(t, 1) - a).cross(mesh.Vertex(t, 2) - a).normalized();
    planes[t] = {n, n.dot(a)};
  }
  return planes;
}

void Simulation::BuildMeshIndex() {
  mesh_index_.assign(walls_.size(), nullptr);
  tri_plane_.assign(walls_.size(), {});
  wall_reach_speed_ = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    double reach = 0.0;
    if (wall.type == WallType::kMesh) {
      auto index = std::make_shared<MeshIndex>();
      index->Build(*wall.mesh, 2.0 * max_radius_ + skin_, wall.motion.rotation_point);
      reach = index->reach;
      mesh_index_[w] = index;
      tri_plane_[w] = TrianglePlanes(*wall.mesh);
    }
    // A plane is tested every step against every sphere; only meshes need lists.
    if (wall.type == WallType::kMesh && !wall.hinge.enabled())
      wall_reach_speed_ = std::max(wall_reach_speed_, wall.motion.velocity.norm() +
                                                          std::abs(wall.motion.angular_speed) * reach);
  }
}

bool Simulation::NeedRebuild() const {
  const int n = p_.size();
  double dmax2 = 0.0;
#pragma omp parallel for if (Parallel()) schedule(static) reduction(max : dmax2)
  for (int i = 0; i < n; ++i) {
    if (!p_.active[i]) continue;
    dmax2 = std::max(dmax2, (p_.x[i] - x_at_build_[i]).squaredNorm());
  }
  return NeedRebuild(dmax2);
}

bool Simulation::NeedRebuild(double dmax2) const {
  const double dmax = std::sqrt(dmax2);
  double wall_move = wall_reach_speed_ * (time_ - wall_time_at_build_);
  // A hinged mesh has moved at most its reach times the angle it turned since the build.
  double hinge_move = 0.0;
  for (std::size_t w = 0; w < hinge_angle_at_build_.size(); ++w)
    if (walls_[w].hinge.enabled())
      hinge_move = std::max(hinge_move, mesh_index_[w]->reach * std::abs(walls_[w].hinge_angle -
                                                                         hinge_angle_at_build_[w]));
  wall_move += hinge_move;
  return 2.0 * dmax > skin_ || dmax + wall_move > skin_;
}

void Simulation::BuildNeighbors() {
  const double start = omp_get_wtime();
  const int n = p_.size();
  if (mesh_index_.size() != walls_.size() || builds_ == 0) BuildMeshIndex();
  CellGrid grid;
  grid.Build(p_.x, p_.active, 2.0 * max_radius_ + skin_);

  // Keep the old list to carry contact histories over (swapped into buffers kept between builds,
  // so that a build reuses their memory instead of allocating and faulting in new pages).
  old_start_.swap(pair_start_);
  old_j_.swap(pair_j_);
  old_hist_.swap(pair_hist_);
  old_touch_.swap(pair_touch_);
  const bool have_old = static_cast<int>(old_start_.size()) == n + 1;

  // Pass 1, chunks of kBuildChunk particles over the threads: each particle's partners j > i,
  // ascending, into its chunk's buffer (so the grid is searched once). Pass 2 copies them into
  // the list in particle order, with the old list's history. Both deterministic.
  constexpr int kBuildChunk = 64;
  const int nchunks = (n + kBuildChunk - 1) / kBuildChunk;
  if (static_cast<int>(build_chunks_.size()) < nchunks) build_chunks_.resize(nchunks);
  // pair_start_ (the buffer of the list before last, after the swap) first takes the counts.
  pair_start_.assign(n + 1, 0);
#pragma omp parallel for if (Parallel()) schedule(dynamic, 1)
  for (int c = 0; c < nchunks; ++c) {
    std::vector<int>& buf = build_chunks_[c];
    buf.clear();
    for (int i = c * kBuildChunk; i < std::min(n, (c + 1) * kBuildChunk); ++i) {
      if (!p_.active[i]) continue;
      const std::size_t first = buf.size();
      const Vec3 xi = p_.x[i];
      const double ri = p_.radius[i];
      const bool fixed_i = p_.fixed[i];
      grid.ForEachNear(xi, [&](int j) {
        if (j <= i) return;
        if (fixed_i && p_.fixed[j]) return;
        const double cut = ri + p_.radius[j] + skin_;
        if ((p_.x[j] - xi).squaredNorm() < cut * cut) buf.push_back(j);
      });
      // Ascending j, so that the list does not depend on the cell layout.
      std::sort(buf.begin() + static_cast<std::ptrdiff_t>(first), buf.end());
      pair_start_[i + 1] = static_cast<int>(buf.size() - first);
    }
  }
  for (int i = 0; i < n; ++i) pair_start_[i + 1] += pair_start_[i];
  const int np = pair_start_[n];
  pair_i_.resize(np);
  pair_j_.resize(np);
  pair_hist_.resize(np);
  pair_touch_.resize(np);
  pair_out_.resize(np);
  pair_rstar_.resize(np);
  pair_mstar_.resize(np);
#pragma omp parallel for if (Parallel()) schedule(dynamic, 1)
  for (int c = 0; c < nchunks; ++c) {
    const std::vector<int>& buf = build_chunks_[c];
    const int i0 = c * kBuildChunk, i1 = std::min(n, (c + 1) * kBuildChunk);
    int k = pair_start_[i0];
    for (std::size_t q = 0; q < buf.size(); ++q, ++k) pair_j_[k] = buf[q];
    for (int i = i0; i < i1; ++i) {
      const int b = pair_start_[i], e = pair_start_[i + 1];
      int o = have_old ? old_start_[i] : 0;
      const int oe = have_old ? old_start_[i + 1] : 0;
      for (int k2 = b; k2 < e; ++k2) {
        const int j = pair_j_[k2];
        pair_i_[k2] = i;
        // Both lists ascending in j: one merge walk finds the old pair (i, j), if any.
        while (o < oe && old_j_[o] < j) ++o;
        if (o < oe && old_j_[o] == j) {
          pair_hist_[k2] = old_hist_[o];
          pair_touch_[k2] = old_touch_[o];
        } else {
          pair_hist_[k2] = ContactHistory{};
          pair_touch_[k2] = 0;
        }
        pair_out_[k2] = PairOut{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
        // Effective radius and mass of the pair (the same expressions the pair pass had per step).
        const double rsum = p_.radius[i] + p_.radius[j];
        pair_rstar_[k2] = p_.radius[i] * p_.radius[j] / rsum;
        pair_mstar_[k2] = 1.0 / (p_.inv_mass[i] + p_.inv_mass[j]);
      }
    }
  }

  // Per-particle adjacency of the pairs where the particle is the second body, ascending (its own
  // pairs are contiguous from pair_start_ and come after these in pair order).
  adj_start_.assign(n + 1, 0);
  for (int k = 0; k < np; ++k) ++adj_start_[pair_j_[k] + 1];
  for (int i = 0; i < n; ++i) adj_start_[i + 1] += adj_start_[i];
  adj_.assign(adj_start_[n], 0);
  std::vector<int> fill(adj_start_.begin(), adj_start_.end() - 1);
  for (int k = 0; k < np; ++k) adj_[fill[pair_j_[k]]++] = k;

  // Mesh triangle candidates per particle (body-frame queries), into the chunks' buffers as the
  // pairs were, then copied in particle order.
  tri_start_.assign(n + 1, 0);
  bool any_mesh = false;
  for (const auto& index : mesh_index_) any_mesh = any_mesh || index != nullptr;
  if (any_mesh) {
    if (static_cast<int>(build_tri_chunks_.size()) < nchunks) build_tri_chunks_.resize(nchunks);
#pragma omp parallel if (Parallel())
    {
      std::vector<int> cand;
#pragma omp for schedule(dynamic, 1)
      for (int c = 0; c < nchunks; ++c) {
        auto& buf = build_tri_chunks_[c];
        buf.clear();
        for (int i = c * kBuildChunk; i < std::min(n, (c + 1) * kBuildChunk); ++i) {
          if (!p_.active[i] || p_.fixed[i]) continue;
          const std::size_t first = buf.size();
          const double reach = p_.radius[i] + skin_;
          for (std::size_t w = 0; w < walls_.size(); ++w) {
            if (!mesh_index_[w]) continue;
            const Wall& wall = walls_[w];
            const Vec3 xb = wall.ToBody(p_.x[i], time_);
            mesh_index_[w]->Query(xb, reach, &cand);
            for (int t : cand) {
              const TriMesh& m = *wall.mesh;
              const ClosestPoint cp = ClosestPointOnTriangle(xb, m.Vertex(t, 0), m.Vertex(t, 1),
                                                             m.Vertex(t, 2));
              if ((cp.point - xb).squaredNorm() < reach * reach)
                buf.emplace_back(static_cast<int>(w), t);
            }
          }
          tri_start_[i + 1] = static_cast<int>(buf.size() - first);
        }
      }
    }
  }
  for (int i = 0; i < n; ++i) tri_start_[i + 1] += tri_start_[i];
  tri_.resize(tri_start_[n]);
  if (any_mesh)
    for (int c = 0; c < nchunks; ++c)
      std::copy(build_tri_chunks_[c].begin(), build_tri_chunks_[c].end(),
                tri_.begin() + tri_start_[std::min(n, c * kBuildChunk)]);

  x_at_build_ = p_.x;
  wall_time_at_build_ = time_;
  hinge_angle_at_build_.assign(walls_.size(), 0.0);
  for (std::size_t w = 0; w < walls_.size(); ++w)
    hinge_angle_at_build_[w] = walls_[w].hinge_angle;
  ++builds_;
  build_seconds_ += omp_get_wtime() - start;
}

}  // namespace bpm
