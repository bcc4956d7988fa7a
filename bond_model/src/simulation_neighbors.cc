// Neighbour search: a Verlet list with a skin, rebuilt from a cell grid when any sphere (or wall
// point) has moved far enough to bring a new pair within contact. Cost O(N) per build.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "bond_model/cell_grid.h"
#include "bond_model/error.h"
#include "bond_model/simulation.h"
#include "bond_model/triangle_geometry.h"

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

void Simulation::BuildMeshIndex() {
  mesh_index_.assign(walls_.size(), nullptr);
  wall_reach_speed_ = 0.0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wall = walls_[w];
    double reach = 0.0;
    if (wall.type == WallType::kMesh) {
      auto index = std::make_shared<MeshIndex>();
      index->Build(*wall.mesh, 2.0 * max_radius_ + skin_, wall.motion.rotation_point);
      reach = index->reach;
      mesh_index_[w] = index;
    }
    // A plane is tested every step against every sphere; only meshes need lists.
    if (wall.type == WallType::kMesh)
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
  const double wall_move = wall_reach_speed_ * (time_ - wall_time_at_build_);
  return 2.0 * dmax > skin_ || dmax + wall_move > skin_;
}

void Simulation::BuildNeighbors() {
  const double start = omp_get_wtime();
  const int n = p_.size();
  if (mesh_index_.size() != walls_.size() || builds_ == 0) BuildMeshIndex();
  CellGrid grid;
  grid.Build(p_.x, p_.active, 2.0 * max_radius_ + skin_);

  // Keep the old list to carry contact histories over.
  std::vector<int> old_start = std::move(pair_start_), old_j = std::move(pair_j_);
  std::vector<ContactHistory> old_hist = std::move(pair_hist_);
  std::vector<std::uint8_t> old_touch = std::move(pair_touch_);
  const bool have_old = static_cast<int>(old_start.size()) == n + 1;

  // Pass 1: count pairs per particle; pass 2: fill. Both in particle order: deterministic.
  std::vector<int> count(n + 1, 0);
  auto visit = [&](int i, auto&& emit) {
    const Vec3 xi = p_.x[i];
    const double ri = p_.radius[i];
    grid.ForEachNear(xi, [&](int j) {
      if (j <= i) return;
      if (p_.fixed[i] && p_.fixed[j]) return;
      const double cut = ri + p_.radius[j] + skin_;
      if ((p_.x[j] - xi).squaredNorm() < cut * cut) emit(j);
    });
  };
#pragma omp parallel for if (Parallel()) schedule(dynamic, 64)
  for (int i = 0; i < n; ++i) {
    if (!p_.active[i]) continue;
    int c = 0;
    visit(i, [&](int) { ++c; });
    count[i + 1] = c;
  }
  for (int i = 0; i < n; ++i) count[i + 1] += count[i];
  const int np = count[n];
  pair_start_ = count;
  pair_i_.assign(np, 0);
  pair_j_.assign(np, 0);
  pair_hist_.assign(np, ContactHistory{});
  pair_touch_.assign(np, 0);
#pragma omp parallel for if (Parallel()) schedule(dynamic, 64)
  for (int i = 0; i < n; ++i) {
    if (!p_.active[i]) continue;
    int k = pair_start_[i];
    visit(i, [&](int j) {
      pair_i_[k] = i;
      pair_j_[k] = j;
      // Within a cell grid the j order may differ from the old list; search the old i-list.
      if (have_old)
        for (int q = old_start[i]; q < old_start[i + 1]; ++q)
          if (old_j[q] == j) {
            pair_hist_[k] = old_hist[q];
            pair_touch_[k] = old_touch[q];
            break;
          }
      ++k;
    });
    // Sort this particle's pairs by j so that the list does not depend on the cell layout.
    const int b = pair_start_[i], e = pair_start_[i + 1];
    std::vector<int> order(e - b);
    for (int q = 0; q < e - b; ++q) order[q] = b + q;
    std::sort(order.begin(), order.end(), [&](int a, int c) { return pair_j_[a] < pair_j_[c]; });
    std::vector<int> js(e - b);
    std::vector<ContactHistory> hs(e - b);
    std::vector<std::uint8_t> ts(e - b);
    for (int q = 0; q < e - b; ++q) {
      js[q] = pair_j_[order[q]];
      hs[q] = pair_hist_[order[q]];
      ts[q] = pair_touch_[order[q]];
    }
    for (int q = 0; q < e - b; ++q) {
      pair_j_[b + q] = js[q];
      pair_hist_[b + q] = hs[q];
      pair_touch_[b + q] = ts[q];
    }
  }
  pair_out_.assign(np, PairOut{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
  // Effective radius and mass of each pair (the same expressions the pair pass had per step).
  pair_rstar_.resize(np);
  pair_mstar_.resize(np);
  for (int k = 0; k < np; ++k) {
    const int i = pair_i_[k], j = pair_j_[k];
    const double rsum = p_.radius[i] + p_.radius[j];
    pair_rstar_[k] = p_.radius[i] * p_.radius[j] / rsum;
    pair_mstar_[k] = 1.0 / (p_.inv_mass[i] + p_.inv_mass[j]);
  }

  // Per-particle adjacency of the pairs where the particle is the second body, ascending (its own
  // pairs are contiguous from pair_start_ and come after these in pair order).
  adj_start_.assign(n + 1, 0);
  for (int k = 0; k < np; ++k) ++adj_start_[pair_j_[k] + 1];
  for (int i = 0; i < n; ++i) adj_start_[i + 1] += adj_start_[i];
  adj_.assign(adj_start_[n], 0);
  std::vector<int> fill(adj_start_.begin(), adj_start_.end() - 1);
  for (int k = 0; k < np; ++k) adj_[fill[pair_j_[k]]++] = k;

  // Mesh triangle candidates per particle (body-frame queries).
  std::vector<int> tcount(n + 1, 0);
  std::vector<std::vector<std::pair<int, int>>> local(n);
#pragma omp parallel if (Parallel())
  {
    std::vector<int> cand;
#pragma omp for schedule(dynamic, 64)
    for (int i = 0; i < n; ++i) {
      local[i].clear();
      if (!p_.active[i] || p_.fixed[i]) continue;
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
            local[i].emplace_back(static_cast<int>(w), t);
        }
      }
      tcount[i + 1] = static_cast<int>(local[i].size());
    }
  }
  for (int i = 0; i < n; ++i) tcount[i + 1] += tcount[i];
  tri_start_ = tcount;
  tri_.resize(tcount[n]);
  for (int i = 0; i < n; ++i) std::copy(local[i].begin(), local[i].end(), tri_.begin() + tri_start_[i]);

  x_at_build_ = p_.x;
  wall_time_at_build_ = time_;
  ++builds_;
  build_seconds_ += omp_get_wtime() - start;
}

}  // namespace bpm
