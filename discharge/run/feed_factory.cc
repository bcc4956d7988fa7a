#include "discharge/run/feed_factory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "util/error.h"

namespace bpm {

bool FeedOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(fill_mass >= 0.0) || !std::isfinite(fill_mass))
    return fail("fill mass: must be >= 0 g, got " + std::to_string(1e3 * fill_mass) + " g");
  if (!(fill_time >= 0.0) || !std::isfinite(fill_time))
    return fail("fill time: must be >= 0 s, got " + std::to_string(fill_time) + " s");
  if (!(block_time >= 0.0) || !std::isfinite(block_time))
    return fail("block time: must be >= 0 s, got " + std::to_string(block_time) + " s");
  if (!(region_gap >= 0.0)) return fail("feed region gap: must be >= 0 m");
  if (!(region_height > 0.0)) return fail("feed region height: must be > 0 m");
  if (!(check_interval > 0.0)) return fail("feed check interval: must be > 0 s");
  if (attempts < 1) return fail("feed attempts: must be >= 1");
  return true;
}

namespace {

std::uint64_t Mix(std::uint64_t x) {  // SplitMix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

void HashUniforms(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c,
                  double u[3]) {
  std::uint64_t h = Mix(Mix(Mix(Mix(seed) ^ a) ^ b) ^ c);
  for (int k = 0; k < 3; ++k) {
    h = Mix(h);
    u[k] = static_cast<double>(h >> 11) * 0x1.0p-53;
  }
}

// The spheres in play near the region, in cells of edge `h`: what a candidate place is tested
// against (found once per try, then grown by what the try creates).
class FeedGrid {
 public:
  explicit FeedGrid(double h) : h_(h) {}
  void Insert(int i, const Vec3& x) { cells_[Key(Cell(x))].push_back(i); }
  // Calls f(j) for every sphere j in the cells within `reach` of x; stops when f returns true
  // and returns true then.
  template <class F>
  bool Any(const Vec3& x, double reach, F&& f) const {
    const std::array<long long, 3> c0 = Cell(x - Vec3::Constant(reach));
    const std::array<long long, 3> c1 = Cell(x + Vec3::Constant(reach));
    for (long long a = c0[0]; a <= c1[0]; ++a)
      for (long long b = c0[1]; b <= c1[1]; ++b)
        for (long long c = c0[2]; c <= c1[2]; ++c) {
          const auto it = cells_.find(Key({a, b, c}));
          if (it == cells_.end()) continue;
          for (int j : it->second)
            if (f(j)) return true;
        }
    return false;
  }

 private:
  std::array<long long, 3> Cell(const Vec3& x) const {
    return {static_cast<long long>(std::floor(x.x() / h_)),
            static_cast<long long>(std::floor(x.y() / h_)),
            static_cast<long long>(std::floor(x.z() / h_))};
  }
  static long long Key(const std::array<long long, 3>& c) {
    return ((c[0] & 0x1fffff) << 42) | ((c[1] & 0x1fffff) << 21) | (c[2] & 0x1fffff);
  }
  double h_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

FeedFactory::FeedFactory(const FeedRegion& region, double speed, int check_steps, int attempts,
                         std::uint64_t seed)
    : region_(region), speed_(speed), check_steps_(std::max(1, check_steps)),
      attempts_(std::max(1, attempts)), seed_(seed) {}

void FeedFactory::Add(double due, int first, std::vector<Vec3> offsets,
                      const std::vector<double>& radii) {
  if (!items_.empty() && due < items_.back().due)
    ThrowInput("FeedFactory::Add: items must come in order of due time");
  Item it{due, first, static_cast<int>(offsets.size()), 0.0, static_cast<int>(offsets_.size())};
  for (int k = 0; k < it.count; ++k) {
    it.reach = std::max(it.reach, offsets[k].norm() + radii[k]);
    max_radius_ = std::max(max_radius_, radii[k]);
  }
  const Vec3 room = region_.hi - region_.lo;
  if (!(2.0 * it.reach <= room.minCoeff()))
    ThrowInput("feed: an item " + std::to_string(2e3 * it.reach) +
               " mm across does not fit the factory region (" + std::to_string(1e3 * room.x()) +
               " x " + std::to_string(1e3 * room.y()) + " x " + std::to_string(1e3 * room.z()) +
               " mm); raise the region height");
  offsets_.insert(offsets_.end(), offsets.begin(), offsets.end());
  items_.push_back(it);
}

int FeedFactory::waiting(const std::vector<std::uint8_t>& state) const {
  int n = 0;
  for (const Item& it : items_) n += state[it.first] == kWaiting ? 1 : 0;
  return n;
}

bool FeedFactory::Fits(const Simulation& sim, const Item& item, const Vec3& centre,
                       const FeedGrid& grid, double r_play) const {
  const Particles& p = sim.particles();
  for (int k = 0; k < item.count; ++k) {
    const Vec3 x = centre + offsets_[item.offset0 + k];
    const double r = p.radius[item.first + k];
    const bool hit = grid.Any(x, r + r_play, [&](int j) {
      const double s = r + p.radius[j];
      return (p.x[j] - x).squaredNorm() < s * s;
    });
    if (hit) return false;
  }
  return true;
}

int FeedFactory::Create(Simulation& sim, std::vector<std::uint8_t>* state) {
  if (items_.empty() || sim.step_count() % check_steps_ != 0) return 0;
  const double t = sim.time();
  const long long check = sim.step_count() / check_steps_;
  // The first item still waiting; nothing to do if none is due.
  std::size_t first = 0;
  while (first < items_.size() && (*state)[items_[first].first] != kWaiting) ++first;
  if (first == items_.size() || items_[first].due > t) return 0;

  const Particles& p = sim.particles();
  // A sphere in play can overlap a new one when their centres are closer than the sum of the
  // largest radii on each side (spheres in play may be larger than the items').
  double r_play = max_radius_;
  for (int j = 0; j < p.size(); ++j)
    if (p.active[j]) r_play = std::max(r_play, p.radius[j]);
  FeedGrid grid(2.0 * max_radius_);
  const double margin = max_radius_ + r_play;
  for (int j = 0; j < p.size(); ++j) {
    if (!p.active[j]) continue;
    const Vec3& x = p.x[j];
    if ((x.array() > (region_.lo.array() - margin)).all() &&
        (x.array() < (region_.hi.array() + margin)).all())
      grid.Insert(j, x);
  }
  // In order of due time: the first item that finds no place ends the try (those after it
  // wait with it).
  int created = 0;
  const Vec3 down = -speed_ * Vec3::UnitZ();
  for (std::size_t k = first; k < items_.size() && items_[k].due <= t; ++k) {
    const Item& it = items_[k];
    if ((*state)[it.first] != kWaiting) continue;
    const Vec3 lo = region_.lo + Vec3::Constant(it.reach);
    const Vec3 span = region_.hi - region_.lo - Vec3::Constant(2.0 * it.reach);
    bool placed = false;
    for (int a = 0; a < attempts_ && !placed; ++a) {
      double u[3];
      HashUniforms(seed_, k, static_cast<std::uint64_t>(check), a, u);
      const Vec3 c = lo + Vec3(u[0] * span.x(), u[1] * span.y(), u[2] * span.z());
      if (!Fits(sim, it, c, grid, r_play)) continue;
      for (int s = 0; s < it.count; ++s) {
        const Vec3 x = c + offsets_[it.offset0 + s];
        sim.Activate(it.first + s, x, down);
        (*state)[it.first + s] = kInPlay;
        grid.Insert(it.first + s, x);
      }
      placed = true;
    }
    if (!placed) break;
    ++created;
  }
  return created;
}

}  // namespace bpm
